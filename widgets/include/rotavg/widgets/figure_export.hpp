// File > Export Figure: the view's figure (same data, options and camera) as
// PNG, SVG, PDF or EPS, after asking for the file and then the size.
#pragma once

#include "rotavg/widgets/export_action.hpp"

namespace rotavg::widgets {

class SceneView;

class FigureExport : public ExportAction {
  Q_OBJECT
 public:
  // `window` parents the dialogs.
  FigureExport(SceneView* view, QWidget* window);

  // Without dialogs: the format from the extension, the size for PNG. Throws
  // std::exception with the reason (io::OutputError for the path,
  // std::invalid_argument for an extension that is not a figure format).
  void export_to(const QString& path, int width, int height);

 private:
  void run() override;

  SceneView* view_;
};

}  // namespace rotavg::widgets
