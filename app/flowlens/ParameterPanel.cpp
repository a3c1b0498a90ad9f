#include "ParameterPanel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QScrollArea>
#include <QSpinBox>
#include <QVBoxLayout>
#include <cmath>
#include <limits>

#include "flowlens/core/Error.h"
#include "flowlens/pipeline/ParameterSchema.h"

namespace flowlens::workstation {
namespace {

using pipeline::ParameterKind;
using pipeline::ParameterSpec;

QString label(const ParameterSpec& s) {
  QString name = QString::fromStdString(s.key.substr(s.key.rfind('.') + 1)).replace('_', ' ');
  return s.unit.empty() ? name : name + " (" + QString::fromStdString(s.unit) + ")";
}

double bound(double value, double fallback) { return std::isfinite(value) ? value : fallback; }

}  // namespace

ParameterPanel::ParameterPanel(QWidget* parent) : QWidget(parent) {
  auto* outer = new QVBoxLayout(this);
  auto* scroll = new QScrollArea;
  scroll->setWidgetResizable(true);
  auto* inner = new QWidget;
  auto* column = new QVBoxLayout(inner);
  std::map<pipeline::ParameterStage, QFormLayout*> forms;
  for (const auto stage :
       {pipeline::ParameterStage::Correction, pipeline::ParameterStage::Segmentation,
        pipeline::ParameterStage::Analysis}) {
    auto* box = new QGroupBox(QString::fromStdString(pipeline::stageName(stage)));
    forms[stage] = new QFormLayout(box);
    column->addWidget(box);
  }
  column->addStretch();
  scroll->setWidget(inner);
  outer->addWidget(scroll);
  problem_ = new QLabel;
  problem_->setWordWrap(true);
  problem_->setStyleSheet("color: #b00020");
  outer->addWidget(problem_);

  for (const auto& s : pipeline::parameterSchema()) {
    QWidget* w = nullptr;
    const QString tip = QString::fromStdString(
        s.help + (s.range ? " Valid: " + s.range->text() + "." : "") +
        (s.nullMeaning.empty() ? "" : " Unset: " + s.nullMeaning + ".") + " [" + s.key + "]");
    if (s.kind == ParameterKind::Number) {
      auto* box = new QDoubleSpinBox;
      box->setDecimals(4);
      box->setRange(bound(s.range ? s.range->low : -1e9, -1e9),
                    bound(s.range ? s.range->high : 1e9, 1e9));
      box->setSingleStep(0.05);
      if (!s.nullMeaning.empty()) box->setSpecialValueText("auto");  // the minimum means unset
      connect(box, &QDoubleSpinBox::valueChanged, this, &ParameterPanel::changed);
      const bool nullable = !s.nullMeaning.empty();
      readers_[s.key] = [box, nullable] {
        return nullable && box->value() == box->minimum() ? nlohmann::json()
                                                          : nlohmann::json(box->value());
      };
      writers_[s.key] = [box](const nlohmann::json& v) {
        box->setValue(v.is_null() ? box->minimum() : v.get<double>());
      };
      w = box;
    } else if (s.kind == ParameterKind::Integer) {
      auto* box = new QSpinBox;
      box->setRange(static_cast<int>(bound(s.range ? s.range->low : -1e6, -1e6)),
                    static_cast<int>(bound(s.range ? s.range->high : 1e6, 1e6)));
      connect(box, &QSpinBox::valueChanged, this, &ParameterPanel::changed);
      readers_[s.key] = [box] { return nlohmann::json(box->value()); };
      writers_[s.key] = [box](const nlohmann::json& v) { box->setValue(v.get<int>()); };
      w = box;
    } else if (s.kind == ParameterKind::Boolean || s.kind == ParameterKind::Group) {
      auto* box = new QCheckBox;
      connect(box, &QCheckBox::toggled, this, &ParameterPanel::changed);
      const bool group = s.kind == ParameterKind::Group;
      readers_[s.key] = [box, group] {
        return group ? (box->isChecked() ? nlohmann::json::object() : nlohmann::json())
                     : nlohmann::json(box->isChecked());
      };
      writers_[s.key] = [box, group](const nlohmann::json& v) {
        box->setChecked(group ? !v.is_null() : v.get<bool>());
      };
      w = box;
    } else if (s.kind == ParameterKind::Choice) {
      auto* box = new QComboBox;
      for (const auto& c : s.choices) box->addItem(QString::fromStdString(c));
      connect(box, &QComboBox::currentIndexChanged, this, &ParameterPanel::changed);
      readers_[s.key] = [box] { return nlohmann::json(box->currentText().toStdString()); };
      writers_[s.key] = [box](const nlohmann::json& v) {
        box->setCurrentText(QString::fromStdString(v.get<std::string>()));
      };
      w = box;
    }
    if (!w) continue;  // lists and text: kept from base_
    w->setToolTip(tip);
    w->setObjectName(QString::fromStdString(s.key));
    fields_[s.key] = w;
    forms[s.stage]->addRow(label(s), w);
  }
  connect(this, &ParameterPanel::changed, this, [this] {
    try {
      parameters();
      problem_->clear();
    } catch (const InputError& e) {
      problem_->setText(QString::fromStdString(e.what()));
    }
  });
  setParameters(pipeline::CaseParameters{});
}

void ParameterPanel::setParameters(const pipeline::CaseParameters& p) {
  base_ = p;
  for (const auto& s : pipeline::parameterSchema()) {
    if (!writers_.count(s.key)) continue;
    // A member of a group that is off shows the default it would have when switched on.
    const pipeline::CaseParameters& from =
        pipeline::hasValue(s, p) ? p : pipeline::CaseParameters{};
    QSignalBlocker block(fields_.at(s.key));
    writers_.at(s.key)(s.get(from));
  }
}

pipeline::CaseParameters ParameterPanel::parameters() const {
  nlohmann::json j = pipeline::toJson(base_);
  for (const auto& s : pipeline::parameterSchema()) {
    if (!readers_.count(s.key)) continue;
    const auto pointer = pipeline::pointerOf(s.key);
    const nlohmann::json value = readers_.at(s.key)();
    if (s.kind == ParameterKind::Group) {
      if (value.is_null())
        j[pointer] = nullptr;
      else if (!j[pointer].is_object())
        j[pointer] = nlohmann::json::object();
      continue;
    }
    // Members of a group that is off stay out of the JSON.
    bool off = false;
    for (const auto& g : pipeline::parameterSchema())
      if (g.kind == ParameterKind::Group && pipeline::isWithinGroup(s.key, g.key) &&
          j[pipeline::pointerOf(g.key)].is_null())
        off = true;
    if (!off) j[pointer] = value;
  }
  return pipeline::parametersFromJson(j, "the parameter panel");
}

QWidget* ParameterPanel::field(const std::string& key) const {
  const auto it = fields_.find(key);
  return it == fields_.end() ? nullptr : it->second;
}

}  // namespace flowlens::workstation
