#include "rotavg/widgets/figure_export.hpp"

#include <QAction>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDir>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QFileInfo>
#include <QFormLayout>
#include <QMessageBox>
#include <QProgressDialog>
#include <QPushButton>
#include <QSettings>
#include <QSpinBox>
#include <QStyle>
#include <QTimer>
#include <memory>
#include <optional>
#include <stdexcept>

#include "rotavg/core/io/output_file.hpp"
#include "rotavg/widgets/figure_job.hpp"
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

QString with_suffix(const QString& path, const QString& suffix) {
  const QFileInfo f(path);
  return f.dir().filePath(f.completeBaseName() + "." + suffix);
}
}  // namespace

FigureExport::FigureExport(SceneView* view, QWidget* window)
    : ExportAction(tr("Export Figure"), window), view_(view), job_(new FigureJob(this)) {
  setObjectName("figure_export");
  job_->setObjectName("figure_job");
  action()->setIcon(window->style()->standardIcon(QStyle::SP_DialogSaveButton));
  action()->setText(tr("Export &Figure…"));
  action()->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_E));

  connect(job_, &FigureJob::done, this, [this](const QString& path) {
    close_progress();
    action()->setEnabled(true);
    if (!quiet_) emit done(tr("Figure written to %1.").arg(path));
  });
  connect(job_, &FigureJob::failed, this, [this](const QString& path, const QString& reason) {
    close_progress();
    action()->setEnabled(true);
    if (!quiet_) report_failure(path, reason);
  });
  connect(job_, &FigureJob::cancelled, this, [this] {
    close_progress();
    action()->setEnabled(true);
    if (!quiet_) emit done(tr("Export cancelled; no file was written."));
  });
}

render::FigureFormat FigureExport::checked_format(const QString& path, int width,
                                                  int height) const {
  const std::string p = path.toStdString();
  const QString ext = QFileInfo(path).suffix().toLower();
  if (!ext.isEmpty() && ext != "png" && ext != "svg" && ext != "pdf" && ext != "eps")
    throw std::invalid_argument(p + ": '." + ext.toStdString() +
                                "' is not a figure format (png, svg, pdf, eps)");
  if (long(width) * height > render::max_snapshot_pixels)
    throw std::invalid_argument(
        QString("%1 × %2 pixels: at most 4096 × 4096 in all").arg(width).arg(height).toStdString());
  io::check_output_path(p);  // throws io::OutputError naming the path and the reason
  return ext.isEmpty() ? render::FigureFormat::png : render::parse_figure_format(ext.toStdString());
}

void FigureExport::start(const QString& path, render::FigureFormat format, int width, int height) {
  FigureRequest r;
  r.format = format;
  r.width = width;
  r.height = height;
  r.options = view_->scene().options();
  if (thinned_) r.options.max_points = vector_point_limit;
  r.camera = camera_pose(view_->scene());
  r.selection = subset_arguments(view_->scene().included());
  action()->setEnabled(false);  // one export at a time
  job_->start(path, data_, r);
}

void FigureExport::export_to(const QString& path, int width, int height) {
  const render::FigureFormat format = checked_format(path, width, height);
  if (!data_) throw std::runtime_error("no data set loaded");
  QEventLoop loop;
  QString error;
  const auto quit = [&loop] { loop.quit(); };
  QMetaObject::Connection c[3] = {
      connect(job_, &FigureJob::done, &loop, quit),
      connect(job_, &FigureJob::cancelled, &loop,
              [&] {
                error = "cancelled";
                loop.quit();
              }),
      connect(job_, &FigureJob::failed, &loop, [&](const QString& p, const QString& reason) {
        error = reason.startsWith(p) ? reason : p + ": " + reason;
        loop.quit();
      })};
  quiet_ = true;
  thinned_ = false;
  start(path, format, width, height);
  if (job_->busy()) loop.exec();
  quiet_ = false;
  for (const auto& k : c) disconnect(k);
  if (!error.isEmpty()) throw std::runtime_error(error.toStdString());
}

