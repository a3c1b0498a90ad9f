#pragma once
// A panel per stage with a field for each parameter of the schema (pipeline/ParameterSchema.h):
// its unit, default and range as the schema says, its help as the tooltip. Lists (planes, the
// import's axis mapping) are set elsewhere; the panel keeps their values.

#include <QLabel>
#include <QWidget>
#include <functional>
#include <map>
#include <string>

#include "flowlens/pipeline/CaseParameters.h"

namespace flowlens::workstation {

class ParameterPanel : public QWidget {
  Q_OBJECT
 public:
  explicit ParameterPanel(QWidget* parent = nullptr);

  void setParameters(const pipeline::CaseParameters& p);
  // The parameters the fields say; throws InputError naming the parameter when they are not
  // valid together (e.g. extent_fraction above seed_fraction).
  pipeline::CaseParameters parameters() const;
  // The field of a parameter (for tests and shortcuts), null for one without a field.
  QWidget* field(const std::string& key) const;

 signals:
  void changed();  // the user edited a field

 private:
  pipeline::CaseParameters base_;  // what the panel has no field for
  std::map<std::string, QWidget*> fields_;
  std::map<std::string, std::function<nlohmann::json()>> readers_;
  std::map<std::string, std::function<void(const nlohmann::json&)>> writers_;
  QLabel* problem_ = nullptr;
};

}  // namespace flowlens::workstation
