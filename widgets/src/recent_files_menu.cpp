#include "rotavg/widgets/recent_files_menu.hpp"

#include <QDir>
#include <QFileInfo>
#include <QSettings>
#include <algorithm>

namespace rotavg::widgets {

namespace {
constexpr int kMaxRecent = 10;

QString encode_recent(const QString& path, const io::ReadOptions& o) {
  return QString::fromStdString(o.format) + "|" + (o.degrees ? "deg" : "rad") + "|" + path;
}

std::pair<QString, io::ReadOptions> decode_recent(const QString& entry) {
  io::ReadOptions o;
  const QStringList parts = entry.split('|');
  if (parts.size() < 3) return {entry, o};
  o.format = parts[0].toStdString();
  o.degrees = parts[1] == "deg";
  return {parts.mid(2).join('|'), o};
}
}  // namespace

RecentFilesMenu::RecentFilesMenu(QWidget* parent) : QMenu(tr("Open &Recent"), parent) {
  setObjectName("recent_menu");
  rebuild();
}

void RecentFilesMenu::add(const QString& path, const io::ReadOptions& options) {
  QSettings s;
  QStringList recent = s.value("recent").toStringList();
  const QString abs = QFileInfo(path).absoluteFilePath();
  recent.erase(std::remove_if(recent.begin(), recent.end(),
                              [&](const QString& e) { return decode_recent(e).first == abs; }),
               recent.end());
  recent.prepend(encode_recent(abs, options));
  while (recent.size() > kMaxRecent) recent.removeLast();
  s.setValue("recent", recent);
  rebuild();
}

void RecentFilesMenu::rebuild() {
  clear();
  const QStringList recent = QSettings().value("recent").toStringList();
  for (const QString& e : recent) {
    const auto [path, options] = decode_recent(e);
    QAction* a = addAction(QFileInfo(path).fileName() + "   " +
                           QDir::toNativeSeparators(QFileInfo(path).path()));
    connect(a, &QAction::triggered, this,
            [this, p = path, o = options] { emit open_requested(p, o); });
  }
  if (recent.isEmpty()) addAction(tr("(none)"))->setEnabled(false);
  addSeparator();
  addAction(tr("Clear"), this, [this] {
    QSettings().remove("recent");
    rebuild();
  });
}

}  // namespace rotavg::widgets
