#include "rotavg/widgets/main_window.hpp"

#include <QAction>
#include <QCloseEvent>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileInfo>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QScreen>
#include <QSettings>
#include <QSignalBlocker>
#include <QStatusBar>
#include <QStyle>
#include <QToolBar>
#include <algorithm>
#include <stdexcept>

#include "rotavg/core/io/protected_inputs.hpp"
#include "rotavg/widgets/active_subset.hpp"
#include "rotavg/widgets/brushed_rows.hpp"
#include "rotavg/widgets/data_panel.hpp"
#include "rotavg/widgets/display_panel.hpp"
#include "rotavg/widgets/dock_layout.hpp"
#include "rotavg/widgets/figure_export.hpp"
#include "rotavg/widgets/format_dialog.hpp"
#include "rotavg/widgets/groups_panel.hpp"
#include "rotavg/widgets/help_menu.hpp"
#include "rotavg/widgets/load_job.hpp"
#include "rotavg/widgets/load_progress.hpp"
#include "rotavg/widgets/marker_choice.hpp"
#include "rotavg/widgets/methods_panel.hpp"
#include "rotavg/widgets/plot_panel.hpp"
#include "rotavg/widgets/plot_view.hpp"
#include "rotavg/widgets/recent_files_menu.hpp"
#include "rotavg/widgets/results_export.hpp"
#include "rotavg/widgets/sample_model.hpp"
#include "rotavg/widgets/samples.hpp"
#include "rotavg/widgets/samples_export.hpp"
#include "rotavg/widgets/scene_view.hpp"
#include "rotavg/widgets/selection_sync.hpp"
#include "rotavg/widgets/session.hpp"
#include "rotavg/widgets/subset_model.hpp"

namespace rotavg::widgets {

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  setWindowTitle(tr("rotavg — average rotation"));
  setWindowIcon(QIcon(":/icons/rotavg.png"));
  setAcceptDrops(true);
  setDockOptions(QMainWindow::AnimatedDocks | QMainWindow::AllowTabbedDocks);
  setCorner(Qt::TopRightCorner, Qt::RightDockWidgetArea);

  view_ = new SceneView(this);
  setCentralWidget(view_);
  build_docks();
  job_ = new LoadJob(this);
  selection_ = new SelectionSync(view_, data_panel_->table(), data_panel_->model(), this);
  figure_export_ = new FigureExport(view_, this);
  results_export_ = new ResultsExport(this);
  subset_ = new ActiveSubset(view_, methods_, data_panel_, this);
  samples_export_ = new SamplesExport(this, subset_);
  session_ = new Session(this, view_, methods_, subset_);
  build_menus();
  build_status_bar();
  wire_load_job();
  wire_plot();

