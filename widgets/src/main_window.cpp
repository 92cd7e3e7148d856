#include "rotavg/widgets/main_window.hpp"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDir>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QFutureWatcher>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QProgressBar>
#include <QPushButton>
#include <QSettings>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QStandardPaths>
#include <QStatusBar>
#include <QStyle>
#include <QTableView>
#include <QTextBrowser>
#include <QTimer>
#include <QToolBar>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>
#include <cmath>
#include <stdexcept>

#include "rotavg/core/angles.hpp"
#include "rotavg/core/generators.hpp"
#include "rotavg/core/io/write_rotations.hpp"
#include "rotavg/core/results_csv.hpp"
#include "rotavg/render/snapshot.hpp"
#include "rotavg/widgets/display_panel.hpp"
#include "rotavg/widgets/format_dialog.hpp"
#include "rotavg/widgets/help_text.hpp"
#include "rotavg/widgets/loader.hpp"
#include "rotavg/widgets/methods_panel.hpp"
#include "rotavg/widgets/sample_model.hpp"
#include "rotavg/widgets/scene_view.hpp"

namespace rotavg::widgets {

namespace {
constexpr int kMaxRecent = 10;

struct Outcome {
  std::shared_ptr<Dataset> data;
  std::shared_ptr<render::Scene>
      scene; // data already set, built off the GUI thread
  QString error;
  bool cancelled = false;
};

std::vector<std::string> all_method_ids() {
  std::vector<std::string> ids;
  for (const auto &m : method_catalog())
    ids.push_back(m.id);
  return ids;
}

QString encode_recent(const QString &path, const io::ReadOptions &o) {
  return QString::fromStdString(o.format) + "|" + (o.degrees ? "deg" : "rad") +
         "|" + path;
}

std::pair<QString, io::ReadOptions> decode_recent(const QString &entry) {
  io::ReadOptions o;
  const QStringList parts = entry.split('|');
  if (parts.size() < 3)
    return {entry, o};
  o.format = parts[0].toStdString();
  o.degrees = parts[1] == "deg";
  return {parts.mid(2).join('|'), o};
}
} // namespace

struct MainWindow::Job {
  QString path;
  io::ReadOptions options;
  std::shared_ptr<std::atomic<bool>> cancel =
      std::make_shared<std::atomic<bool>>(false);
  std::shared_ptr<std::atomic<int>> permille =
      std::make_shared<std::atomic<int>>(0);
  std::shared_ptr<std::atomic<int>> stage =
      std::make_shared<std::atomic<int>>(0);
  // Deleted later: it is the sender of the finished() being handled.
  QFutureWatcher<Outcome> *watcher = new QFutureWatcher<Outcome>;
  ~Job() { watcher->deleteLater(); }
};

MainWindow::MainWindow(QWidget *parent) : QMainWindow(parent) {
  setWindowTitle(tr("rotavg — average rotation"));
  setWindowIcon(QIcon(":/icons/rotavg.png"));
  setAcceptDrops(true);
  setDockOptions(QMainWindow::AnimatedDocks | QMainWindow::AllowTabbedDocks);
  setCorner(Qt::BottomRightCorner, Qt::RightDockWidgetArea);
  setCorner(Qt::TopRightCorner, Qt::RightDockWidgetArea);

  view_ = new SceneView(this);
  setCentralWidget(view_);
  model_ = new SampleModel(this);

  build_docks();
  build_actions();

  status_text_ = new QLabel(
      tr("Open a file of rotations (File ▸ Open, or drop it here)."), this);
  status_text_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  statusBar()->addWidget(status_text_, 1);
  progress_ = new QProgressBar(this);
  progress_->setRange(0, 100);
  progress_->setFixedWidth(220);
  progress_->setFormat(tr("%p %"));
  progress_->hide();
  cancel_button_ = new QPushButton(tr("Cancel"), this);
  cancel_button_->hide();
  connect(cancel_button_, &QPushButton::clicked, this, &MainWindow::cancel);
  statusBar()->addPermanentWidget(progress_);
  statusBar()->addPermanentWidget(cancel_button_);

  poll_timer_ = new QTimer(this);
  poll_timer_->setInterval(40);
  connect(poll_timer_, &QTimer::timeout, this, &MainWindow::poll_job);

  connect(view_, &VtkView::frame_rendered, this, [this] {
    if (waiting_frame_) {
      waiting_frame_ = false;
      emit frame_ready();
    }
  });
  connect(view_, &SceneView::sample_picked, this,
          [this](std::size_t i) { select_sample(i); });
  connect(methods_, &MethodsPanel::shown_changed, this,
          &MainWindow::update_scene_options);
  connect(methods_, &MethodsPanel::current_changed, this,
          [this](const std::string &id) {
            model_->set_residual_method(id);
            update_status_selection();
          });
  connect(display_, &DisplayPanel::changed, this,
          &MainWindow::update_scene_options);
  connect(display_, &DisplayPanel::ball_chosen, this,
          [this] { ball_auto_ = false; });

  resize(1500, 950);
  load_settings();
  update_scene_options();
}

MainWindow::~MainWindow() {
  if (job_) {
    job_->cancel->store(true);
    job_->watcher->waitForFinished();
  }
}

void MainWindow::build_docks() {
  // Methods (bottom left, under the view), Data (bottom right), Display
  // (right).
  methods_ = new MethodsPanel(this);
  auto *methods_dock = new QDockWidget(tr("Methods"), this);
  methods_dock->setObjectName("methods_dock");
  methods_dock->setWidget(methods_);
  addDockWidget(Qt::BottomDockWidgetArea, methods_dock);

  display_ = new DisplayPanel(this);
  auto *display_dock = new QDockWidget(tr("Display"), this);
  display_dock->setObjectName("display_dock");
  display_dock->setWidget(display_);
  addDockWidget(Qt::RightDockWidgetArea, display_dock);

  // Data (bottom): summary and format chooser above the samples.
  auto *data = new QWidget(this);
  auto *v = new QVBoxLayout(data);
  v->setContentsMargins(4, 4, 4, 4);
  auto *top = new QHBoxLayout;
  data_summary_ = new QLabel(tr("No data set."), data);
  data_summary_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  auto *format_button = new QPushButton(tr("Format…"), data);
  format_button->setToolTip(
      tr("Re-parse the file in another format, with a preview"));
  connect(format_button, &QPushButton::clicked, this,
          &MainWindow::on_change_format);
  top->addWidget(data_summary_, 1);
  top->addWidget(format_button);
  v->addLayout(top);
  table_ = new QTableView(data);
  table_->setModel(model_);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->setAlternatingRowColors(true);
  table_->setWordWrap(false);
  table_->verticalHeader()->hide();
  table_->verticalHeader()->setDefaultSectionSize(
      table_->fontMetrics().height() + 6);
  table_->horizontalHeader()->setStretchLastSection(false);
  v->addWidget(table_);
  connect(table_->selectionModel(), &QItemSelectionModel::currentRowChanged,
          this, [this](const QModelIndex &cur) {
            if (syncing_selection_)
              return;
            if (cur.isValid())
              select_sample(std::size_t(cur.row()));
          });
  auto *data_dock = new QDockWidget(tr("Data"), this);
  data_dock->setObjectName("data_dock");
  data_dock->setWidget(data);
  splitDockWidget(methods_dock, data_dock, Qt::Horizontal);
  resizeDocks({methods_dock, data_dock}, {680, 560}, Qt::Horizontal);
  resizeDocks({methods_dock}, {300}, Qt::Vertical);
  resizeDocks({display_dock}, {270}, Qt::Horizontal);
}

void MainWindow::build_actions() {
  QMenu *file = menuBar()->addMenu(tr("&File"));
  QAction *open =
      file->addAction(style()->standardIcon(QStyle::SP_DialogOpenButton),
                      tr("&Open…"), this, &MainWindow::on_open);
  open->setShortcut(QKeySequence::Open);
  recent_menu_ = file->addMenu(tr("Open &Recent"));
  QMenu *samples = file->addMenu(tr("Open &Sample"));
  const std::pair<const char *, QString> sample_names[] = {
      {"case1", tr("Test case 1: 50 rotations about a cone of axes (Table 1)")},
      {"case2", tr("Test case 2: noisy rotations about a mean (Section 4.3)")},
      {"case3",
       tr("Test case 3: π/3 about x, π/2 about y, π about z (Table 2)")},
      {"pendulum",
       tr("Test case 4: pendulum, ~2090 measured frames (Fig. 4)")}};
  for (const auto &[name, text] : sample_names) {
    const QString n = name;
    samples->addAction(text, this, [this, n] { open_file(sample_path(n)); });
  }
  file->addSeparator();
  QAction *fig = file->addAction(
      style()->standardIcon(QStyle::SP_DialogSaveButton), tr("Export &Figure…"),
      this, &MainWindow::on_export_figure);
  fig->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_E));
  file->addAction(tr("Export &Results…"), this, &MainWindow::on_export_results)
      ->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_E));
  file->addSeparator();
  file->addAction(tr("&Quit"), this, &QWidget::close)
      ->setShortcut(QKeySequence::Quit);

  QMenu *viewm = menuBar()->addMenu(tr("&View"));
  QToolBar *bar = addToolBar(tr("View"));
  bar->setObjectName("view_toolbar");
  bar->setMovable(false);
  bar->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  bar->addAction(open);
  bar->addAction(fig);
  bar->addSeparator();
  QAction *reset = viewm->addAction(
      style()->standardIcon(QStyle::SP_BrowserReload), tr("&Reset View"), this,
      [this] { view_->reset_camera(); });
  reset->setShortcut(QKeySequence(Qt::Key_R));
  reset->setToolTip(
      tr("Automatic camera: the cloud and every axis line in view (r)"));
  bar->addAction(reset);
  bar->addSeparator();
  bar->addWidget(new QLabel(tr(" View: "), bar));
  viewm->addSeparator();
  for (const std::string &name : render::view_names()) {
    const QString n = QString::fromStdString(name);
    QAction *a = viewm->addAction(tr("Look from %1").arg(n), this,
                                  [this, name] { view_->apply_view(name); });
    a->setIconText(n);
    a->setToolTip(name == "iso" ? tr("Isometric view")
                                : tr("Look from the %1 axis").arg(n));
    bar->addAction(a);
  }
  viewm->addSeparator();
  for (QDockWidget *d : findChildren<QDockWidget *>())
    viewm->addAction(d->toggleViewAction());

  QMenu *help = menuBar()->addMenu(tr("&Help"));
  help->addAction(tr("&Methods…"), this, &MainWindow::on_help_methods);
  help->addAction(tr("&About rotavg"), this, &MainWindow::on_about);
}

