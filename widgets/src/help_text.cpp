#include "rotavg/widgets/help_text.hpp"

#include <QAction>
#include <QCoreApplication>
#include <QKeySequence>
#include <QWidget>
#include <map>

#include "rotavg/core/methods.hpp"
#include "rotavg/render/scene.hpp"

namespace rotavg::widgets {

QString methods_help_html() {
  QString html =
      "<h2>The averaging methods</h2>"
      "<p>Each method returns one rotation, drawn in the view as a marker at its rotation vector "
      "and as its axis through the origin. The residuals are the geodesic angles from the result "
      "to each sample.</p><table cellpadding='4' cellspacing='0' border='1' "
      "style='border-collapse:collapse'><tr><th></th><th>id</th><th>method</th>"
      "<th>paper</th><th>what it computes, when to trust it</th></tr>";
  for (const MethodInfo& m : method_catalog()) {
    const render::Rgb c = render::method_color(m.id);
    html += QString(
                "<tr><td style='background:rgb(%1,%2,%3)'>&nbsp;&nbsp;&nbsp;</td>"
                "<td><code>%4</code></td><td>%5</td><td>%6</td><td>%7</td></tr>")
                .arg(int(c.r * 255))
                .arg(int(c.g * 255))
                .arg(int(c.b * 255))
                .arg(QString::fromStdString(m.id).toHtmlEscaped(),
                     QString::fromStdString(m.name).toHtmlEscaped(),
                     QString::fromStdString(m.equation).toHtmlEscaped(),
                     QString::fromStdString(m.summary).toHtmlEscaped());
  }
  html +=
      "</table>"
      "<h3>Which one to use (after the paper's conclusions)</h3><ul>"
      "<li><b>Bi-invariant methods</b> (<code>eu-*</code>, <code>ri-*</code>) do not depend on "
      "the choice of body or lab frame; <code>qaa</code> and <code>rva</code> are not "
      "bi-invariant.</li>"
      "<li>Of the two Euclidean solutions, the <b>SVD</b> one (<code>eu-svd</code>) is "
      "preferable: more general and computationally robust. The polar decomposition "
      "(<code>eu-pd</code>) fails when the mean matrix has det &le; 0.</li>"
      "<li>Of the Riemannian solutions, the <b>rotation-vector realization</b> "
      "(<code>ri-rv</code>) is more robust than the principal-logarithm one "
      "(<code>ri-m</code>), and much faster. Use it when you need the Riemannian mean.</li>"
      "<li>Under extreme conditions (large rotations about orthogonal axes, e.g. test case 3) "
      "Euclidean and Riemannian averages differ markedly. When the samples are close, as in "
      "most measurements, <b>all methods agree</b>, including the simple means.</li>"
      "<li>The <b>rotation-vector mean</b> (<code>rva</code>) is probably the most robust "
      "technique then: no nonlinear solver, no normalization. <code>rva</code> and "
      "<code>qaa</code> are trivial to compute and suit real-time use.</li>"
      "<li><code>ri-l1</code>, the geodesic median, is not in the paper: it resists outliers "
      "(a few wrong frames do not pull it).</li>"
      "<li><code>ri-trim</code>, the robust geodesic mean (after Lee &amp; Civera 2023), is "
      "the mean of the samples within 4 estimated standard deviations of a consensus start: "
      "it stays on the inliers even when most samples are outliers.</li>"
      "<li><code>hinge-axis</code> is not an average: it is the axis every sample moves least "
      "(the direct fixed-axis fit), drawn as a line through the origin with no marker; tick it "
      "to draw it. For a pendulum or a hinge it is the axis to use: it needs neither half of "
      "the swing (File &rsaquo; Open Sample &rsaquo; Pendulum (full capture) has both), and the "
      "table's <i>to hinge</i> column gives the angle from it to each average's axis.</li>"
      "<li>A method that did not converge or failed says so in its status, with the reason; "
      "its numbers are not shown as a result.</li></ul>";
  return html;
}

namespace {
QString tr(const char* text) { return QCoreApplication::translate("HelpText", text); }
}  // namespace

QString shortcuts_help_html(const QWidget& window) {
  std::map<QString, QString> keys;  // menu text -> keys, sorted by text
  for (const QAction* a : window.findChildren<QAction*>()) {
    if (a->shortcuts().isEmpty()) continue;
    QStringList seqs;
    for (const QKeySequence& k : a->shortcuts()) seqs << k.toString(QKeySequence::NativeText);
    QString text = a->text();
    text.remove(QChar('&')).remove(QString::fromUtf8("…"));
    keys[text] = seqs.join(", ");
  }
  QString html = "<h3>" + tr("Menu commands") + "</h3><table cellpadding='3'>";
  for (const auto& [text, seq] : keys)
    html +=
        "<tr><td><b>" + seq.toHtmlEscaped() + "</b></td><td>" + text.toHtmlEscaped() + "</td></tr>";
  html += "</table><h3>" + tr("In the 3-D view") + "</h3><table cellpadding='3'>";
  const char* const view[][2] = {
      {"Left drag", "turn the view"},
      {"Middle drag, or Shift + left drag", "move the view"},
      {"Wheel", "zoom towards the cursor"},
      {"Right drag", "zoom"},
      {"Click a point", "select that sample (in the table and the status bar too)"},
      {"Shift + Ctrl + left drag", "select the samples in a box"},
      {"Esc", "clear the selection"},
      {"R", "reset the camera"},
  };
  for (const auto& row : view)
    html += "<tr><td><b>" + tr(row[0]) + "</b></td><td>" + tr(row[1]) + "</td></tr>";
  html += "</table><h3>" + tr("In the plot") + "</h3><table cellpadding='3'>";
  html += "<tr><td><b>" + tr("Left drag") + "</b></td><td>" +
          tr("brush a time range (see the status bar)") + "</td></tr><tr><td><b>" + tr("Esc") +
          "</b></td><td>" + tr("cancel the brush") + "</td></tr></table>";
  return html;
}

QString about_html() {
  QString methods;
  for (const MethodInfo& m : method_catalog())
    methods += "<li><code>" + QString::fromStdString(m.id).toHtmlEscaped() + "</code> " +
               QString::fromStdString(m.name).toHtmlEscaped() + "</li>";
  return tr("<h3>rotavg %1</h3>"
            "<p>The average of a set of 3D rotations by every method of I. Sharf, A. Wolf, "
            "M. B. Rubin, <i>Arithmetic and geometric solutions for average rigid-body "
            "rotation</i>, Mechanism and Machine Theory (2010), and more:</p><ul>%2</ul>"
            "<p>The same numbers and figures are available headless: "
            "<code>rotavg average</code>, <code>rotavg render</code>.</p>")
      .arg(ROTAVG_VERSION, methods);
}

}  // namespace rotavg::widgets
