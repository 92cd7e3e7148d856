#include "io/markers/c3d_parameters.hpp"

#include <cctype>
#include <map>

#include "rotavg/core/io/input_error.hpp"
#include "rotavg/core/text.hpp"

namespace rotavg::io::detail {
std::size_t C3dParameter::count() const {
  std::size_t n = 1;
  for (int d : dims) n *= static_cast<std::size_t>(d);
  return n;
}

C3dParameters::C3dParameters(std::string_view bytes, std::size_t start, const std::string& file)
    : bytes_(bytes), file_(file) {
  const auto fail = [&](std::size_t at, const std::string& what) {
    throw InputError(file_, 0, 0, "byte offset " + std::to_string(at) + ": " + what);
  };
  const auto* b = reinterpret_cast<const unsigned char*>(bytes.data());
  if (start + 4 > bytes.size())
    fail(start, "the parameter section starts past the end of the file (" +
                    std::to_string(bytes.size()) + " bytes)");
  const int proc = b[start + 3];
  if (proc < 84 || proc > 86)
    fail(start + 3,
         "unknown processor type " + std::to_string(proc) + " (84 Intel, 85 DEC, 86 MIPS)");
  processor_ = static_cast<C3dProcessor>(proc);
  // The section holds byte 3's count of 512-byte blocks. Some writers (Vicon
  // Workstation) chain records past it; they are read while they lie in the
  // file, each with a warning naming it (as BTK and ezc3d read them).
  const std::size_t blocks = b[start + 2];
  const std::size_t declared =
      std::min(bytes.size(), start + std::max<std::size_t>(blocks, 1) * 512);
  const std::size_t end = bytes.size();

  std::map<int, std::string> groups;
  struct Pending {
    int group_id;
    C3dParameter p;
  };
  std::vector<Pending> pending;
  std::vector<std::pair<int, std::string>> past;  // parameters past the declared section
  std::size_t at = start + 4;
  while (at + 2 <= end) {
    const int name_len = std::abs(static_cast<signed char>(b[at]));  // negative: locked
    const int id = static_cast<signed char>(b[at + 1]);
    if (name_len == 0 || id == 0) break;  // the end of the records
    const std::size_t record = at;
    std::size_t p = at + 2;
    if (p + static_cast<std::size_t>(name_len) + 2 > end)
      fail(record, "a parameter record runs past the end of the file");
    const std::string name = upper_ascii(bytes.substr(p, static_cast<std::size_t>(name_len)));
    p += static_cast<std::size_t>(name_len);
    const std::size_t pointer_at = p;
    const int next = c3d_i16(b + p, processor_);
    p += 2;
    if (id < 0) {  // a group: negative id
      groups[-id] = name;
    } else {
      if (p + 2 > end) fail(record, "parameter " + name + " is cut off");
      C3dParameter param;
      param.name = name;
      param.offset = record;
      param.type = static_cast<signed char>(b[p]);
      const int ndims = b[p + 1];
      p += 2;
      if (param.type != -1 && param.type != 1 && param.type != 2 && param.type != 4)
        fail(record, "parameter " + name + " has unknown data type " + std::to_string(param.type));
      if (ndims > 7)
        fail(record,
             "parameter " + name + " has " + std::to_string(ndims) + " dimensions (at most 7)");
      if (p + static_cast<std::size_t>(ndims) > end)
        fail(record, "parameter " + name + " is cut off");
      for (int d = 0; d < ndims; ++d) param.dims.push_back(b[p + static_cast<std::size_t>(d)]);
      p += static_cast<std::size_t>(ndims);
      param.data = p;
      const std::size_t size = param.count() * static_cast<std::size_t>(std::abs(param.type));
      if (p + size > end)
        fail(record, "the values of parameter " + name + " run past the end of the file");
      if (p + size > declared) past.push_back({id, name});
      pending.push_back({id, std::move(param)});
    }
    if (next == 0) break;  // the last record
    if (next < 0 || pointer_at + static_cast<std::size_t>(next) <= record)
      fail(pointer_at, "the next-pointer of " + name + " points backwards");
    at = pointer_at + static_cast<std::size_t>(next);
  }
  for (Pending& p : pending) {
    const auto g = groups.find(p.group_id);
    if (g == groups.end()) continue;  // a parameter of no group: not one we read
    p.p.group = g->second;
    params_.push_back(std::move(p.p));
  }
  for (const auto& [group_id, name] : past) {
    const auto g = groups.find(group_id);
    warnings_.push_back(file_ + ": parameter " + (g == groups.end() ? "?" : g->second) + ":" +
                        name + " lies past the declared parameter section (" +
                        std::to_string(blocks) + " blocks); read from the file");
  }
}

const C3dParameter* C3dParameters::find(const std::string& group, const std::string& name) const {
  for (const C3dParameter& p : params_) {
    if (p.group == group && p.name == name) return &p;
  }
  return nullptr;
}

double C3dParameters::number(const C3dParameter& p, std::size_t index, bool unsigned16) const {
  const auto* v = reinterpret_cast<const unsigned char*>(bytes_.data()) + p.data;
  if (index >= p.count() || p.type == -1)
    throw InputError(
        file_, 0, 0,
        "parameter " + p.group + ":" + p.name + " has no number " + std::to_string(index + 1));
  switch (p.type) {
    case 1:
      return v[index];
    case 2:
      return unsigned16 ? c3d_u16(v + 2 * index, processor_) : c3d_i16(v + 2 * index, processor_);
    default:
      return c3d_f32(v + 4 * index, processor_);
  }
}

std::optional<double> C3dParameters::number(const std::string& group, const std::string& name,
                                            bool unsigned16) const {
  const C3dParameter* p = find(group, name);
  if (p == nullptr || p->type == -1 || p->count() == 0) return std::nullopt;
  return number(*p, 0, unsigned16);
}

std::vector<std::string> C3dParameters::strings(const C3dParameter& p) const {
  std::vector<std::string> out;
  if (p.type != -1) return out;
  const std::size_t len = p.dims.empty() ? 1 : static_cast<std::size_t>(p.dims[0]);
  const std::size_t n = p.dims.empty() ? 1 : p.count() / std::max<std::size_t>(len, 1);
  for (std::size_t i = 0; i < n && len > 0; ++i) {
    std::string s(bytes_.substr(p.data + i * len, len));
    const std::size_t last = s.find_last_not_of(" \t\r\n\0", std::string::npos, 5);
    s.erase(last == std::string::npos ? 0 : last + 1);
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace rotavg::io::detail
