#include "rotavg/widgets/equivalent_command.hpp"

#include <QRegularExpression>

namespace rotavg::widgets {

QStringList average_arguments(const QString& path, const io::ReadOptions& o,
                              const QStringList& selection) {
  QStringList args{"average", path};
  const auto add = [&args](const char* flag, const std::string& value) {
    if (!value.empty()) args << flag << QString::fromStdString(value);
  };
  if (o.format != "auto") add("--format", o.format);
  if (o.degrees) args << "--degrees";
  add("--weights", o.weights_column);
  add("--label", o.label_column);
  add("--time-column", o.time_column);
  add("--variable", o.variable);
  if (o.orthonormalize) args << "--orthonormalize";
  add("--markers", o.markers);
  if (o.reference != io::ReadOptions{}.reference) add("--marker-reference", o.reference);
  return args + selection;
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