QString MainWindow::sample_path(const QString &name) {
  QStringList dirs;
  if (qEnvironmentVariableIsSet("ROTAVG_DATA_DIR"))
    dirs << qEnvironmentVariable("ROTAVG_DATA_DIR");
  const QString app_dir = QCoreApplication::applicationDirPath();
  dirs << app_dir + "/../share/rotavg/datasets"
       << QStringLiteral(ROTAVG_SOURCE_DATA_DIR);
  for (const QString &d : dirs) {
    const QString p = QDir(d).filePath(name + ".csv");
    if (QFileInfo::exists(p))
      return QDir::cleanPath(p);
  }
  // Not installed: write it from the generators (the same data as bundled).
  const QString cache =
      QStandardPaths::writableLocation(QStandardPaths::CacheLocation);
  QDir().mkpath(cache);
  const QString p = QDir(cache).filePath(name + ".csv");
  if (!QFileInfo::exists(p)) {
    RotationSet set;
    if (name == "case1") {
      set = generate_case1();
    } else if (name == "case2") {
      set = generate_case2(100, 0.2, case2_default_mean(), 1);
    } else if (name == "case3") {
      set = generate_case3();
    } else {
      set = generate_pendulum();
    }
    io::write_rotations_file(p.toStdString(), set, "quat-wxyz",
                             "sample " + name.toStdString() +
                                 " written by rotavg-gui");
  }
  return p;
}

