// Reading a stored `rotavg average --json` document back as a ResultsRecord,
// strictly: whatever the comparison needs must be there and make sense.
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>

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

}  // namespace

ResultsRecord record_from_json(const json& doc) {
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
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw io::InputError(path, 0, 0, "is a directory, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw io::InputError(path, 0, 0, std::string("cannot open: ") + std::strerror(errno));
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  if (in.bad()) throw io::InputError(path, 0, 0, "cannot be read");
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::parse_error& e) {
    const auto [line, column] = line_and_column(text, e.byte);
    throw io::InputError(path, line, column,
                         "not JSON (" + parse_reason(e.what()) +
                             "); expected the output of `rotavg average --json`");
  }
  try {
    return record_from_json(doc);
  } catch (const std::invalid_argument& e) {
    throw io::InputError(
        path, 0, 0, std::string(e.what()) + " (expected the output of `rotavg average --json`)");
  }
}

}  // namespace rotavg
