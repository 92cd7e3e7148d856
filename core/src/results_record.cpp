// Reading a stored `rotavg average --json` document back as a ResultsRecord,
// strictly: whatever the comparison needs must be there and make sense.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "rotavg/core/io/input_error.hpp"
#include "rotavg/core/methods.hpp"
#include "rotavg/core/results_expect.hpp"

namespace rotavg {
namespace {

using nlohmann::json;

[[noreturn]] void malformed(const std::string& where, const std::string& what) {
  throw std::invalid_argument(where + ": " + what);
}

const json& member(const json& object, const std::string& where, const char* key) {
  if (!object.is_object()) malformed(where, "is not an object");
  const auto it = object.find(key);
  if (it == object.end()) malformed(where, std::string("has no \"") + key + "\"");
  return *it;
}

std::string status_of(const json& value, const std::string& where) {
  if (value.is_string())
    for (Status s : {Status::ok, Status::not_converged, Status::failed})
      if (value.get<std::string>() == to_string(s)) return to_string(s);
  malformed(where,
            "\"status\" is " + value.dump() + ", not \"ok\", \"not-converged\" or \"failed\"");
}

// quat_wxyz: four numbers of a unit quaternion (to within 1e-6, as the data
// set reader takes them), or null for a failed method.
std::optional<Quat> rotation_of(const json& value, const std::string& status,
                                const std::string& where) {
  const bool failed = status == to_string(Status::failed);
  if (value.is_null()) {
    if (failed) return std::nullopt;
    malformed(where, "\"quat_wxyz\" is null, but the status is " + status);
  }
  if (failed) malformed(where, "a failed method has a \"quat_wxyz\"");
  if (!value.is_array() || value.size() != 4)
    malformed(where, "\"quat_wxyz\" is not an array of four numbers");
  double v[4];
  for (int i = 0; i < 4; ++i) {
    if (!value[i].is_number() || !std::isfinite(value[i].get<double>()))
      malformed(where, "\"quat_wxyz\" is not an array of four finite numbers");
    v[i] = value[i].get<double>();
  }
  const Quat q(v[0], v[1], v[2], v[3]);
  if (!(std::abs(q.norm() - 1.0) <= 1e-6))
    malformed(where, "\"quat_wxyz\" is not a unit quaternion (norm " + json(q.norm()).dump() + ")");
  return q;  // as stored: the angle between two does not depend on their norms
}

// axis: three numbers of a unit vector (to within 1e-6), of an axis-only
// result (hinge-axis) that is not failed.
Vec3 axis_of(const json& value, const std::string& where) {
  if (value.is_null()) malformed(where, "\"axis\" is null, but the method is not failed");
  if (!value.is_array() || value.size() != 3)
    malformed(where, "\"axis\" is not an array of three numbers");
  Vec3 a;
  for (int i = 0; i < 3; ++i) {
    if (!value[i].is_number() || !std::isfinite(value[i].get<double>()))
      malformed(where, "\"axis\" is not an array of three finite numbers");
    a[i] = value[i].get<double>();
  }
  if (!(std::abs(a.norm() - 1.0) <= 1e-6))
    malformed(where, "\"axis\" is not a unit vector (norm " + json(a.norm()).dump() + ")");
  return a;
}

// "line L, column C" of the byte nlohmann stopped at (1-based, as it counts).
std::pair<long, long> line_and_column(const std::string& text, std::size_t byte) {
  long line = 1, column = 1;
  for (std::size_t i = 0; i + 1 < byte && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return {line, column};
}

// nlohmann's message without its "[json.exception...] parse error at line
// L, column C: " prefix (the location is given as FILE:LINE:COLUMN instead).
std::string parse_reason(const std::string& what) {
  const auto column = what.find("column ");
  const auto colon = column == std::string::npos ? column : what.find(": ", column);
  return colon == std::string::npos ? what : what.substr(colon + 2);
}

constexpr const char* kExpected = "expected the output of `rotavg average --json`";

// A results document is a few kilobytes; beyond this a file is not one, and a
// device such as /dev/zero would otherwise be read until memory runs out.
constexpr std::size_t kMaxRecordBytes = std::size_t(64) << 20;

struct FdCloser {
  int fd;
  ~FdCloser() { ::close(fd); }
};

// The file's bytes, block by block as they arrive, so that a pipe or device is
// refused at its first bad block: a NUL byte (never in JSON text) or more than
// kMaxRecordBytes. Throws io::InputError naming `path`.
std::string read_bounded(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw io::InputError(path, 0, 0, std::string("cannot open: ") + std::strerror(errno));
  const FdCloser closer{fd};
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    throw io::InputError(path, 0, 0, std::string("cannot be read: ") + std::strerror(errno));
  }
  if (S_ISDIR(st.st_mode)) throw io::InputError(path, 0, 0, "is a directory, not a file");
  const std::string too_large = "larger than " + std::to_string(kMaxRecordBytes >> 20) +
                                " MiB, the most a results file may be; " + kExpected;
  if (S_ISREG(st.st_mode) && static_cast<std::uint64_t>(st.st_size) > kMaxRecordBytes) {
    throw io::InputError(path, 0, 0, std::to_string(st.st_size) + " bytes: " + too_large);
  }
  std::string text;
  std::vector<char> block(std::size_t(1) << 16);
  for (;;) {
    const ssize_t n = ::read(fd, block.data(), block.size());
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      throw io::InputError(path, 0, 0, std::string("cannot be read: ") + std::strerror(errno));
    }
    if (n == 0) return text;
    const std::size_t got = static_cast<std::size_t>(n);
    if (const void* nul = std::memchr(block.data(), '\0', got)) {
      text.append(block.data(),
                  static_cast<std::size_t>(static_cast<const char*>(nul) - block.data()));
      const auto [line, column] = line_and_column(text, text.size() + 1);
      throw io::InputError(path, line, column,
                           std::string("binary data (NUL byte), not JSON; ") + kExpected);
    }
    if (got > kMaxRecordBytes - text.size()) throw io::InputError(path, 0, 0, too_large);
    text.append(block.data(), got);
  }
}

// Where and why parsing stops, through the SAX interface, which is told the
// position of errors that the DOM parser throws without one.
struct ErrorLocator final : nlohmann::json_sax<json> {
  std::size_t start = 0;  // 0-based offset of the token at fault
  std::string reason;

