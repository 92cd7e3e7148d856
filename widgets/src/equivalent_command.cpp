#include "rotavg/widgets/equivalent_command.hpp"

#include <QRegularExpression>

namespace rotavg::widgets {

QStringList average_arguments(const QString& path, const io::ReadOptions& o,
                              const request::SelectionRequest& selection) {
  request::AnalysisRequest r;  // the methods and confidence the window shows are the defaults
  r.path = path.toStdString();
  r.read = o;
  r.selection = selection;
  QStringList args{"average"};
  for (const std::string& a : request::to_arguments(r)) args << QString::fromStdString(a);
  return args;
}

QString shell_command(const QString& program, const QStringList& args) {
  static const QRegularExpression plain("^[A-Za-z0-9_@%+=:,./-]+$");
  QStringList words{program};
  for (QString a : args) {
    if (!plain.match(a).hasMatch()) a = "'" + a.replace("'", "'\\''") + "'";
    words << a;
  }
  return words.join(' ');
}

}  // namespace rotavg::widgets
