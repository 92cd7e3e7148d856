// File > Open Recent: the last ten files opened, each with the format and
// angle unit it was read with, kept in QSettings ("recent": "FORMAT|deg|PATH"
// or "FORMAT|rad|PATH"), and Clear.
#pragma once

#include <QMenu>

#include "rotavg/core/io/read_rotations.hpp"

namespace rotavg::widgets {

class RecentFilesMenu : public QMenu {
  Q_OBJECT
 public:
  explicit RecentFilesMenu(QWidget* parent = nullptr);

  // Puts `path` (made absolute) first, read with `options`.
  void add(const QString& path, const io::ReadOptions& options);

 signals:
  void open_requested(const QString& path, const rotavg::io::ReadOptions& options);

 private:
  void rebuild();
};

}  // namespace rotavg::widgets
