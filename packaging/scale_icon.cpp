// The application icon at the sizes menus, docks and file managers ask for, in
// the hicolor icon theme's layout (made at build time from the one PNG):
//   rotavg_scale_icon SOURCE.png OUT_DIR NAME SIZE...
// writes OUT_DIR/SIZExSIZE/apps/NAME.png for each SIZE.
#include <QBuffer>
#include <QDir>
#include <QImage>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string_view>

#include "rotavg/core/io/output_file.hpp"

int main(int argc, char** argv) {
  if (argc < 5) {
    std::fprintf(stderr, "usage: %s SOURCE.png OUT_DIR NAME SIZE...\n", argv[0]);
    return 2;
  }
  const QImage source(QString::fromLocal8Bit(argv[1]));
  if (source.isNull()) {
    std::fprintf(stderr, "%s: cannot read %s\n", argv[0], argv[1]);
    return 1;
  }
  try {
    for (int i = 4; i < argc; ++i) {
      const int size = std::atoi(argv[i]);
      if (size <= 0 || size > source.width()) throw std::invalid_argument("bad size");
      const QString dir = QString("%1/%2x%2/apps").arg(QString::fromLocal8Bit(argv[2])).arg(size);
      QDir().mkpath(dir);
      QByteArray png;
      QBuffer buffer(&png);
      buffer.open(QIODevice::WriteOnly);
      source.scaled(size, size, Qt::KeepAspectRatio, Qt::SmoothTransformation).save(&buffer, "PNG");
      const QString path = dir + "/" + QString::fromLocal8Bit(argv[3]) + ".png";
      rotavg::io::write_output_file(path.toStdString(),
                                    std::string_view(png.constData(), std::size_t(png.size())));
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", argv[0], e.what());
    return 1;
  }
  return 0;
}
