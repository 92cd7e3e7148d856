// Every averaging method with a checkbox (drawn in the view or not), its
// colour swatch (the scene's colour) and its results: status, angle in degrees
// and radians, axis, residual RMS and max, iterations, time. A method that
// failed shows its reason instead of numbers; a result with a caveat says
// "ok, caveat" with a warning icon, and the caveats are listed, in the CLI's
// words, in plain sight under the table. Below it, the confidence regions:
// on, each average gets the size of its region and the cone of its axis.
#pragma once

#include <QWidget>
#include <optional>
#include <string>
#include <vector>

#include "rotavg/core/methods.hpp"

class QCheckBox;
class QDoubleSpinBox;
class QTableWidget;
class QLabel;
class QScrollArea;

namespace rotavg::widgets {

class MethodsPanel : public QWidget {
  Q_OBJECT
 public:
  enum Column {
    Method,
    Status,
    AngleDeg,
    ConfidenceDeg,  // the region's largest semi-axis (shown with confidence regions on)
    AngleRad,
    Axis,
    AxisConeDeg,  // the half-angle of the axis direction's cone (likewise)
    RmsDeg,
    MaxDeg,
    Iterations,
    TimeMs,
    HingeDeg,  // the angle between the method's axis and the hinge-axis fit
    Count
  };

  explicit MethodsPanel(QWidget* parent = nullptr);

  void set_results(const std::vector<MethodResult>& results);
  void clear_results(const QString& why);
  std::vector<std::string> shown() const;  // catalogue order
  void set_shown(const std::vector<std::string>& ids);
  std::string current() const;  // the highlighted row's id ("" for none)
  void set_current(const std::string& id);

  // The level of the confidence regions asked for below the table (asymptotic,
  // the kind `rotavg average --confidence` gives), or none when they are off.
  std::optional<double> confidence_level() const;
  void set_confidence_level(std::optional<double> level);  // none: off

  QTableWidget* table() const { return table_; }
  // The caveats shown under the table ("" when there are none).
  QString caveats_text() const;
  // Row of a method id in the catalogue's order (the table's until a header
  // is clicked to sort it), -1 if unknown.
  static int row_of(const std::string& id);
  // Its row now (after any sort), -1 if unknown.
  int row_now(const std::string& id) const;

  // Tall enough for every method's row; the table scrolls when the panel is
  // shorter (a small window keeps its view), and the note under it then hides.
  QSize sizeHint() const override;

 signals:
  void shown_changed();
  void current_changed(const std::string& id);
  // The confidence regions were turned on or off, or their level changed.
  void confidence_changed();

 protected:
  bool eventFilter(QObject* watched, QEvent* e) override;

 private:
  // The table's height with `rows` rows in view (all of them when negative).
  int rows_height(int rows = -1) const;
  void fit_note();
  void place_spans();  // a failed method's reason across its row, wherever the sort put it  //
                       // hides the note when the rows do not fit, shows it when they do with it

  QTableWidget* table_;
  QLabel* note_;
  QCheckBox* regions_;
  QDoubleSpinBox* level_;
  QLabel* caveats_;
  QScrollArea* caveat_area_;
  bool updating_ = false;
};

}  // namespace rotavg::widgets
