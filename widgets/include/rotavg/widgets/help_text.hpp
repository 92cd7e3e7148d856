// Help > Methods: what each method computes and when to trust it, after the
// paper's conclusions (Section 5).
#pragma once

#include <QString>

class QWidget;

namespace rotavg::widgets {

QString methods_help_html();
// Help > Keyboard Shortcuts: each action of `window` that has a shortcut (its
// menu text and key, as the menus show them), then the view's mouse and keys.
QString shortcuts_help_html(const QWidget& window);
// Help > About: every method of the catalogue, id and name.
QString about_html();

}  // namespace rotavg::widgets
