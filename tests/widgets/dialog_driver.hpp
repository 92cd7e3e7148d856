// Driving the window's modal dialogs from a test: a timer finds each modal
// dialog while its exec() runs and acts on it as a user would.
#pragma once

#include <QString>
#include <functional>
#include <vector>

#include "rotavg/widgets/main_window.hpp"

class QAction;
class QWidget;

namespace rotavg::test {

// The window's action with this text ("&Open…"), or null.
QAction* action(widgets::MainWindow& w, const QString& text);

// Runs `steps` one after the other, each on the next modal dialog that
// appears (not the one the previous step handled), polling every 20 ms.
void on_modal_dialogs(std::vector<std::function<void(QWidget*)>> steps);

// A step: types `path` into the file dialog's name field and accepts.
std::function<void(QWidget*)> choose_file(const QString& path);
// A step: rejects the dialog (Cancel).
std::function<void(QWidget*)> reject();

// Waits until no figure export runs (FigureJob); false on timeout.
bool wait_for_figure_export(widgets::MainWindow& w, int timeout_ms = 120000);

}  // namespace rotavg::test
