// GL2PS stamps every SVG, PDF and EPS with the time it was written, so two
// exports of the same scene differ. With SOURCE_DATE_EPOCH set (the
// reproducible-builds convention: seconds since 1970, UTC) that stamp is
// replaced by the given time, and the same scene gives the same bytes.
// Internal to rotavg::render.
#pragma once

#include <optional>
#include <string>

namespace rotavg::render::detail {

// SOURCE_DATE_EPOCH when it is a whole number of seconds in 1970..9999.
std::optional<long long> source_date_epoch();

// Rewrites the creation date in the first few kilobytes of the figure at
// `path` in place, keeping its length (so the PDF's byte offsets hold):
// "CreationDate: Www Mmm dd hh:mm:ss yyyy" (SVG, EPS) or "/CreationDate
// (D:yyyymmddhhmmss" (PDF). Does nothing without the stamp or the file.
void stamp_creation_date(const std::string& path, long long epoch_seconds);

}  // namespace rotavg::render::detail
