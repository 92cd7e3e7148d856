#include "creation_date.hpp"

#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>

namespace rotavg::render::detail {
namespace {

// GL2PS writes the date in its first lines; 4 KiB covers every header it writes.
constexpr std::size_t kHead = 4096;

std::tm utc(long long seconds) {
  const std::time_t t = static_cast<std::time_t>(seconds);
  std::tm tm{};
  gmtime_r(&t, &tm);
  return tm;
}

// ctime()'s layout, with English names whatever the locale (the GUI sets one).
std::string ctime_text(const std::tm& tm) {
  static const char* const kDays[] = {"Sun", "Mon", "Tue", "Wed", "Thu", "Fri", "Sat"};
  static const char* const kMonths[] = {"Jan", "Feb", "Mar", "Apr", "May", "Jun",
                                        "Jul", "Aug", "Sep", "Oct", "Nov", "Dec"};
  char text[32];
  std::snprintf(text, sizeof text, "%s %s %2d %02d:%02d:%02d %04d", kDays[tm.tm_wday],
                kMonths[tm.tm_mon], tm.tm_mday, tm.tm_hour, tm.tm_min, tm.tm_sec,
                tm.tm_year + 1900);
  return text;
}

std::string pdf_text(const std::tm& tm) {
  char text[32];
  std::snprintf(text, sizeof text, "%04d%02d%02d%02d%02d%02d", tm.tm_year + 1900, tm.tm_mon + 1,
                tm.tm_mday, tm.tm_hour, tm.tm_min, tm.tm_sec);
  return text;
}

// Overwrites the `value.size()` bytes after `key` in `head`; false if absent.
bool replace_after(std::string& head, const std::string& key, const std::string& value) {
  const std::size_t at = head.find(key);
  if (at == std::string::npos || at + key.size() + value.size() > head.size()) return false;
  head.replace(at + key.size(), value.size(), value);
  return true;
}

}  // namespace

std::optional<long long> source_date_epoch() {
  const char* env = std::getenv("SOURCE_DATE_EPOCH");
  if (!env || !*env) return std::nullopt;
  char* end = nullptr;
  const long long seconds = std::strtoll(env, &end, 10);
  constexpr long long kYear10000 = 253402300800LL;  // keeps every stamp its length
  if (*end != '\0' || seconds < 0 || seconds >= kYear10000) return std::nullopt;
  return seconds;
}

void stamp_creation_date(const std::string& path, long long epoch_seconds) {
  std::fstream file(path, std::ios::in | std::ios::out | std::ios::binary);
  if (!file) return;
  std::string head(kHead, '\0');
  file.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(file.gcount()));
  const std::tm tm = utc(epoch_seconds);
  const bool changed = replace_after(head, "/CreationDate (D:", pdf_text(tm)) ||
                       replace_after(head, "CreationDate: ", ctime_text(tm));
  if (!changed) return;
  file.clear();
  file.seekp(0);
  file.write(head.data(), static_cast<std::streamsize>(head.size()));
}

}  // namespace rotavg::render::detail