void MainWindow::open_file(const QString &path,
                           const io::ReadOptions &options) {
  if (job_) {
    // One job at a time: stop the current one, then open this.
    queued_ = {path, options};
    cancel();
    return;
  }
  job_ = std::make_unique<Job>();
  job_->path = path;
  job_->options = options;
  auto cancel = job_->cancel;
  auto permille = job_->permille;
  auto stage = job_->stage;
  const std::string p = path.toStdString();
  connect(job_->watcher, &QFutureWatcher<Outcome>::finished, this,
          &MainWindow::finish_job);
  job_->watcher->setFuture(
      QtConcurrent::run([p, options, cancel, permille, stage]() {
        Outcome out;
        try {
          auto data = std::make_shared<Dataset>();
          data->options = options;
          // Loading is 70 % of the bar, the methods the rest.
          io::ReadControl control; // the core reader, as `rotavg average` reads
          control.cancel = cancel.get();
          control.progress = [&](double f) {
            permille->store(int(std::lround(700 * f)));
          };
          data->input = io::read_rotations(p, options, control);
          stage->store(1);
          data->results = compute_methods(
              all_method_ids(), data->input.set, cancel.get(), [&](double f) {
                permille->store(700 + int(std::lround(280 * f)));
              });
          // VTK objects without GL: safe to prepare here; only drawing is on
          // the GUI thread.
          out.scene = std::make_shared<render::Scene>();
          out.scene->set_data(data->input.set, data->results);
          permille->store(1000);
          out.data = std::move(data);
        } catch (const Cancelled &) {
          out.cancelled = true;
        } catch (const io::ReadCancelled &) {
          out.cancelled = true;
        } catch (const std::exception &e) {
          out.error = QString::fromStdString(e.what());
        }
        return out;
      }));
  progress_->setValue(0);
  progress_->show();
  cancel_button_->show();
  cancel_button_->setEnabled(true);
  status_text_->setText(tr("Loading %1…").arg(QFileInfo(path).fileName()));
  poll_timer_->start();
}

