// Help: Methods… (what each method computes and when to trust it,
// methods_help_html), Keyboard Shortcuts (every action of the window with a
// shortcut, and the view's mouse; shortcuts_help_html) and About rotavg
// (every method of the catalogue).
#pragma once

#include <QMenu>

namespace rotavg::widgets {

class HelpMenu : public QMenu {
  Q_OBJECT
 public:
  explicit HelpMenu(QWidget* parent = nullptr);

 private:
  void show_methods();
  void show_shortcuts();
  void show_about();
  void show_html(const QString& title, const QString& html, const char* name);
};

}  // namespace rotavg::widgets