  connect(view_, &VtkView::frame_rendered, this, [this] {
    if (waiting_frame_) {
      waiting_frame_ = false;
      emit frame_ready();
    }
  });
  connect(selection_, &SelectionSync::status_changed, status_text_, &QLabel::setText);
  connect(methods_, &MethodsPanel::shown_changed, this, &MainWindow::update_scene_options);
  // The regions are computed with the subset's averages, off the GUI thread.
  connect(methods_, &MethodsPanel::confidence_changed, subset_, &ActiveSubset::recompute);
  connect(subset_, &ActiveSubset::shown, this, &MainWindow::update_scene_options);
  connect(subset_, &ActiveSubset::shown, results_export_, [this] {
    const OutlierFlags* flags = subset_->model()->flags();
    results_export_->set_results(subset_->shared_results(), subset_->model()->count(),
                                 subset_->selection_text(), subset_->model()->included(),
                                 flags ? std::optional<OutlierFlags>(*flags) : std::nullopt);
  });
  connect(subset_, &ActiveSubset::status_changed, status_text_, &QLabel::setText);
  // One reference for residuals (issue 10): the highlighted methods row, which
  // the data table's residual column, the colour bar and Display > Residual
  // to all follow; choosing in Display > Residual to highlights that row.
  connect(methods_, &MethodsPanel::current_changed, this, [this](const std::string& id) {
    data_panel_->model()->set_residual_method(id);
    plot_->set_reference(id);
    selection_->update_status();
    render::SceneOptions o;
    display_->apply_to(o);
    if (!id.empty() && o.residual_method != id) {
      o.residual_method = id;
      display_->set_from(o);
      update_scene_options();
    }
  });
  connect(display_, &DisplayPanel::changed, this, [this] {
    render::SceneOptions o;
    display_->apply_to(o);
    if (o.residual_method != methods_->current()) methods_->set_current(o.residual_method);
    update_scene_options();
  });
  connect(display_, &DisplayPanel::ball_chosen, this, [this] { ball_auto_ = false; });
  connect(data_panel_, &DataPanel::format_requested, this, &MainWindow::on_change_format);
  markers_ = new MarkerChoice(this);  // a marker file's segment, asked when unclear
  connect(markers_, &MarkerChoice::chosen, this, &MainWindow::open_file);
  connect(markers_, &MarkerChoice::ready, this, [this](const QString& p, const io::ReadOptions& o) {
    if (!groups_->browse(p, o)) job_->run(p, o);  // the groups (--group-by) or the file
  });
  connect(markers_, &MarkerChoice::status_changed, status_text_, &QLabel::setText);
  connect(data_panel_, &DataPanel::markers_requested, this, [this] { markers_->ask(data_); });
  for (ExportAction* e : exports()) {
    connect(e, &ExportAction::done, status_text_, &QLabel::setText);
    // An export's failure replaces any older status; the data set is not its concern.
    connect(e, &ExportAction::failed, this,
            [this](const QString& title, const QString& message, const QString& reason) {
              status_text_->setText(message);
              show_error(title, message, reason);
            });
  }

  // 1500x950, or less on a small or scaled screen (QT_SCALE_FACTOR=2 on
  // 1920x1200 leaves 960x600 logical pixels): never larger than the screen.
  const QRect room = screen() ? screen()->availableGeometry() : QRect(0, 0, 1600, 1000);
  resize(std::min(1500, room.width() * 95 / 100), std::min(950, room.height() * 9 / 10));
  load_settings();
  update_scene_options();
}

MainWindow::~MainWindow() { job_->cancel_and_wait(); }

void MainWindow::build_docks() {
  methods_ = new MethodsPanel(this);
  display_ = new DisplayPanel(this);
  data_panel_ = new DataPanel(this);
  plot_ = new PlotPanel(this);
  docks_ = new DockLayout(this, methods_, data_panel_, plot_, display_);
  groups_ = new GroupsPanel(this);
}

void MainWindow::reset_layout() { docks_->apply_default(); }