void MainWindow::cancel() {
  if (!job_)
    return;
  job_->cancel->store(true);
  cancel_button_->setEnabled(false);
  status_text_->setText(tr("Cancelling…"));
}

void MainWindow::poll_job() {
  if (!job_)
    return;
  const int pct = job_->permille->load() / 10;
  if (pct != progress_->value()) {
    progress_->setValue(pct);
    emit progress_changed(pct);
  }
  if (!job_->cancel->load()) {
    status_text_->setText(
        job_->stage->load() == 0
            ? tr("Loading %1…").arg(QFileInfo(job_->path).fileName())
            : tr("Computing the averages…"));
  }
}

void MainWindow::finish_job() {
  poll_timer_->stop();
  Outcome out = job_->watcher->result();
  const QString path = job_->path;
  const io::ReadOptions options = job_->options;
  job_.reset();
  progress_->hide();
  cancel_button_->hide();

  if (out.cancelled) {
    status_text_->setText(
        data_ ? tr("Cancelled; the previous data set is still loaded.")
              : tr("Cancelled."));
  } else if (!out.error.isEmpty()) {
    status_text_->setText(
        data_ ? tr("Could not open %1; the previous data set is still loaded.")
                    .arg(QFileInfo(path).fileName())
              : tr("Could not open %1.").arg(QFileInfo(path).fileName()));
    show_error(tr("Cannot open %1").arg(QFileInfo(path).fileName()), out.error);
    emit load_failed(out.error);
  } else {
    emit progress_changed(100);
    add_recent(path, options);
    apply_dataset(std::move(out.data), std::move(out.scene));
  }
  if (queued_) {
    auto [p, o] = *queued_;
    queued_.reset();
    open_file(p, o);
  }
}