  bool null() override { return true; }
  bool boolean(bool) override { return true; }
  bool number_integer(number_integer_t) override { return true; }
  bool number_unsigned(number_unsigned_t) override { return true; }
  bool number_float(number_float_t, const string_t&) override { return true; }
  bool string(string_t&) override { return true; }
  bool binary(binary_t&) override { return true; }
  bool start_object(std::size_t) override { return true; }
  bool key(string_t&) override { return true; }
  bool end_object() override { return true; }
  bool start_array(std::size_t) override { return true; }
  bool end_array() override { return true; }
  bool parse_error(std::size_t position, const std::string& token,
                   const nlohmann::detail::exception& e) override {
    // `position` is just past the token (a number is not followed by a byte read ahead).
    start = position >= token.size() ? position - token.size() : 0;
    const std::string shown = token.size() > 40 ? token.substr(0, 40) + "..." : token;
    reason = e.id == 406 ? "the number " + shown + " is beyond the range of a double"
                         : "not JSON (" + parse_reason(e.what()) + ")";
    return false;
  }
};

// A results document nests four deep; a file of a million '[' takes the DOM
// parser 20 s to refuse. Past kMaxDepth the scan stops at the offending
// bracket (1-based offset), 0 when the nesting is fine.
constexpr int kMaxDepth = 64;

std::size_t too_deep(const std::string& text) {
  int depth = 0;
  bool in_string = false, escaped = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (escaped)
        escaped = false;
      else if (c == '\\')
        escaped = true;
      else if (c == '"')
        in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxDepth) return i + 1;
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return 0;
}

ErrorLocator locate_error(const std::string& text) {
  ErrorLocator where;
  where.reason = "not JSON";
  json::sax_parse(text, &where);
  return where;
}