void MainWindow::build_menus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  QAction* open = file->addAction(style()->standardIcon(QStyle::SP_DialogOpenButton), tr("&Open…"),
                                  this, &MainWindow::on_open);
  open->setShortcut(QKeySequence::Open);
  recent_ = new RecentFilesMenu(file);
  connect(recent_, &RecentFilesMenu::open_requested, this, &MainWindow::open_file);
  file->addMenu(recent_);
  auto* samples = new SamplesMenu(file);
  connect(samples, &SamplesMenu::open_requested, this, [this](const QString& p) { open_file(p); });
  file->addMenu(samples);
  file->addAction(session_->open_action());
  file->addAction(session_->action());
  file->addSeparator();
  file->addAction(figure_export_->action());
  file->addAction(results_export_->action());
  file->addAction(samples_export_->action());
  file->addSeparator();
  file->addAction(tr("&Quit"), this, &QWidget::close)->setShortcut(QKeySequence::Quit);
  menuBar()->addMenu(subset_->edit_menu());
  menuBar()->addMenu(subset_->samples_menu());

  QMenu* viewm = menuBar()->addMenu(tr("&View"));
  QToolBar* bar = addToolBar(tr("View"));
  bar->setObjectName("view_toolbar");
  bar->setMovable(false);
  bar->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  bar->addAction(open);
  bar->addAction(figure_export_->action());
  bar->addSeparator();
  QAction* reset = viewm->addAction(style()->standardIcon(QStyle::SP_BrowserReload),
                                    tr("&Reset View"), this, [this] { view_->reset_camera(); });
  reset->setShortcut(QKeySequence(Qt::Key_R));
  reset->setToolTip(tr("Automatic camera: the cloud and every axis line in view (r)"));
  bar->addAction(reset);
  bar->addSeparator();
  bar->addWidget(new QLabel(tr(" View: "), bar));
  viewm->addSeparator();
  for (const std::string& name : render::view_names()) {
    const QString n = QString::fromStdString(name);
    QAction* a =
        viewm->addAction(tr("Look from %1").arg(n), this, [this, name] { apply_view(name); });
    a->setIconText(n);
    a->setToolTip(name == "iso" ? tr("Isometric view") : tr("Look from the %1 axis").arg(n));
    bar->addAction(a);
  }
  viewm->addSeparator();
  for (QDockWidget* d : {docks_->methods(), docks_->data(), docks_->plot(), docks_->display()})
    viewm->addAction(d->toggleViewAction());
  viewm->addAction(docks_->reset_action());

  menuBar()->addMenu(new HelpMenu(this));
}

void MainWindow::build_status_bar() {
  status_text_ = new QLabel(tr("Open a file of rotations (File ▸ Open, or drop it here)."), this);
  status_text_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  // A long message is cut at the window's edge and never widens the window.
  status_text_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
  status_text_->setMinimumWidth(1);
  statusBar()->addWidget(status_text_, 1);
  statusBar()->addPermanentWidget(new LoadProgress(job_, this));
}

// The job's status and its outcome in the window.
void MainWindow::wire_load_job() {
  groups_->open_with(job_);  // a group alone, and the groups' errors
  results_export_->set_groups(groups_->model());
  connect(job_, &LoadJob::progress_changed, this, &MainWindow::progress_changed);
  connect(job_, &LoadJob::status_changed, status_text_, &QLabel::setText);
  // The previous file's averages and plot are not shown beside the new file's
  // cloud: greyed and hidden until its own arrive (or it fails or is cancelled).
  connect(job_, &LoadJob::started, this, [this](const QString& path) {
    methods_->setEnabled(false);
    plot_->set_waiting(tr("Plot of %1: waiting for its averages…").arg(QFileInfo(path).fileName()));
  });
  connect(job_, &LoadJob::finished, this, [this] {
    methods_->setEnabled(true);
    plot_->set_waiting({});
  });
  connect(job_, &LoadJob::points_ready, this,
          [this](const std::shared_ptr<render::Scene>& scene,
                 const std::shared_ptr<const RotationSet>& set, const QString& path) {
            render::SceneOptions o = view_->scene().options();
            o.title =
                tr("%1 (%2 rotations; a sample of them drawn while the averages are computed)")
                    .arg(QFileInfo(path).fileName())
                    .arg(set->size())
                    .toStdString();
            view_->show_points_first(scene, set, o);
          });
  connect(job_, &LoadJob::cancelled, view_, &SceneView::drop_points_first);
  connect(job_, &LoadJob::failed, view_, &SceneView::drop_points_first);
  connect(job_, &LoadJob::format_needed, view_, &SceneView::drop_points_first);
  connect(job_, &LoadJob::cancelled, this, [this] {
    status_text_->setText(data_ ? tr("Cancelled; the previous data set is still loaded.")
                                : tr("Cancelled."));
  });
  connect(job_, &LoadJob::failed, this, [this](const QString& path, const QString& message) {
    const QString name = QFileInfo(path).fileName();
    status_text_->setText(
        data_ ? tr("Could not open %1; the previous data set is still loaded.").arg(name)
              : tr("Could not open %1.").arg(name));
    show_error(tr("Cannot open %1").arg(name), message,
               data_ ? tr("The previous data set is still loaded.") : QString());
    emit load_failed(message);
  });
  connect(job_, &LoadJob::format_needed, this,
          [this](const QString& path, const io::ReadOptions& options, const QString& message) {
            status_text_->setText(
                tr("Choose the format of %1: %2").arg(QFileInfo(path).fileName(), message));
            ask_format(path, options);
            emit load_failed(message);
          });
  connect(job_, &LoadJob::loaded, this,
          [this](const std::shared_ptr<Dataset>& data, const std::shared_ptr<render::Scene>& scene,
                 const QString& path, const io::ReadOptions& options) {
            recent_->add(path, options);
            apply_dataset(data, scene);
          });
}

