#include "rotavg/widgets/display_panel.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QSettings>
#include <QVBoxLayout>

#include "rotavg/core/methods.hpp"

namespace rotavg::widgets {

DisplayPanel::DisplayPanel(QWidget* parent) : QWidget(parent) {
  auto* outer = new QVBoxLayout(this);
  outer->setContentsMargins(8, 8, 8, 8);
  auto* form = new QFormLayout;
  outer->addLayout(form);
  outer->addStretch(1);
  form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);

  point_size_ = new QDoubleSpinBox(this);
  point_size_->setRange(1.0, 30.0);
  point_size_->setSingleStep(1.0);
  point_size_->setDecimals(0);
  point_size_->setSuffix(tr(" px"));
  form->addRow(tr("Point size"), point_size_);

  color_by_ = new QComboBox(this);
  color_by_->addItem(tr("rotation angle"), "angle");
  color_by_->addItem(tr("residual to method"), "residual");
  color_by_->addItem(tr("sample index"), "index");
  color_by_->addItem(tr("none (one colour)"), "none");
  form->addRow(tr("Colour by"), color_by_);

  residual_method_ = new QComboBox(this);
  for (const auto& m : method_catalog()) {
    residual_method_->addItem(QString::fromStdString(m.id), QString::fromStdString(m.id));
  }
  form->addRow(tr("Residual to"), residual_method_);

  ball_ = new QCheckBox(tr("π ball"), this);
  ball_->setToolTip(
      tr("The ball of radius π around the rotation vectors. Until you set it, it is shown for "
         "a data set whose cloud reaches |φ| ≥ π/2 and left out for a smaller one, as "
         "`rotavg render --ball auto` does."));
  axes_ = new QCheckBox(tr("axes"), this);
  grid_ = new QCheckBox(tr("grid"), this);
  legend_ = new QCheckBox(tr("legend"), this);
  results_text_ = new QCheckBox(tr("results text"), this);
  auto* row1 = new QHBoxLayout;
  row1->addWidget(ball_);
  row1->addWidget(axes_);
  row1->addWidget(grid_);
  row1->addStretch();
  auto* row2 = new QHBoxLayout;
  row2->addWidget(legend_);
  row2->addWidget(results_text_);
  row2->addStretch();
  form->addRow(tr("Show"), row1);
  form->addRow(QString(), row2);

  axis_length_ = new QDoubleSpinBox(this);
  axis_length_->setRange(0.2, 5.0);
  axis_length_->setSingleStep(0.1);
  axis_length_->setDecimals(1);
  axis_length_->setSuffix(tr(" × cloud radius"));
  form->addRow(tr("Axis lines"), axis_length_);

  set_from(render::SceneOptions{});

  auto emit_changed = [this] {
    residual_method_->setEnabled(color_by_->currentData().toString() == "residual");
    if (!updating_) emit changed();
  };
  connect(point_size_, &QDoubleSpinBox::valueChanged, this, emit_changed);
  connect(axis_length_, &QDoubleSpinBox::valueChanged, this, emit_changed);
  connect(color_by_, &QComboBox::currentIndexChanged, this, emit_changed);
  connect(residual_method_, &QComboBox::currentIndexChanged, this, emit_changed);
  for (QCheckBox* b : {ball_, axes_, grid_, legend_, results_text_}) {
    connect(b, &QCheckBox::toggled, this, emit_changed);
  }
  connect(ball_, &QCheckBox::clicked, this, &DisplayPanel::ball_chosen);  // clicks only
}

void DisplayPanel::set_ball(bool on) { ball_->setChecked(on); }

void DisplayPanel::apply_to(render::SceneOptions& o) const {
  o.point_size = point_size_->value();
  const QString by = color_by_->currentData().toString();
  o.color_by = by == "residual" ? render::ColorBy::residual
               : by == "index"  ? render::ColorBy::index
               : by == "none"   ? render::ColorBy::none
                                : render::ColorBy::angle;
  o.residual_method = residual_method_->currentData().toString().toStdString();
  o.show_ball = ball_->isChecked();
  o.show_axes = axes_->isChecked();
  o.show_grid = grid_->isChecked();
  o.show_legend = legend_->isChecked();
  o.show_results_text = results_text_->isChecked();
  o.axis_length = axis_length_->value();
}

void DisplayPanel::set_from(const render::SceneOptions& o) {
  updating_ = true;
  point_size_->setValue(o.point_size);
  const char* by = o.color_by == render::ColorBy::residual ? "residual"
                   : o.color_by == render::ColorBy::index  ? "index"
                   : o.color_by == render::ColorBy::none   ? "none"
                                                           : "angle";
  color_by_->setCurrentIndex(color_by_->findData(QString(by)));
  const int m = residual_method_->findData(QString::fromStdString(o.residual_method));
  residual_method_->setCurrentIndex(m >= 0 ? m : residual_method_->findData("ri-rv"));
  residual_method_->setEnabled(o.color_by == render::ColorBy::residual);
  ball_->setChecked(o.show_ball);
  axes_->setChecked(o.show_axes);
  grid_->setChecked(o.show_grid);
  legend_->setChecked(o.show_legend);
  results_text_->setChecked(o.show_results_text);
  axis_length_->setValue(o.axis_length);
  updating_ = false;
}

void DisplayPanel::save_settings(QSettings& s) const {
  render::SceneOptions o;
  apply_to(o);
  s.setValue("display/point_size", o.point_size);
  s.setValue("display/color_by", int(o.color_by));
  s.setValue("display/residual_method", QString::fromStdString(o.residual_method));
  s.setValue("display/ball", o.show_ball);
  s.setValue("display/axes", o.show_axes);
  s.setValue("display/grid", o.show_grid);
  s.setValue("display/legend", o.show_legend);
  s.setValue("display/results_text", o.show_results_text);
  s.setValue("display/axis_length", o.axis_length);
}

void DisplayPanel::restore_settings(const QSettings& s) {
  render::SceneOptions o;
  o.point_size = s.value("display/point_size", o.point_size).toDouble();
  o.color_by = render::ColorBy(s.value("display/color_by", int(o.color_by)).toInt());
  o.residual_method = s.value("display/residual_method", "ri-rv").toString().toStdString();
  o.show_ball = s.value("display/ball", o.show_ball).toBool();
  o.show_axes = s.value("display/axes", o.show_axes).toBool();
  o.show_grid = s.value("display/grid", o.show_grid).toBool();
  o.show_legend = s.value("display/legend", o.show_legend).toBool();
  o.show_results_text = s.value("display/results_text", o.show_results_text).toBool();
  o.axis_length = s.value("display/axis_length", o.axis_length).toDouble();
  set_from(o);
}

}  // namespace rotavg::widgets
