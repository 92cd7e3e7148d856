// Small multiples from the Groups panel: one figure per group shown (the
// filtered, sorted table's first rows), as `rotavg render FILE --group-by ...
// -o 'out-{key}.png'` draws every group: rotavg-render runs once per group
// (--group KEY) on a Job, off the GUI thread, and each figure is named by the
// group's key (io::figure_key).
#pragma once

#include <QObject>
#include <QSize>
#include <QString>
#include <QStringList>
#include <vector>

#include "rotavg/core/io/read_rotations.hpp"
#include "rotavg/widgets/job.hpp"

namespace rotavg::widgets {

struct GroupFigure {
  std::string group;  // "COL=VALUE,...", as --group takes it
  QString path;       // the pattern with {key} replaced
};

class GroupFigures : public QObject {
  Q_OBJECT
 public:
  explicit GroupFigures(QObject* parent = nullptr);

  // `pattern` holds {key} ("out-{key}.png"); without it, "-{key}" goes before
  // the suffix. Each of `groups` ("COL=VALUE,...") with its key cells.
  static std::vector<GroupFigure> figures(QString pattern, const std::vector<std::string>& groups,
                                          const std::vector<std::vector<std::string>>& cells);
  // Draws each figure of `path` read with `options` (group_by cleared, group
  // set per figure), `size` pixels, one rotavg-render after another.
  void start(const QString& path, const io::ReadOptions& options, std::vector<GroupFigure> figures,
             QSize size);
  bool busy() const { return job_.busy(); }
  void cancel() { job_.cancel(); }

 signals:
  void done(int written, const QString& first);
  void failed(const QString& message);

 private:
  Job<int> job_;
  QString first_;
};

}  // namespace rotavg::widgets
