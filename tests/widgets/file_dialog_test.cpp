// The Open dialog in a folder of FIFOs and special files: typing the folder
// into the name field lists it, and no file in it is opened (a file whose
// open blocks, as /proc/kmsg's read does, would hang the window for good).
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <QAction>
#include <QApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QFileDialog>
#include <QFileSystemModel>
#include <QLineEdit>
#include <QTest>
#include <QTimer>
#include <algorithm>

#include "blocking_open.hpp"
#include "dialog_driver.hpp"
#include "gui_test_util.hpp"

using namespace rotavg;

namespace {

TEST(FileDialog, TypingAFolderOfSpecialFilesNeverOpensThem) {
  const QString dir = test::temp_path("special-files");
  QDir(dir).removeRecursively();
  ASSERT_TRUE(QDir().mkpath(dir));
  for (const char* name : {"fifo-a", "fifo-b.csv", "fifo-c"})
    ASSERT_EQ(mkfifo(QDir(dir).filePath(name).toLocal8Bit().constData(), 0600), 0);
  // A regular file without a telling suffix (as /proc/kmsg): only its
  // content could say its type. Its open blocks.
  const QString blocker = QDir(dir).filePath("kmsg");
  {
    QFile f(blocker);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write("<6>[    0.0] a kernel message\n");
  }
  ASSERT_TRUE(QFile::link(QDir(dir).filePath("fifo-a"), QDir(dir).filePath("link-to-fifo")));
  test::block_opens_of(blocker.toStdString());

  auto w = test::make_window();
  QAction* open = test::action(*w, "&Open…");
  ASSERT_NE(open, nullptr);

  // The longest pause of the event loop while the dialog is up.
  QElapsedTimer beat;
  qint64 longest_gap = 0;
  QTimer heartbeat;
  QObject::connect(&heartbeat, &QTimer::timeout,
                   [&] { longest_gap = std::max(longest_gap, beat.restart()); });
  int listed = -1;
  QElapsedTimer since_typed;
  QTimer driver;  // runs inside the dialog's exec()
  QObject::connect(&driver, &QTimer::timeout, [&] {
    auto* dlg = qobject_cast<QFileDialog*>(QApplication::activeModalWidget());
    if (!dlg || !dlg->isVisible()) return;
    auto* name = dlg->findChild<QLineEdit*>("fileNameEdit");
    auto* model = dlg->findChild<QFileSystemModel*>();
    if (!name || !model) {
      ADD_FAILURE() << "not Qt's widget file dialog";
      dlg->reject();
      return;
    }
    if (!since_typed.isValid()) {
      dlg->selectNameFilter(dlg->nameFilters().last());  // "All files (*)"
      QTest::keyClicks(name, dir + "/");                 // as a user types it, completer and all
      QTest::keyClick(name, Qt::Key_Return);             // a folder: the dialog goes there
      since_typed.start();
      beat.start();
      heartbeat.start(50);
      return;
    }
    const QModelIndex at = model->index(dir);
    listed = model->rowCount(at);
    if (listed >= 5 || since_typed.elapsed() > 3000) dlg->reject();
  });
  driver.start(100);
  open->trigger();  // returns when the dialog is closed
  driver.stop();
  heartbeat.stop();
  test::release_blocking_opens();

  EXPECT_EQ(test::blocked_open_count(), 0) << "the dialog opened a file to list the folder";
  // A blocked open waits 5 s (blocking_open.cpp), which either bound catches;
  // under the sanitizers typing the path and listing the folder took up to 2.2 s.
#if defined(__SANITIZE_ADDRESS__)
  constexpr qint64 kLongestGapMs = 4000;
#else
  constexpr qint64 kLongestGapMs = 2000;
#endif
  EXPECT_LT(longest_gap, kLongestGapMs)
      << "the window stopped answering for " << longest_gap << " ms";
  EXPECT_EQ(listed, 5);  // three FIFOs, the link and the file
  QDir(dir).removeRecursively();
}

}  // namespace
