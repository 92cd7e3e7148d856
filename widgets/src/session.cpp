#include "rotavg/widgets/session.hpp"

#include <vtkCamera.h>
#include <vtkRenderer.h>

#include <QAction>
#include <QDir>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QSettings>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "rotavg/core/io/output_file.hpp"
#include "rotavg/core/request/analysis_request.hpp"
#include "rotavg/core/request/select.hpp"
#include "rotavg/render/figure_request.hpp"
#include "rotavg/render/scene.hpp"
#include "rotavg/widgets/active_subset.hpp"
#include "rotavg/widgets/file_dialogs.hpp"
#include "rotavg/widgets/main_window.hpp"
#include "rotavg/widgets/methods_panel.hpp"
#include "rotavg/widgets/render_command_line.hpp"
#include "rotavg/widgets/scene_view.hpp"
#include "rotavg/widgets/subset_model.hpp"

namespace rotavg::widgets {

namespace {

constexpr int kVersion = 1;

// The options of `value` that are not at their defaults, by their keys.
template <typename R>
nlohmann::json table_json(const request::OptionTable<R>& table, const R& value) {
  nlohmann::json out = nlohmann::json::object();
  for (const request::Option<R>& o : table)
    if (!o.is_default(value)) out[o.key] = o.get(value);
  return out;
}

// Reads back what table_json wrote; every key must be the table's and every value
// one its `set` takes (the refusal names the flag and the value).
template <typename R>
R table_value(const request::OptionTable<R>& table, const nlohmann::json& in,
              const std::string& group) {
  R value;
  if (in.is_null()) return value;
  if (!in.is_object()) throw std::invalid_argument("\"" + group + "\" is not an object");
  for (const auto& [key, text] : in.items()) {
    const auto it = std::find_if(table.begin(), table.end(),
                                 [&](const request::Option<R>& o) { return o.key == key; });
    if (it == table.end())
      throw std::invalid_argument("unknown option \"" + group + "." + key + "\"");
    if (!text.is_string())
      throw std::invalid_argument("\"" + group + "." + key + "\" is not a text");
    it->set(value, text.template get<std::string>());
  }
  return value;
}

}  // namespace

struct Session::Pending {
  request::SelectionRequest selection;
  render::Camera camera;
  render::Lens lens;
  bool has_camera = false;
};

Session::Session(MainWindow* window, SceneView* view, MethodsPanel* methods, ActiveSubset* subset)
    : ExportAction(tr("Save Session"), window),
      main_(window),
      view_(view),
      methods_(methods),
      subset_(subset),
      open_(new QAction(tr("Open &Session…"), this)) {
  setObjectName("session");
  action()->setText(tr("Save Sessi&on…"));
  action()->setToolTip(
      tr("The data file, its options, the subset, the methods drawn, the camera "
         "and the layout, as a .rotavg.json to open again"));
  open_->setToolTip(tr("Open a .rotavg.json saved with Save Session: the same view and numbers"));
  connect(open_, &QAction::triggered, this, &Session::ask_open);
  connect(main_, &MainWindow::dataset_loaded, this, &Session::restore_after_load);
}

void Session::save(const QString& path) const {
  const auto data = subset_->model()->dataset();
  if (!data) throw std::runtime_error("no data set loaded");
  nlohmann::json doc;
  doc["rotavg_session"] = kVersion;
  nlohmann::json& analysis = doc["analysis"];
  analysis["path"] =
      QFileInfo(QString::fromStdString(data->input.path)).absoluteFilePath().toStdString();
  analysis["read"] = table_json(request::read_option_table(), data->options);
  // The samples the shown averages are of, as --exclude-rows (exact, needs no average).
  analysis["selection"] = table_json(request::selection_option_table(),
                                     request::selection_keeping(subset_->shown_included()));
  request::ConfidenceRequest confidence;
  confidence.level = methods_->confidence_level();
  analysis["confidence"] = table_json(request::confidence_option_table(), confidence);
  render::FigureRequest figure;
  QStringList shown;
  for (const std::string& id : methods_->shown()) shown << QString::fromStdString(id);
  figure.methods = shown.isEmpty() ? "none" : shown.join(',').toStdString();
  const CameraPose c = camera_pose(view_->scene());
  figure.camera = render::camera_text({c.position, c.focal, c.up});
  figure.lens = render::lens_text({c.parallel, c.parallel ? c.parallel_scale : c.view_angle});
  doc["figure"] = table_json(render::figure_option_table(), figure);
  doc["layout"] = main_->saveState().toBase64().toStdString();
  io::write_output_file(path.toStdString(), doc.dump(2) + "\n");
}

void Session::open(const QString& path) {
  // Everything is read and checked first: a bad file changes nothing.
  const std::string name = path.toStdString();
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly))
    throw std::runtime_error(name + ": " + f.errorString().toStdString());
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(f.readAll().toStdString());
  } catch (const nlohmann::json::parse_error& e) {
    throw std::runtime_error(name + ": not a session (not JSON: " + e.what() + ")");
  }
  try {
    if (!doc.is_object() || !doc.contains("rotavg_session"))
      throw std::invalid_argument("not a session of rotavg (no \"rotavg_session\")");
    if (doc["rotavg_session"] != kVersion)
      throw std::invalid_argument("session version " + doc["rotavg_session"].dump() +
                                  " (this rotavg reads " + std::to_string(kVersion) + ")");
    const nlohmann::json& a = doc.value("analysis", nlohmann::json::object());
    if (!a.is_object() || !a.contains("path") || !a["path"].is_string())
      throw std::invalid_argument("no \"analysis.path\" (the data file)");
    const io::ReadOptions read =
        table_value(request::read_option_table(), a.value("read", nlohmann::json()), "read");
    auto pending = std::make_shared<Pending>();
    pending->selection = table_value(request::selection_option_table(),
                                     a.value("selection", nlohmann::json()), "selection");
    const request::ConfidenceRequest confidence = table_value(
        request::confidence_option_table(), a.value("confidence", nlohmann::json()), "confidence");
    const render::FigureRequest figure =
        table_value(render::figure_option_table(), doc.value("figure", nlohmann::json()), "figure");
    const std::vector<std::string> shown = render::parse_methods(figure.methods);
    if (!figure.camera.empty()) {
      pending->camera = render::parse_camera(figure.camera);
      pending->lens = figure.lens.empty() ? render::Lens{} : render::parse_lens(figure.lens);
      pending->has_camera = true;
    }
    const QByteArray layout =
        QByteArray::fromBase64(QByteArray::fromStdString(doc.value("layout", std::string())));
    const QString data = QString::fromStdString(a["path"].get<std::string>());
    if (!QFileInfo(data).isFile())
      throw std::invalid_argument("its data file " + data.toStdString() + " is not there");
    // Then the window: layout, methods, regions, and the file (the rest when it has loaded).
    if (!layout.isEmpty()) main_->restoreState(layout);
    methods_->set_shown(shown);
    methods_->set_confidence_level(confidence.level);
    pending_ = std::move(pending);
    main_->open_file(data, read);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(name + ": " + e.what());
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(name + ": not a session (" + e.what() + ")");
  }
}

