#include "rotavg/widgets/marker_choice.hpp"

#include <QFile>
#include <QFileInfo>
#include <QSettings>
#include <QWidget>
#include <exception>

#include "rotavg/core/io/read_markers.hpp"
#include "rotavg/core/io/sniff.hpp"
#include "rotavg/core/markers_rigidity.hpp"
#include "rotavg/core/markers_survey.hpp"
#include "rotavg/widgets/marker_chooser.hpp"

namespace rotavg::widgets {

namespace {
constexpr const char* kGroup = "marker_choice";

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

QString name_of(const QString& path) { return QFileInfo(path).fileName(); }

void check(const std::atomic<bool>& cancel) {
  if (cancel.load()) throw Cancelled();
}
}  // namespace

MarkerChoice::MarkerChoice(QWidget* window)
    : QObject(window), window_(window), job_(this, [this](JobOutcome<MarkerSurveyed> out) {
        const Pending p = pending_;
        if (out.superseded) return;  // a newer survey's outcome follows
        emit surveyed(p.path);
        if (out.cancelled) {
          if (!p.path.isEmpty())  // cancel(), not a newer file
            emit status_changed(tr("Cancelled reading the markers of %1.").arg(name_of(p.path)));
          return;
        }
        if (!out.value || !(out.value->ask || p.force)) {
          emit ready(p.path, p.options);  // an unreadable file: the loader says why
          return;
        }
        open_chooser(p.path, p.options, out.value->data, out.value->survey);
      }) {}

bool MarkerChoice::is_marker_file(const QString& path) {
  const QFileInfo info(path);
  if (!info.isFile()) {  // a pipe or device is not read twice: its name tells
    const QString suffix = info.suffix().toLower();
    return suffix == "c3d" || suffix == "trc";
  }
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly)) return false;  // the loader says why
  // A text file's first line tells (a marker CSV's header); a binary kind's
  // magic may need up to kSniffBytes.
  QByteArray start = file.read(64 * 1024);
  const std::size_t more = io::sniff_bytes_needed({start.constData(), std::size_t(start.size())});
  if (more > std::size_t(start.size())) start += file.read(qint64(more) - start.size());
  return io::is_markers(
      io::sniff({start.constData(), std::size_t(start.size())}, path.toStdString()));
}

void MarkerChoice::forget_all() {
  QSettings settings;
  settings.remove(kGroup);
}

void MarkerChoice::cancel() { job_.cancel(); }

void MarkerChoice::open(const QString& path, const io::ReadOptions& options) {
  pending_ = {};  // an older survey ends unseen: its chooser would come after this file
  job_.cancel();
  if (!options.markers.empty() || !is_marker_file(path)) {
    emit ready(path, options);
    return;
  }
  QSettings settings;
  settings.beginGroup(kGroup);
  const QString key = key_of(path);
  if (settings.contains(key + "/markers")) {
    io::ReadOptions o = options;
    o.markers = settings.value(key + "/markers").toString().toStdString();
    o.relative_to = settings.value(key + "/relative_to").toString().toStdString();
    emit ready(path, o);
    return;
  }
  survey(path, options, false);
}

void MarkerChoice::ask(const std::shared_ptr<const Dataset>& data) {
  if (data) ask(QString::fromStdString(data->input.path), data->options);
}

void MarkerChoice::ask(const QString& path, const io::ReadOptions& options) {
  survey(path, options, true);
}

void MarkerChoice::survey(const QString& path, const io::ReadOptions& options, bool force) {
  pending_ = {path, options, force};
  emit status_changed(
      tr("Reading the markers of %1 and looking for rigid clusters…").arg(name_of(path)));
  job_.run([file = path.toStdString()](const std::atomic<bool>& cancel) {
    MarkerSurveyed out;
    try {
      out.data = io::read_markers(file);
    } catch (const io::InputError&) {
      return out;  // not asked: the loader reports what is wrong with the file
    }
    check(cancel);
    out.survey = survey_markers(out.data);
    check(cancel);
    out.ask = needs_choice(out.data, out.survey);
    return out;
  });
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