// A --group-by document: the rows read, then each group's record.
ResultsRecord grouped_record(const json& doc) {
  ResultsRecord r;
  const json& rows = member(member(doc, "the document", "input"), "input", "rows");
  if (!rows.is_number_unsigned()) malformed("input", "\"rows\" is not a whole number");
  r.count = rows.get<std::size_t>();
  const json& groups = member(doc, "the document", "groups");
  if (!groups.is_array()) malformed("groups", "is not an array");
  const json& columns = member(doc["input"], "input", "key_columns");
  if (!columns.is_array()) malformed("input", "\"key_columns\" is not an array");
  for (std::size_t i = 0; i < groups.size(); ++i) {
    const std::string where = "groups[" + std::to_string(i) + "]";
    const json& key = member(groups[i], where, "key");
    GroupRecord g;
    for (const json& c : columns) {
      if (!c.is_string() || !key.is_object() || !key.contains(c.get<std::string>()) ||
          !key[c.get<std::string>()].is_string())
        malformed(where, "\"key\" does not give every key column as text");
      g.key += (g.key.empty() ? "" : ", ") + c.get<std::string>() + "=" +
               key[c.get<std::string>()].get<std::string>();
    }
    try {
      g.record = record_from_json(groups[i]);
    } catch (const std::invalid_argument& e) {
      malformed(where, e.what());
    }
    r.groups.push_back(std::move(g));
  }
  return r;
}

}  // namespace

ResultsRecord record_from_json(const json& doc) {
  if (doc.is_object() && doc.contains("groups")) return grouped_record(doc);
  ResultsRecord r;
  const json& input = member(doc, "the document", "input");
  const json& count = member(input, "input", "count");
  // Parsed text gives unsigned; a count set in code may be signed.
  if (!count.is_number_integer() || (!count.is_number_unsigned() && count.get<long long>() < 0))
    malformed("input", "\"count\" is not a whole number");
  r.count = count.get<std::size_t>();
  const json& weighted = member(input, "input", "weighted");
  if (!weighted.is_boolean()) malformed("input", "\"weighted\" is not true or false");
  r.weighted = weighted.get<bool>();
  if (r.weighted) {
    const json& column = member(input, "input", "weights_column");
    if (!column.is_string()) malformed("input", "weighted, but \"weights_column\" is no name");
    r.weights_column = column.get<std::string>();
  }
  const json& methods = member(doc, "the document", "methods");
  if (!methods.is_array()) malformed("methods", "is not an array");
  for (std::size_t i = 0; i < methods.size(); ++i) {
    std::string where = "methods[" + std::to_string(i) + "]";
    const json& id = member(methods[i], where, "id");
    if (!id.is_string() || id.get<std::string>().empty()) malformed(where, "\"id\" is no name");
    RecordedMethod m;
    m.id = id.get<std::string>();
    where += " (" + m.id + ")";
    for (const RecordedMethod& before : r.methods)
      if (before.id == m.id) malformed(where, "the method is listed twice");
    m.status = status_of(member(methods[i], where, "status"), where);
    const json& quat = member(methods[i], where, "quat_wxyz");
    const MethodInfo* info = rotavg::find_method(m.id);
    if (info && info->axis_only && m.status != to_string(Status::failed)) {
      m.axis = axis_of(member(methods[i], where, "axis"), where);  // an axis-only result
    } else {
      m.rotation = rotation_of(quat, m.status, where);
    }
    r.methods.push_back(std::move(m));
  }
  return r;
}

ResultsRecord read_results_record(const std::string& path) {
  const std::string text = read_bounded(path);
  if (const std::size_t deep = too_deep(text)) {
    const auto [line, column] = line_and_column(text, deep);
    throw io::InputError(path, line, column,
                         "nested more than " + std::to_string(kMaxDepth) + " deep; " + kExpected);
  }
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::parse_error& e) {
    const auto [line, column] = line_and_column(text, e.byte);
    throw io::InputError(path, line, column,
                         "not JSON (" + parse_reason(e.what()) + "); " + kExpected);
  } catch (const json::exception&) {
    // A number beyond a double (406): the DOM parser gives no position.
    const ErrorLocator where = locate_error(text);
    const auto [line, column] = line_and_column(text, where.start + 1);
    throw io::InputError(path, line, column, where.reason + "; " + kExpected);
  }
  try {
    return record_from_json(doc);
  } catch (const std::invalid_argument& e) {
    throw io::InputError(path, 0, 0, std::string(e.what()) + " (" + kExpected + ")");
  }
}

}  // namespace rotavg
