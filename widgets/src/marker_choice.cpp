#include "rotavg/widgets/marker_choice.hpp"

#include <QFileInfo>
#include <QSettings>
#include <QWidget>
#include <exception>

#include "rotavg/core/io/read_markers.hpp"
#include "rotavg/core/markers_rigidity.hpp"
#include "rotavg/core/markers_survey.hpp"
#include "rotavg/widgets/marker_chooser.hpp"

namespace rotavg::widgets {

namespace {
constexpr const char* kGroup = "marker_choice";

bool is_marker_file(const QString& path) {
  const QString suffix = QFileInfo(path).suffix().toLower();
  return suffix == "c3d" || suffix == "trc";
}

QString key_of(const QString& path) {
  QString k = QFileInfo(path).absoluteFilePath();
  return k.replace('/', '|');  // QSettings reads '/' as a group
}

// Ask when the data holds several candidate clusters, or one that a fit of
// every marker is not (markers_rigidity.hpp refuses it); with none found there
// is nothing to offer: the loader's refusal says what to do.
bool needs_choice(const MarkerTrajectories& data, const MarkerSurvey& s) {
  if (s.clusters.size() != 1) return s.clusters.size() > 1;
  try {
    return !check_rigidity(data, fit_markers(data)).rigid();
  } catch (const std::exception&) {
    return false;  // no fit at all: the loader says why
  }
}
}  // namespace

MarkerChoice::MarkerChoice(QWidget* window) : QObject(window), window_(window) {}

void MarkerChoice::forget_all() {
  QSettings settings;
  settings.remove(kGroup);
}

std::optional<io::ReadOptions> MarkerChoice::resolve(const QString& path,
                                                     const io::ReadOptions& options) {
  if (!is_marker_file(path) || !options.markers.empty()) return options;
  QSettings settings;
  settings.beginGroup(kGroup);
  const QString key = key_of(path);
  if (settings.contains(key + "/markers")) {
    io::ReadOptions o = options;
    o.markers = settings.value(key + "/markers").toString().toStdString();
    o.relative_to = settings.value(key + "/relative_to").toString().toStdString();
    return o;
  }
  settings.endGroup();
  MarkerTrajectories data;
  try {
    data = io::read_markers(path.toStdString());
  } catch (const io::InputError&) {
    return options;  // the loader reports what is wrong with the file
  }
  MarkerSurvey survey = survey_markers(data);
  if (!needs_choice(data, survey)) return options;
  open_chooser(path, options, data, survey);
  return std::nullopt;
}

void MarkerChoice::ask(const std::shared_ptr<const Dataset>& data) {
  if (data) ask(QString::fromStdString(data->input.path), data->options);
}

void MarkerChoice::ask(const QString& path, const io::ReadOptions& options) {
  MarkerTrajectories data;
  try {
    data = io::read_markers(path.toStdString());
  } catch (const io::InputError&) {
    emit chosen(path, options);  // the loader shows the error
    return;
  }
  open_chooser(path, options, data, survey_markers(data));
}

void MarkerChoice::open_chooser(const QString& path, const io::ReadOptions& options,
                                const MarkerTrajectories& data, const MarkerSurvey& survey) {
  auto* dlg = new MarkerChooser(path, data, survey, options, window_);
  dlg->setAttribute(Qt::WA_DeleteOnClose);
  connect(dlg, &QDialog::accepted, this, [this, dlg, path] {
    const io::ReadOptions o = dlg->options();
    QSettings settings;
    settings.beginGroup(kGroup);
    settings.setValue(key_of(path) + "/markers", QString::fromStdString(o.markers));
    settings.setValue(key_of(path) + "/relative_to", QString::fromStdString(o.relative_to));
    settings.endGroup();
    emit chosen(path, o);
  });
  dlg->open();
}

}  // namespace rotavg::widgets
