// The `rotavg average` command that gives the window's numbers: the file as
// read (its read options) and the active subset's selection options.
#pragma once

#include <QString>
#include <QStringList>

#include "rotavg/core/io/read_rotations.hpp"
#include "rotavg/core/request/analysis_request.hpp"

namespace rotavg::widgets {

// FILE and the options that read it as `options` did, then `selection`
// (e.g. "--exclude-outliers"), for `rotavg average`: the request's tables
// write them, as `rotavg average` reads them.
QStringList average_arguments(const QString& path, const io::ReadOptions& options,
                              const request::SelectionRequest& selection);
// "rotavg average 'my file.csv' --exclude-rows 3,17": arguments quoted for a
// POSIX shell where they need it.
QString shell_command(const QString& program, const QStringList& args);

}  // namespace rotavg::widgets