QString FigureExport::confirm_large_vector(const QString& path) {
  thinned_ = false;
  const std::size_t n = data_->input.set.size();
  const QString ext = QFileInfo(path).suffix().toLower();
  if (n <= vector_point_limit || ext.isEmpty() || ext == "png") return path;
  QMessageBox box(QMessageBox::Warning, title(),
                  tr("%L1 points as a vector figure (%2)?").arg(n).arg(ext.toUpper()), {}, window_);
  box.setObjectName("large_vector_warning");
  box.setInformativeText(
      tr("Every point becomes a shape of its own: above %L1 points the file runs to hundreds "
         "of megabytes and takes minutes to write and to open. A PNG shows the same figure; "
         "a thinned figure draws every k-th sample, %L1 in all, with the averages of all "
         "of them (its legend says so; rotavg render --max-points).")
          .arg(vector_point_limit));
  QPushButton* png = box.addButton(tr("Export as PNG"), QMessageBox::AcceptRole);
  QPushButton* thin = box.addButton(tr("Export Thinned"), QMessageBox::AcceptRole);
  QPushButton* all = box.addButton(tr("Export All"), QMessageBox::DestructiveRole);
  box.addButton(QMessageBox::Cancel);
  box.setDefaultButton(png);
  box.exec();
  if (box.clickedButton() == png) return with_suffix(path, "png");
  if (box.clickedButton() == thin) thinned_ = true;
  if (box.clickedButton() == thin || box.clickedButton() == all) return path;
  return {};
}

void FigureExport::show_progress(const QString& path) {
  progress_ = new QProgressDialog(window_);
  progress_->setObjectName("figure_progress");
  progress_->setWindowTitle(title());
  progress_->setRange(0, 0);  // busy: the renderer does not say how far it is
  progress_->setAutoReset(false);
  progress_->setAutoClose(false);
  progress_->setWindowModality(Qt::WindowModal);
  connect(progress_, &QProgressDialog::canceled, job_, &FigureJob::cancel);
  auto clock = std::make_shared<QElapsedTimer>();
  clock->start();
  auto step = std::make_shared<QString>();
  const auto update = [p = progress_.data(), path, clock, step] {
    p->setLabelText(tr("Writing %1\n%2 %3 s")
                        .arg(QFileInfo(path).fileName(), *step)
                        .arg(clock->elapsed() / 1000));
  };
  connect(job_, &FigureJob::step_changed, progress_, [update, step](const QString& s) {
    *step = s;
    update();
  });
  auto* tick = new QTimer(progress_);
  connect(tick, &QTimer::timeout, progress_, update);
  tick->start(500);
  update();
  // Shown only if the export takes a moment; the job's end deletes it.
  QTimer::singleShot(300, progress_, [p = progress_.data()] { p->open(); });
}

void FigureExport::close_progress() {
  if (!progress_) return;
  progress_->hide();
  progress_->deleteLater();
}

void FigureExport::run() {
  QString path = ask_save_path(tr("Export figure"), data_base_name() + ".png",
                               {{tr("PNG image"), "png"},
                                {tr("SVG vector figure"), "svg"},
                                {tr("PDF vector figure"), "pdf"},
                                {tr("EPS vector figure"), "eps"}});
  if (path.isEmpty()) return;
  try {
    checked_format(path, 16, 16);  // the path first: say at once if it cannot be written
    path = confirm_large_vector(path);
    if (path.isEmpty()) return;
    const std::optional<QSize> size = ask_figure_size(window_);
    if (!size) return;
    const render::FigureFormat format = checked_format(path, size->width(), size->height());
    show_progress(path);
    start(path, format, size->width(), size->height());
  } catch (const std::exception& e) {
    report_failure(path, QString::fromStdString(e.what()));
  }
}

}  // namespace rotavg::widgets