void MainWindow::apply_dataset(std::shared_ptr<Dataset> data,
                               std::shared_ptr<render::Scene> scene) {
  data_ = data;
  model_->set_dataset(data_);
  if (model_->residual_method().empty())
    methods_->set_current("ri-rv");
  model_->set_residual_method(methods_->current());
  methods_->set_results(data_->results);
  table_->setColumnHidden(SampleModel::Label, data_->input.set.labels.empty());
  table_->setColumnHidden(SampleModel::Weight, !data_->input.set.weighted());
  table_->resizeColumnsToContents();
  // The input column can be long (9 matrix entries): cap it, the tooltip has it
  // all.
  table_->setColumnWidth(
      SampleModel::Input,
      std::min(table_->columnWidth(SampleModel::Input),
               table_->fontMetrics().horizontalAdvance(QString(28, '0'))));

  const auto &in = data_->input;
  QString summary = tr("<b>%1</b> — %2 rotations, format %3%4")
                        .arg(QFileInfo(QString::fromStdString(in.path))
                                 .fileName()
                                 .toHtmlEscaped())
                        .arg(in.set.size())
                        .arg(QString::fromStdString(in.format))
                        .arg(in.set.weighted() ? tr(", weighted") : QString());
  if (!in.warnings.empty()) {
    summary +=
        tr(" — <span style='color:#9a6700'>%1 warning(s): %2</span>")
            .arg(in.warnings.size())
            .arg(QString::fromStdString(in.warnings.front()).toHtmlEscaped());
  }
  data_summary_->setText(summary);
  setWindowTitle(
      tr("%1 — rotavg")
          .arg(QFileInfo(QString::fromStdString(in.path)).fileName()));

  if (!scene) {
    scene = std::make_shared<render::Scene>();
    scene->set_data(in.set, data_->results);
  }
  if (ball_auto_) { // before the scene is adopted: one options change, one
                    // rebuild
    QSignalBlocker quiet(display_);
    display_->set_ball(render::ball_suits(scene->cloud_radius()));
  }
  view_->adopt_scene(std::move(scene), std::shared_ptr<const RotationSet>(
                                           data_, &data_->input.set));
  update_scene_options();
  view_->reset_camera();
  waiting_frame_ = true;
  status_text_->setText(
      tr("%1 rotations loaded. Drag to rotate, Shift-drag or middle button to "
         "pan, wheel to zoom, click a point to select it, r to reset.")
          .arg(in.set.size()));
  emit dataset_loaded();
}

void MainWindow::update_scene_options() {
  render::SceneOptions o;
  display_->apply_to(o);
  o.methods = methods_->shown();
  if (data_) {
    // The default title of `rotavg render`, so exports match the command line.
    o.title = QFileInfo(QString::fromStdString(data_->input.path))
                  .fileName()
                  .toStdString() +
              " (" + std::to_string(data_->input.set.size()) + " rotations)";
  }
  try {
    view_->set_options(o);
  } catch (const std::invalid_argument &e) {
    status_text_->setText(QString::fromStdString(e.what()));
  }
}

void MainWindow::select_sample(std::optional<std::size_t> index) {
  if (!data_ || (index && *index >= data_->input.set.size()))
    index.reset();
  view_->set_selected(index);
  syncing_selection_ = true;
  if (index) {
    const QModelIndex mi = model_->index(int(*index), 0);
    table_->selectionModel()->setCurrentIndex(
        mi, QItemSelectionModel::ClearAndSelect | QItemSelectionModel::Rows);
    table_->scrollTo(mi);
  } else {
    table_->clearSelection();
  }
  syncing_selection_ = false;
  update_status_selection();
}

void MainWindow::update_status_selection() {
  const auto sel = view_->selected();
  if (!data_ || !sel)
    return;
  const auto &set = data_->input.set;
  const std::size_t i = *sel;
  const AxisAngle aa = axis_angle_from_quat(set.rotations[i]);
  QString text = tr("Sample %1").arg(i);
  if (i < set.labels.size())
    text += tr(" (%1)").arg(QString::fromStdString(set.labels[i]));
  text += tr(" · angle %1° · axis [%2, %3, %4] · residual:")
              .arg(aa.angle * kDegPerRad, 0, 'f', 3)
              .arg(aa.axis.x(), 0, 'f', 4)
              .arg(aa.axis.y(), 0, 'f', 4)
              .arg(aa.axis.z(), 0, 'f', 4);
  for (const MethodResult &m : data_->results) {
    if (m.status == rotavg::Status::failed)
      continue;
    text +=
        QString(" %1 %2°")
            .arg(QString::fromStdString(m.id))
            .arg(geodesic_distance(m.rotation, set.rotations[i]) * kDegPerRad,
                 0, 'f', 3);
  }
  status_text_->setText(text);
}