// The plot follows the selection and selects, and greys what the subset
// leaves out, as the view dims it. A brushed range narrows the active subset
// to the samples in it (Shift: adds them), undoably (Edit > Undo, Samples >
// Include All), and its rows are highlighted in the table; a subset the
// brush did not make (an undo, Keep Positive) takes the band away.
void MainWindow::wire_plot() {
  connect(selection_, &SelectionSync::selected_changed, plot_, &PlotPanel::set_current);
  connect(plot_, &PlotPanel::sample_chosen, this, [this](std::size_t i) { selection_->select(i); });
  connect(subset_, &ActiveSubset::shown, this, [this] {
    const std::vector<bool>& included = subset_->model()->included();
    plot_->set_included(included);
    if (plot_->view()->brush() && included != brushed_) plot_->view()->drop_brush();
  });
  connect(plot_, &PlotPanel::range_brushed, this, [this](double x0, double x1, bool add) {
    if (!data_) return;
    const render::PlotSeries& s = plot_->view()->plot().series();
    const std::vector<bool>& now = subset_->model()->included();
    if (now.size() != s.x.size()) return;
    std::size_t in_range = 0;
    const std::vector<bool> mask = brushed_subset(now, s.x, x0, x1, add, in_range);
    // x counts samples (x_whole) or is the time in seconds.
    const QString text = highlight_brushed_rows(data_panel_->table(), s.x, !s.x_whole, x0, x1);
    if (in_range == 0) {
      status_text_->setText(text);
      return;
    }
    const std::size_t kept = std::size_t(std::count(mask.begin(), mask.end(), true));
    brushed_ = mask;
    const QString what = add ? tr("Add the brushed samples (%1 averaged)").arg(kept)
                             : tr("Keep the brushed samples (%1 averaged)").arg(kept);
    const bool changed = subset_->model()->set_included(mask, what);
    status_text_->setText(changed ? text + brushed_status(add, kept) : text);
  });
  connect(plot_, &PlotPanel::brush_cleared, this, [this] {
    selection_->select(view_->selected());  // the table shows the selected row alone again
    status_text_->setText(tr("Brush cleared; the subset stays (Samples ▸ Include All)."));
  });
}

std::vector<ExportAction*> MainWindow::exports() const {
  return {figure_export_, results_export_, samples_export_, session_};
}

void MainWindow::open_file(const QString& path, const io::ReadOptions& options) {
  markers_->open(path, options);  // the markers to fit (the chooser may ask first), then ready()
}

void MainWindow::select_sample(std::optional<std::size_t> index) { selection_->select(index); }

void MainWindow::apply_view(const std::string& name) { view_->apply_view(name); }

