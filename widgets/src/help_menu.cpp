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
  addAction(tr("&About rotavg"), this, &HelpMenu::show_about);
}

void HelpMenu::show_methods() {
  QDialog dlg(parentWidget());
  dlg.setWindowTitle(tr("The averaging methods"));
  auto* v = new QVBoxLayout(&dlg);
  auto* text = new QTextBrowser(&dlg);
  text->setOpenExternalLinks(true);
  text->setHtml(methods_help_html());
  v->addWidget(text);
  auto* bb = new QDialogButtonBox(QDialogButtonBox::Close, &dlg);
  connect(bb, &QDialogButtonBox::rejected, &dlg, &QDialog::reject);
  v->addWidget(bb);
  dlg.resize(760, 640);
  dlg.exec();
}

void HelpMenu::show_about() {
  QMessageBox::about(
      parentWidget(), tr("About rotavg"),
      tr("<h3>rotavg %1</h3>"
         "<p>The average of a set of 3D rotations by every method of</p>"
         "<p>I. Sharf, A. Wolf, M. B. Rubin, <i>Arithmetic and geometric solutions for "
         "average rigid-body rotation</i>, Mechanism and Machine Theory (2010).</p>"
         "<p>plus the geodesic L1 median (Hartley et al., CVPR 2011). The same numbers and "
         "figures are available headless: <code>rotavg average</code>, "
         "<code>rotavg render</code>.</p>")
          .arg(ROTAVG_VERSION));
}

}  // namespace rotavg::widgets