void MainWindow::show_error(const QString &title, const QString &message) {
  last_error_ = message;
  if (error_box_)
    error_box_->close();
  error_box_ = new QMessageBox(QMessageBox::Critical, title, message,
                               QMessageBox::Ok, this);
  error_box_->setInformativeText(
      data_ ? tr("The previous data set is still loaded.") : QString());
  error_box_->setAttribute(Qt::WA_DeleteOnClose);
  error_box_->open(); // window-modal, does not block the event loop
}

void MainWindow::add_recent(const QString &path,
                            const io::ReadOptions &options) {
  QSettings s;
  QStringList recent = s.value("recent").toStringList();
  const QString abs = QFileInfo(path).absoluteFilePath();
  recent.erase(std::remove_if(recent.begin(), recent.end(),
                              [&](const QString &e) {
                                return decode_recent(e).first == abs;
                              }),
               recent.end());
  recent.prepend(encode_recent(abs, options));
  while (recent.size() > kMaxRecent)
    recent.removeLast();
  s.setValue("recent", recent);
  rebuild_recent_menu();
}

void MainWindow::rebuild_recent_menu() {
  recent_menu_->clear();
  const QStringList recent = QSettings().value("recent").toStringList();
  for (const QString &e : recent) {
    const auto [path, options] = decode_recent(e);
    QAction *a = recent_menu_->addAction(
        QFileInfo(path).fileName() + "   " +
        QDir::toNativeSeparators(QFileInfo(path).path()));
    connect(a, &QAction::triggered, this,
            [this, p = path, o = options] { open_file(p, o); });
  }
  if (recent.isEmpty())
    recent_menu_->addAction(tr("(none)"))->setEnabled(false);
  recent_menu_->addSeparator();
  recent_menu_->addAction(tr("Clear"), this, [this] {
    QSettings().remove("recent");
    rebuild_recent_menu();
  });
}

void MainWindow::load_settings() {
  QSettings s;
  restoreGeometry(s.value("window/geometry").toByteArray());
  restoreState(s.value("window/state").toByteArray());
  render::SceneOptions o;
  o.point_size = s.value("display/point_size", o.point_size).toDouble();
  o.color_by =
      render::ColorBy(s.value("display/color_by", int(o.color_by)).toInt());
  o.residual_method =
      s.value("display/residual_method", "ri-rv").toString().toStdString();
  o.show_ball = s.value("display/ball", o.show_ball).toBool();
  ball_auto_ = s.value("display/ball_auto", true).toBool();
  o.show_axes = s.value("display/axes", o.show_axes).toBool();
  o.show_grid = s.value("display/grid", o.show_grid).toBool();
  o.show_legend = s.value("display/legend", o.show_legend).toBool();
  o.show_results_text =
      s.value("display/results_text", o.show_results_text).toBool();
  o.axis_length = s.value("display/axis_length", o.axis_length).toDouble();
  display_->set_from(o);
  if (s.contains("methods/shown")) {
    std::vector<std::string> ids;
    for (const QString &id : s.value("methods/shown").toStringList())
      ids.push_back(id.toStdString());
    methods_->set_shown(ids);
  }
  rebuild_recent_menu();
}

void MainWindow::save_settings() const {
  QSettings s;
  s.setValue("window/geometry", saveGeometry());
  s.setValue("window/state", saveState());
  render::SceneOptions o;
  display_->apply_to(o);
  s.setValue("display/point_size", o.point_size);
  s.setValue("display/color_by", int(o.color_by));
  s.setValue("display/residual_method",
             QString::fromStdString(o.residual_method));
  s.setValue("display/ball", o.show_ball);
  s.setValue("display/ball_auto", ball_auto_);
  s.setValue("display/axes", o.show_axes);
  s.setValue("display/grid", o.show_grid);
  s.setValue("display/legend", o.show_legend);
  s.setValue("display/results_text", o.show_results_text);
  s.setValue("display/axis_length", o.axis_length);
  QStringList shown;
  for (const auto &id : methods_->shown())
    shown << QString::fromStdString(id);
  s.setValue("methods/shown", shown);
}

