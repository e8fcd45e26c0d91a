// What the tuner searches, as a therapist edits it: one row per parameter of the controller's
// default box (engine/tune/tune.h defaultTuneBox) with a tick (tuned or kept as it is), its label
// in the GUI's words (labels.cpp), the value the Controller tab has now with its unit, the low and
// high bound (typed, a decimal comma accepted) and the scale the tuner searches it in (log or
// linear). read() turns the rows into a box and says in words what is wrong with a row (not a
// number, low not below high, a log-scaled bound not above zero) before anything starts.
//
// UI thread only.
#pragma once

#include <QString>
#include <QStringList>
#include <QWidget>
#include <string>
#include <vector>

#include "engine/control/controller.h"
#include "engine/tune/tune.h"

class QCheckBox;
class QGridLayout;
class QLabel;
class QLineEdit;

namespace kjosim::ui {

class TuneBoxEditor : public QWidget {
  Q_OBJECT

 public:
  explicit TuneBoxEditor(QWidget* parent = nullptr);

  /// The rows of `params.type`'s default box when the type differs from the rows shown (else
  /// the rows stay as edited; `force`: every row ticked with its default bounds again); the
  /// "now" column from `params`.
  void showLaw(const ControllerParams& params, bool force = false);
  /// The "now" column (the Controller tab's values).
  void showCurrent(const ControllerParams& params);
  /// The ticked rows as a box; `problems` gets one sentence per bad row (nothing is returned
  /// for such a row).
  std::vector<TuneParameter> read(QStringList* problems) const;
  ControllerType type() const { return type_; }
  void setEditable(bool editable);

  // --- the widgets of a row by its key ("rho"), or nullptr ---
  QCheckBox* tunedCheck(const QString& key) const;
  QLineEdit* lowEdit(const QString& key) const;
  QLineEdit* highEdit(const QString& key) const;
  QLabel* currentLabel(const QString& key) const;
  QStringList keys() const;

 signals:
  void edited();

 private:
  struct Row {
    TuneParameter defaults;
    QString label, unit;
    QCheckBox* tuned = nullptr;
    QLabel* words = nullptr;  // the label, wrapping
    QLabel* now = nullptr;
    QLineEdit* low = nullptr;
    QLineEdit* high = nullptr;
    QLabel* scale = nullptr;
  };
  const Row* row(const QString& key) const;
  void clearRows();

  QGridLayout* grid_ = nullptr;
  std::vector<Row> rows_;
  ControllerType type_ = ControllerType::Ffoasmc;
  bool built_ = false;
};

/// A ControllerParams number field by key: its value and schema spec (unit, range); false when
/// the key is no number field of the struct.
bool controllerNumber(const ControllerParams& params, const std::string& key, double* value,
                      std::string* unit = nullptr);

}  // namespace kjosim::ui
