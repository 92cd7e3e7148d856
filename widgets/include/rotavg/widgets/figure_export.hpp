// File > Export Figure: the view's figure (same data, options and camera) as
// PNG, SVG, PDF or EPS, after asking for the file and then the size. The
// figure is drawn by a FigureJob (rotavg-render in a child process) while a
// progress dialog offers Cancel; a vector figure of very many points is first
// questioned.
#pragma once

#include <QPointer>
#include <cstddef>

#include "rotavg/render/snapshot.hpp"
#include "rotavg/widgets/export_action.hpp"

class QProgressDialog;

namespace rotavg::widgets {

class FigureJob;
class SceneView;

// Above this many points, SVG/PDF/EPS files grow to hundreds of MB and take
// minutes to write and to open: ask first (offering PNG).
inline constexpr std::size_t vector_point_limit = 100000;

class FigureExport : public ExportAction {
  Q_OBJECT
 public:
  // `window` parents the dialogs.
  FigureExport(SceneView* view, QWidget* window);

  // Without dialogs, waiting for the export (the event loop runs meanwhile):
  // the format from the extension, the size for PNG. Throws std::exception
  // with the reason (io::OutputError for the path, std::invalid_argument for
  // an extension that is not a figure format or a bad size,
  // std::runtime_error when drawing failed).
  void export_to(const QString& path, int width, int height);

 private:
  void run() override;
  // Throws as export_to does, before anything is drawn.
  render::FigureFormat checked_format(const QString& path, int width, int height) const;
  void start(const QString& path, render::FigureFormat format, int width, int height);
  // For SVG/PDF/EPS of more than vector_point_limit points: the path to
  // write (maybe made a .png), or "" when the user cancelled; sets thinned_
  // when the user chose a thinned figure.
  QString confirm_large_vector(const QString& path);
  void show_progress(const QString& path);
  void close_progress();

  SceneView* view_;
  FigureJob* job_;
  QPointer<QProgressDialog> progress_;
  bool quiet_ = false;    // export_to: no status, no error dialog
  bool thinned_ = false;  // draw at most vector_point_limit samples (--max-points)
};

}  // namespace rotavg::widgets