void MainWindow::closeEvent(QCloseEvent *e) {
  if (job_) {
    job_->cancel->store(true);
    job_->watcher->waitForFinished();
  }
  save_settings();
  QMainWindow::closeEvent(e);
}

void MainWindow::dragEnterEvent(QDragEnterEvent *e) {
  const auto urls = e->mimeData()->urls();
  if (!urls.isEmpty() && urls.first().isLocalFile())
    e->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent *e) {
  const auto urls = e->mimeData()->urls();
  if (urls.isEmpty() || !urls.first().isLocalFile())
    return;
  e->acceptProposedAction();
  open_file(urls.first().toLocalFile());
}

void MainWindow::on_open() {
  // The file dialog's filters are the formats of `rotavg average --format`.
  QStringList filters;
  std::vector<std::string> formats = io::supported_formats();
  for (const std::string &f : formats) {
    filters << FormatDialog::describe(f) + " [" + QString::fromStdString(f) +
                   "] (*.csv *.tsv *.txt *.dat)";
  }
  filters << tr("All files (*)");
  QSettings s;
  QString selected = filters.first();
  const QString path = QFileDialog::getOpenFileName(
      this, tr("Open rotations"),
      s.value("last_dir", QDir::homePath()).toString(), filters.join(";;"),
      &selected);
  if (path.isEmpty())
    return;
  s.setValue("last_dir", QFileInfo(path).path());
  io::ReadOptions o;
  const int k = int(filters.indexOf(selected));
  if (k >= 0 && k < int(formats.size()))
    o.format = formats[std::size_t(k)];
  open_file(path, o);
}

void MainWindow::on_change_format() {
  if (!data_) {
    on_open();
    return;
  }
  const QString path = QString::fromStdString(data_->input.path);
  FormatDialog dlg(path, data_->options, this);
  if (dlg.exec() == QDialog::Accepted)
    open_file(path, dlg.options());
}

void MainWindow::export_figure(const QString &path, int width, int height) {
  // The render module renders a clone of the view's scene (same data, options
  // and camera) in a window of its own. This process has a display: x11, not
  // OSMesa, whose GL redirection must stay out of the GUI process.
  const std::string p = path.toStdString();
  const QString ext = QFileInfo(path).suffix().toLower();
  if (ext == "svg" || ext == "pdf" || ext == "eps") {
    render::export_vector(view_->scene(),
                          render::parse_format(ext.toStdString()), width,
                          height, p, render::Backend::x11);
  } else if (!ext.isEmpty() &&
             ext != "png") { // a PNG named .jpg would not be what it says
    throw std::invalid_argument(
        p + ": '." + ext.toStdString() +
        "' is not a figure format (png, svg, pdf, eps)");
  } else {
    render::render_png(view_->scene(), width, height, p, render::Backend::x11);
  }
  view_->request_render(); // the export's window made its own context current
}

