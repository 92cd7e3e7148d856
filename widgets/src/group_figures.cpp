#include "rotavg/widgets/group_figures.hpp"

#include <QProcess>
#include <stdexcept>

#include "rotavg/core/io/row_groups.hpp"
#include "rotavg/core/request/analysis_request.hpp"
#include "rotavg/widgets/render_command_line.hpp"

namespace rotavg::widgets {

GroupFigures::GroupFigures(QObject* parent)
    : QObject(parent), job_(this, [this](JobOutcome<int> out) {
        if (out.superseded || out.cancelled) return;
        if (out.value)
          emit done(*out.value, first_);
        else
          emit failed(out.message());
      }) {}

std::vector<GroupFigure> GroupFigures::figures(QString pattern,
                                               const std::vector<std::string>& groups,
                                               const std::vector<std::vector<std::string>>& cells) {
  if (!pattern.contains("{key}")) {
    const int dot = pattern.lastIndexOf('.');
    const int slash = pattern.lastIndexOf('/');
    pattern.insert(dot > slash ? dot : pattern.size(), "-{key}");
  }
  std::vector<GroupFigure> out;
  for (std::size_t g = 0; g < groups.size(); ++g) {
    QString p = pattern;
    out.push_back(
        {groups[g], p.replace("{key}", QString::fromStdString(io::figure_key(cells[g])))});
  }
  return out;
}

void GroupFigures::start(const QString& path, const io::ReadOptions& options,
                         std::vector<GroupFigure> figures, QSize size) {
  first_ = figures.empty() ? QString() : figures.front().path;
  const QString program = render_program();
  job_.run([=](const std::atomic<bool>& cancel) {
    int written = 0;
    for (const GroupFigure& f : figures) {
      io::ReadOptions one = options;
      one.group_by.clear();
      one.group = f.group;
      QStringList args{"render", path};
      for (const std::string& a : request::arguments(request::read_option_table(), one))
        args << QString::fromStdString(a);
      args << "--size" << QStringLiteral("%1x%2").arg(size.width()).arg(size.height()) << "-o"
           << f.path;
      QProcess p;  // this worker's own: waited for here, killed on cancel
      p.start(program, args);
      while (!p.waitForFinished(100)) {
        if (p.state() == QProcess::NotRunning) break;
        if (cancel.load()) {
          p.kill();
          p.waitForFinished();
          throw Cancelled();
        }
      }
      if (p.exitStatus() != QProcess::NormalExit || p.exitCode() != 0)
        throw std::runtime_error(f.path.toStdString() + ": " +
                                 QString::fromUtf8(p.readAllStandardError()).toStdString());
      ++written;
    }
    return written;
  });
}

}  // namespace rotavg::widgets
