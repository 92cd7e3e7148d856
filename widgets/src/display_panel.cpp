#include "rotavg/widgets/display_panel.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QSettings>
#include <QVBoxLayout>
#include <stdexcept>

#include "rotavg/render/display_options.hpp"

namespace rotavg::widgets {

namespace {

using render::DisplayOption;
using render::OptionKind;

constexpr int kFlagsPerRow = 3;

QString settings_key(const DisplayOption& d) { return "display/" + QString::fromStdString(d.key); }

QString qstr(const std::string& s) { return QString::fromStdString(s); }

}  // namespace

DisplayPanel::DisplayPanel(QWidget* parent) : QWidget(parent) {
  auto* outer = new QVBoxLayout(this);
  outer->setContentsMargins(8, 8, 8, 8);
  auto* form = new QFormLayout;
  outer->addLayout(form);
  outer->addStretch(1);
  form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);

  const auto on_change = [this] {
    update_enabled();
    if (!updating_) emit changed();
  };
  QHBoxLayout* flag_row = nullptr;  // consecutive flags share rows, the first labelled "Show"
  int flags_in_row = 0;
  bool first_flag_row = true;
  for (const DisplayOption& d : render::display_options()) {
    QWidget* w = nullptr;
    if (d.kind != OptionKind::flag) flag_row = nullptr;
    switch (d.kind) {
      case OptionKind::flag: {
        auto* box = new QCheckBox(qstr(d.label), this);
        connect(box, &QCheckBox::toggled, this, on_change);
        if (d.auto_value) connect(box, &QCheckBox::clicked, this, &DisplayPanel::ball_chosen);
        if (!flag_row || flags_in_row == kFlagsPerRow) {
          if (flag_row) flag_row->addStretch();
          flag_row = new QHBoxLayout;
          flags_in_row = 0;
          form->addRow(first_flag_row ? tr("Show") : QString(), flag_row);
          first_flag_row = false;
        }
        flag_row->addWidget(box);
        ++flags_in_row;
        w = box;
        break;
      }
      case OptionKind::number: {
        auto* spin = new QDoubleSpinBox(this);
        spin->setRange(d.number.panel_min, d.number.panel_max);
        spin->setSingleStep(d.number.step);
        spin->setDecimals(d.number.decimals);
        spin->setSuffix(QString::fromUtf8(d.number.suffix));
        connect(spin, &QDoubleSpinBox::valueChanged, this, on_change);
        w = spin;
        break;
      }
      case OptionKind::choice: {
        auto* combo = new QComboBox(this);
        for (const auto& c : d.choices) combo->addItem(qstr(c.label), qstr(c.value));
        connect(combo, &QComboBox::currentIndexChanged, this, on_change);
        w = combo;
        break;
      }
    }
    if (d.kind != OptionKind::flag) form->addRow(qstr(d.label), w);
    w->setObjectName(qstr(d.key));
    w->setToolTip(qstr(d.tooltip()));
    controls_.push_back(w);
  }
  if (flag_row) flag_row->addStretch();

  set_from(render::SceneOptions{});
}

QWidget* DisplayPanel::control(std::string_view key) const {
  const auto& table = render::display_options();
  for (std::size_t i = 0; i < table.size(); ++i)
    if (table[i].key == key) return controls_[i];
  return nullptr;
}

std::string DisplayPanel::text_of(std::size_t i) const {
  QWidget* w = controls_[i];
  switch (render::display_options()[i].kind) {
    case OptionKind::flag:
      return static_cast<QCheckBox*>(w)->isChecked() ? "true" : "false";
    case OptionKind::number:
      return render::format_number(static_cast<QDoubleSpinBox*>(w)->value());
    case OptionKind::choice:
      break;
  }
  return static_cast<QComboBox*>(w)->currentData().toString().toStdString();
}

void DisplayPanel::show_text(std::size_t i, const std::string& text) {
  const DisplayOption& d = render::display_options()[i];
  QWidget* w = controls_[i];
  switch (d.kind) {
    case OptionKind::flag:
      static_cast<QCheckBox*>(w)->setChecked(text == "true");
      break;
    case OptionKind::number:
      static_cast<QDoubleSpinBox*>(w)->setValue(qstr(text).toDouble());
      break;
    case OptionKind::choice: {
      auto* combo = static_cast<QComboBox*>(w);
      const int at = combo->findData(qstr(text));
      combo->setCurrentIndex(at >= 0 ? at : combo->findData(qstr(d.default_text())));
      break;
    }
  }
}

void DisplayPanel::update_enabled() {
  const auto& table = render::display_options();
  if (controls_.size() < table.size()) return;  // still being built
  render::SceneOptions o;
  apply_to(o);
  for (std::size_t i = 0; i < table.size(); ++i)
    if (table[i].enabled) controls_[i]->setEnabled(table[i].enabled(o));
}

void DisplayPanel::set_ball(bool on) { static_cast<QCheckBox*>(control("ball"))->setChecked(on); }

void DisplayPanel::apply_to(render::SceneOptions& o) const {
  const auto& table = render::display_options();
  for (std::size_t i = 0; i < table.size(); ++i) table[i].set(o, text_of(i));
}

void DisplayPanel::set_from(const render::SceneOptions& o) {
  updating_ = true;
  const auto& table = render::display_options();
  for (std::size_t i = 0; i < table.size(); ++i) show_text(i, table[i].get(o));
  update_enabled();
  updating_ = false;
}

void DisplayPanel::save_settings(QSettings& s) const {
  render::SceneOptions o;
  apply_to(o);
  for (const DisplayOption& d : render::display_options()) {
    const std::string text = d.get(o);
    switch (d.kind) {  // typed, as the settings were before the table
      case OptionKind::flag:
        s.setValue(settings_key(d), text == "true");
        break;
      case OptionKind::number:
        s.setValue(settings_key(d), qstr(text).toDouble());
        break;
      case OptionKind::choice:
        s.setValue(settings_key(d), qstr(text));
        break;
    }
  }
}

void DisplayPanel::restore_settings(const QSettings& s) {
  render::SceneOptions o;
  apply_to(o);
  for (const DisplayOption& d : render::display_options()) {
    if (!s.contains(settings_key(d))) continue;
    const QVariant v = s.value(settings_key(d));
    try {
      d.set(o, v.toString().toStdString());
    } catch (const std::invalid_argument&) {
      // Before the table, display/color_by held the choice's index.
      bool is_int = false;
      const int i = v.toInt(&is_int);
      if (d.kind == OptionKind::choice && is_int && i >= 0 && i < int(d.choices.size()))
        d.set(o, d.choices[std::size_t(i)].value);
    }
  }
  set_from(o);
}

}  // namespace rotavg::widgets