void MainWindow::on_export_figure() {
  if (!data_) {
    show_error(tr("Export Figure"), tr("Open a data set first."));
    return;
  }
  QSettings s;
  QString selected;
  const QString base =
      QFileInfo(QString::fromStdString(data_->input.path)).completeBaseName();
  QString path = QFileDialog::getSaveFileName(
      this, tr("Export figure"),
      QDir(s.value("last_export_dir", QDir::homePath()).toString())
          .filePath(base + ".png"),
      tr("PNG image (*.png);;SVG vector figure (*.svg);;PDF vector figure "
         "(*.pdf);;"
         "EPS vector figure (*.eps)"),
      &selected);
  if (path.isEmpty())
    return;
  s.setValue("last_export_dir", QFileInfo(path).path());
  if (QFileInfo(path).suffix().isEmpty()) {
    path += selected.contains("svg")   ? ".svg"
            : selected.contains("pdf") ? ".pdf"
            : selected.contains("eps") ? ".eps"
                                       : ".png";
  }
  int w = s.value("export/width", 1600).toInt(),
      h = s.value("export/height", 1200).toInt();
  {
    QDialog dlg(this);
    dlg.setWindowTitle(tr("Figure size"));
    auto *form = new QFormLayout(&dlg);
    auto *ws = new QSpinBox(&dlg);
    auto *hs = new QSpinBox(&dlg);
    for (QSpinBox *sb : {ws, hs}) {
      sb->setRange(16, render::max_snapshot_size);
      sb->setSuffix(tr(" px"));
    }
    ws->setValue(w);
    hs->setValue(h);
    form->addRow(tr("Width"), ws);
    form->addRow(tr("Height"), hs);
    auto *bb = new QDialogButtonBox(
        QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &dlg);
    connect(bb, &QDialogButtonBox::accepted, &dlg, &QDialog::accept);
    connect(bb, &QDialogButtonBox::rejected, &dlg, &QDialog::reject);
    form->addRow(bb);
    if (dlg.exec() != QDialog::Accepted)
      return;
    w = ws->value();
    h = hs->value();
    s.setValue("export/width", w);
    s.setValue("export/height", h);
  }
  try {
    QApplication::setOverrideCursor(Qt::WaitCursor);
    export_figure(path, w, h);
    QApplication::restoreOverrideCursor();
    status_text_->setText(
        tr("Figure written to %1 (%2 × %3).").arg(path).arg(w).arg(h));
  } catch (const std::exception &e) {
    QApplication::restoreOverrideCursor();
    show_error(tr("Export Figure"), QString::fromStdString(e.what()));
  }
}

void MainWindow::export_results(const QString &path) {
  if (!data_)
    throw std::runtime_error("no data set loaded");
  write_results_file(path.toStdString(), data_->input, data_->results);
}

void MainWindow::on_export_results() {
  if (!data_) {
    show_error(tr("Export Results"), tr("Open a data set first."));
    return;
  }
  QSettings s;
  QString selected;
  const QString base =
      QFileInfo(QString::fromStdString(data_->input.path)).completeBaseName();
  QString path = QFileDialog::getSaveFileName(
      this, tr("Export results"),
      QDir(s.value("last_export_dir", QDir::homePath()).toString())
          .filePath(base + "-averages.json"),
      tr("JSON, as rotavg average --json (*.json);;CSV table (*.csv)"),
      &selected);
  if (path.isEmpty())
    return;
  if (QFileInfo(path).suffix().isEmpty())
    path += selected.contains("CSV") ? ".csv" : ".json";
  s.setValue("last_export_dir", QFileInfo(path).path());
  try {
    export_results(path);
    status_text_->setText(tr("Results written to %1.").arg(path));
  } catch (const std::exception &e) {
    show_error(tr("Export Results"), QString::fromStdString(e.what()));
  }
}

void MainWindow::on_help_methods() {
  QDialog dlg(this);
  dlg.setWindowTitle(tr("The averaging methods"));
  auto *v = new QVBoxLayout(&dlg);
  auto *text = new QTextBrowser(&dlg);
  text->setOpenExternalLinks(true);
  text->setHtml(methods_help_html());
  v->addWidget(text);
  auto *bb = new QDialogButtonBox(QDialogButtonBox::Close, &dlg);
  connect(bb, &QDialogButtonBox::rejected, &dlg, &QDialog::reject);
  v->addWidget(bb);
  dlg.resize(760, 640);
  dlg.exec();
}

void MainWindow::on_about() {
  QMessageBox::about(
      this, tr("About rotavg"),
      tr("<h3>rotavg %1</h3>"
         "<p>The average of a set of 3D rotations by every method of</p>"
         "<p>I. Sharf, A. Wolf, M. B. Rubin, <i>Arithmetic and geometric "
         "solutions for "
         "average rigid-body rotation</i>, Mechanism and Machine Theory "
         "(2010).</p>"
         "<p>plus the geodesic L1 median (Hartley et al., CVPR 2011). The same "
         "numbers and "
         "figures are available headless: <code>rotavg average</code>, "
         "<code>rotavg render</code>.</p>")
          .arg(ROTAVG_VERSION));
}

} // namespace rotavg::widgets
