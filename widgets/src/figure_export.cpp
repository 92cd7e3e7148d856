#include "rotavg/widgets/figure_export.hpp"

#include <QAction>
#include <QApplication>
#include <QDialog>
#include <QDialogButtonBox>
#include <QFileInfo>
#include <QFormLayout>
#include <QSettings>
#include <QSpinBox>
#include <QStyle>
#include <optional>
#include <stdexcept>

#include "rotavg/render/snapshot.hpp"
#include "rotavg/widgets/scene_view.hpp"

namespace rotavg::widgets {

namespace {
// The figure size, remembered between exports ("export/width", "export/height").
std::optional<QSize> ask_figure_size(QWidget* parent) {
  QSettings s;
  QDialog dlg(parent);
  dlg.setWindowTitle(QObject::tr("Figure size"));
  auto* form = new QFormLayout(&dlg);
  auto* ws = new QSpinBox(&dlg);
  auto* hs = new QSpinBox(&dlg);
  for (QSpinBox* sb : {ws, hs}) {
    sb->setRange(16, render::max_snapshot_size);
    sb->setSuffix(QObject::tr(" px"));
  }
  ws->setValue(s.value("export/width", 1600).toInt());
  hs->setValue(s.value("export/height", 1200).toInt());
  form->addRow(QObject::tr("Width"), ws);
  form->addRow(QObject::tr("Height"), hs);
  auto* bb = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &dlg);
  QObject::connect(bb, &QDialogButtonBox::accepted, &dlg, &QDialog::accept);
  QObject::connect(bb, &QDialogButtonBox::rejected, &dlg, &QDialog::reject);
  form->addRow(bb);
  if (dlg.exec() != QDialog::Accepted) return std::nullopt;
  s.setValue("export/width", ws->value());
  s.setValue("export/height", hs->value());
  return QSize(ws->value(), hs->value());
}
}  // namespace

FigureExport::FigureExport(SceneView* view, QWidget* window)
    : ExportAction(tr("Export Figure"), window), view_(view) {
  setObjectName("figure_export");
  action()->setIcon(window->style()->standardIcon(QStyle::SP_DialogSaveButton));
  action()->setText(tr("Export &Figure…"));
  action()->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_E));
}

void FigureExport::export_to(const QString& path, int width, int height) {
  // The render module renders a clone of the view's scene (same data, options
  // and camera) in a window of its own. This process has a display: x11, not
  // OSMesa, whose GL redirection must stay out of the GUI process.
  const std::string p = path.toStdString();
  const QString ext = QFileInfo(path).suffix().toLower();
  if (ext == "svg" || ext == "pdf" || ext == "eps") {
    render::export_figure(view_->scene(), render::parse_figure_format(ext.toStdString()), width,
                          height, p, render::Backend::x11);
  } else if (!ext.isEmpty() && ext != "png") {  // a PNG named .jpg would not be what it says
    throw std::invalid_argument(p + ": '." + ext.toStdString() +
                                "' is not a figure format (png, svg, pdf, eps)");
  } else {
    render::render_png(view_->scene(), width, height, p, render::Backend::x11);
  }
  view_->request_render();  // the export's window made its own context current
}

void FigureExport::run() {
  const QString path = ask_save_path(tr("Export figure"), data_base_name() + ".png",
                                     {{tr("PNG image"), "png"},
                                      {tr("SVG vector figure"), "svg"},
                                      {tr("PDF vector figure"), "pdf"},
                                      {tr("EPS vector figure"), "eps"}});
  if (path.isEmpty()) return;
  const std::optional<QSize> size = ask_figure_size(window_);
  if (!size) return;
  try {
    QApplication::setOverrideCursor(Qt::WaitCursor);
    export_to(path, size->width(), size->height());
    QApplication::restoreOverrideCursor();
    emit done(
        tr("Figure written to %1 (%2 × %3).").arg(path).arg(size->width()).arg(size->height()));
  } catch (const std::exception& e) {
    QApplication::restoreOverrideCursor();
    emit failed(title(), QString::fromStdString(e.what()));
  }
}

}  // namespace rotavg::widgets
