// Help: Methods… (what each method computes and when to trust it,
// methods_help_html) and About rotavg.
#pragma once

#include <QMenu>

namespace rotavg::widgets {

class HelpMenu : public QMenu {
  Q_OBJECT
 public:
  explicit HelpMenu(QWidget* parent = nullptr);

 private:
  void show_methods();
  void show_about();
};

}  // namespace rotavg::widgets
