#include "dialog_driver.hpp"

#include <gtest/gtest.h>

#include <QAction>
#include <QApplication>
#include <QDialog>
#include <QElapsedTimer>
#include <QFileDialog>
#include <QLineEdit>
#include <QTest>
#include <QTimer>
#include <memory>

#include "rotavg/widgets/figure_job.hpp"

namespace rotavg::test {

namespace {
// Types `path` into the file dialog's name field and accepts, as a user
// would. The dialog applies its own initial selection a moment after it
// appears (later on a bigger screen), which can swallow an early choice: so
// this waits a little, and tries again while the dialog stays open.
void type_and_accept(QFileDialog* dlg, const QString& path, int tries_left) {
  if (!dlg->isVisible()) return;
  if (auto* name = dlg->findChild<QLineEdit*>("fileNameEdit"))
    name->setText(path);
  else
    dlg->selectFile(path);
  static_cast<QDialog*>(dlg)->accept();  // public in QDialog, virtual
  if (tries_left > 0)
    QTimer::singleShot(100, dlg, [=] { type_and_accept(dlg, path, tries_left - 1); });
}
}  // namespace

QAction* action(widgets::MainWindow& w, const QString& text) {
  for (QAction* a : w.findChildren<QAction*>())
    if (a->text() == text) return a;
  return nullptr;
}

void on_modal_dialogs(std::vector<std::function<void(QWidget*)>> steps) {
  auto remaining = std::make_shared<std::vector<std::function<void(QWidget*)>>>(std::move(steps));
  auto last = std::make_shared<QWidget*>(nullptr);
  auto* timer = new QTimer(qApp);
  auto since = std::make_shared<QElapsedTimer>();
  since->start();
  QObject::connect(timer, &QTimer::timeout, [timer, remaining, last, since] {
    if (since->elapsed() > 120000) {  // a dialog that never came: do not act on later tests'
      ADD_FAILURE() << remaining->size() << " expected dialog(s) never appeared";
      timer->stop();
      timer->deleteLater();
      return;
    }
    QWidget* modal = QApplication::activeModalWidget();
    if (!modal || modal == *last || !modal->isVisible()) return;
    *last = modal;
    auto step = remaining->front();
    remaining->erase(remaining->begin());
    if (remaining->empty()) {
      timer->stop();
      timer->deleteLater();
    }
    step(modal);
  });
  timer->start(20);
}

std::function<void(QWidget*)> choose_file(const QString& path) {
  return [path](QWidget* modal) {
    auto* dlg = qobject_cast<QFileDialog*>(modal);
    if (!dlg) {  // close it anyway: a dialog left open would hang the test
      ADD_FAILURE() << "expected a file dialog, got " << modal->metaObject()->className();
      if (auto* other = qobject_cast<QDialog*>(modal)) other->reject();
      return;
    }
    QTimer::singleShot(150, dlg, [=] { type_and_accept(dlg, path, 30); });
  };
}

std::function<void(QWidget*)> reject() {
  return [](QWidget* modal) {
    if (auto* dlg = qobject_cast<QDialog*>(modal)) dlg->reject();
  };
}

bool wait_for_figure_export(widgets::MainWindow& w, int timeout_ms) {
  auto* job = w.findChild<widgets::FigureJob*>();
  for (int waited = 0; job && job->busy() && waited < timeout_ms; waited += 20) QTest::qWait(20);
  return job && !job->busy();
}

}  // namespace rotavg::test