void Session::restore_after_load() {
  const std::shared_ptr<Pending> p = std::move(pending_);
  pending_.reset();
  const auto data = subset_->model()->dataset();
  if (!p || !data) return;
  try {
    if (request::selection_text(p->selection) != request::selection_text({})) {
      const SelectionResult kept = request::select(p->selection, data->input.set);
      std::vector<bool> mask(data->input.set.size(), false);
      for (std::size_t i : kept.index) mask[i] = true;
      subset_->model()->set_included(mask, tr("Open Session"));
    }
  } catch (const std::invalid_argument& e) {
    emit failed(title(), tr("The session's subset does not fit the data file."),
                QString::fromStdString(e.what()));
  }
  if (p->has_camera) {
    view_->scene().set_camera(p->camera.position, p->camera.focal, p->camera.up);
    vtkCamera* cam = view_->scene().renderer()->GetActiveCamera();
    cam->SetParallelProjection(p->lens.parallel);
    if (p->lens.parallel)
      cam->SetParallelScale(p->lens.value);
    else
      cam->SetViewAngle(p->lens.value);
    view_->request_render();
  }
}

void Session::run() {
  const QString path = ask_save_path(tr("Save session"), data_base_name() + ".rotavg.json",
                                     {{tr("rotavg session"), "rotavg.json"}});
  if (path.isEmpty()) return;
  try {
    save(path);
    emit done(tr("Session written to %1.").arg(path));
  } catch (const std::exception& e) {
    report_failure(path, QString::fromStdString(e.what()));
  }
}

void Session::ask_open() {
  QSettings s;
  std::unique_ptr<QFileDialog> dlg(make_file_dialog(
      main_, tr("Open session"), s.value("last_export_dir", QDir::homePath()).toString()));
  dlg->setAcceptMode(QFileDialog::AcceptOpen);
  dlg->setFileMode(QFileDialog::ExistingFile);
  dlg->setNameFilters({tr("rotavg session (*.rotavg.json)"), tr("All files (*)")});
  if (dlg->exec() != QDialog::Accepted || dlg->selectedFiles().isEmpty()) return;
  const QString path = dlg->selectedFiles().first();
  try {
    open(path);
  } catch (const std::exception& e) {
    emit failed(tr("Open Session"),
                tr("Could not open the session %1.").arg(QFileInfo(path).fileName()),
                QString::fromStdString(e.what()));
  }
}

}  // namespace rotavg::widgets