void MainWindow::apply_dataset(std::shared_ptr<Dataset> data,
                               std::shared_ptr<render::Scene> scene) {
  data_ = data;
  SampleModel* model = data_panel_->model();
  if (model->residual_method().empty()) methods_->set_current("ri-rv");  // the first data set
  model->set_residual_method(methods_->current());
  data_panel_->set_dataset(data_);
  plot_->set_reference(methods_->current());
  plot_->set_dataset(data_);
  methods_->set_results(data_->results);
  for (ExportAction* e : exports()) e->set_dataset(data_);
  const auto& in = data_->input;
  // The exports may replace no file of the data shown (io::OutputFile checks).
  io::clear_protected_inputs();
  io::protect_input(in.path, "the open data file");
  setWindowTitle(tr("%1 — rotavg").arg(QFileInfo(QString::fromStdString(in.path)).fileName()));

  if (ball_auto_) {  // before the scene is adopted: one options change, one rebuild
    QSignalBlocker quiet(display_);
    display_->set_ball(render::ball_suits(scene->cloud_radius()));
  }
  view_->adopt_scene(std::move(scene),
                     std::shared_ptr<const RotationSet>(data_, &data_->input.set));
  subset_->set_dataset(data_);  // every sample; regions (off the GUI thread) when on
  update_scene_options();
  view_->reset_camera();
  waiting_frame_ = true;
  status_text_->setText(
      tr("%1 rotations loaded. Drag to rotate, Shift-drag or middle button to "
         "pan, wheel to zoom, click a point to select it, Shift+Ctrl-drag a box to "
         "select many, r to reset.")
          .arg(in.set.size()));
  emit dataset_loaded();
}

void MainWindow::update_scene_options() {
  render::SceneOptions o;
  display_->apply_to(o);
  o.methods = methods_->shown();
  if (data_) {
    // The default title of `rotavg render`, so exports match the command line.
    const SubsetModel& subset = *subset_->model();
    const std::string n = std::to_string(data_->input.set.size());
    o.title = QFileInfo(QString::fromStdString(data_->input.path)).fileName().toStdString() + " (" +
              (subset.all() ? n : std::to_string(subset.count()) + " of " + n) + " rotations)";
  }
  try {
    view_->set_options(o);
  } catch (const std::invalid_argument& e) {
    status_text_->setText(QString::fromStdString(e.what()));
  }
}

void MainWindow::show_error(const QString& title, const QString& message,
                            const QString& informative) {
  if (error_box_) error_box_->close();
  error_box_ = new QMessageBox(QMessageBox::Critical, title, message, QMessageBox::Ok, this);
  error_box_->setInformativeText(informative);
  error_box_->setAttribute(Qt::WA_DeleteOnClose);
  error_box_->open();  // window-modal, does not block the event loop
}

void MainWindow::closeEvent(QCloseEvent* e) {
  job_->cancel_and_wait();
  save_settings();
  QMainWindow::closeEvent(e);
}

void MainWindow::dragEnterEvent(QDragEnterEvent* e) {
  const auto urls = e->mimeData()->urls();
  if (!urls.isEmpty() && urls.first().isLocalFile()) e->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* e) {
  const auto urls = e->mimeData()->urls();
  if (urls.isEmpty() || !urls.first().isLocalFile()) return;
  e->acceptProposedAction();
  open_file(urls.first().toLocalFile());
}

void MainWindow::on_open() {
  if (const auto chosen = FormatDialog::ask_open_file(this))
    open_file(chosen->first, chosen->second);
}

void MainWindow::on_change_format() {
  if (!data_) {
    on_open();
    return;
  }
  ask_format(QString::fromStdString(data_->input.path), data_->options);
}

void MainWindow::ask_format(const QString& path, const io::ReadOptions& options) {
  // Window-modal and not blocking: Load opens the file with the chosen options.
  auto* dlg = new FormatDialog(path, options, this);
  dlg->setAttribute(Qt::WA_DeleteOnClose);
  connect(dlg, &QDialog::accepted, this, [this, dlg, path] { open_file(path, dlg->options()); });
  dlg->open();
}

}  // namespace rotavg::widgets
