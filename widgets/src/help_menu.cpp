#include "rotavg/widgets/help_menu.hpp"

#include <QDialog>
#include <QDialogButtonBox>
#include <QMessageBox>
#include <QTextBrowser>
#include <QVBoxLayout>

#include "rotavg/widgets/help_text.hpp"

namespace rotavg::widgets {

HelpMenu::HelpMenu(QWidget* parent) : QMenu(tr("&Help"), parent) {
  setObjectName("help_menu");
  addAction(tr("&Methods…"), this, &HelpMenu::show_methods);
  addAction(tr("&Keyboard Shortcuts…"), this, &HelpMenu::show_shortcuts)
      ->setShortcut(QKeySequence::HelpContents);
  addAction(tr("&About rotavg"), this, &HelpMenu::show_about);
}

void HelpMenu::show_html(const QString& title, const QString& html, const char* name) {
  QDialog dlg(parentWidget());
  dlg.setObjectName(name);
  dlg.setWindowTitle(title);
  auto* v = new QVBoxLayout(&dlg);
  auto* text = new QTextBrowser(&dlg);
  text->setOpenExternalLinks(true);
  text->setHtml(html);
  v->addWidget(text);
  auto* bb = new QDialogButtonBox(QDialogButtonBox::Close, &dlg);
  connect(bb, &QDialogButtonBox::rejected, &dlg, &QDialog::reject);
  v->addWidget(bb);
  dlg.resize(760, 640);
  dlg.exec();
}

void HelpMenu::show_methods() {
  show_html(tr("The averaging methods"), methods_help_html(), "methods_help");
}

void HelpMenu::show_shortcuts() {
  show_html(tr("Keyboard shortcuts"), shortcuts_help_html(*parentWidget()), "shortcuts_help");
}

void HelpMenu::show_about() {
  QMessageBox::about(parentWidget(), tr("About rotavg"), about_html());
}

}  // namespace rotavg::widgets
