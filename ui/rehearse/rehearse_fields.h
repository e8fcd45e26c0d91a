// The Rehearse tab's "custom" list: one tickable row with its ± % for every numeric field of the
// profile, in the schema's order (profileFieldPaths(), the field index the study reader uses) under
// its section's title, labelled with labels.cpp's words: no second hand-written list of fields.
//
// UI thread only.
#pragma once

#include <QString>
#include <QWidget>
#include <string>
#include <vector>

#include "engine/study/study.h"
#include "engine/study/study_presets.h"

class QCheckBox;
class QDoubleSpinBox;

namespace kjosim::ui {

/// Why a variation (or the spasm seeds: `field` "") is left out, in the language installed: the
/// engine's reason found again in studyTemplates(), the field's key written "it" (its label
/// stands before the reason), a field's rule in words (ruleInWords).
QString skipReasonWords(const std::string& why, const std::string& field);
/// The same reason in a few words for the Rehearse tab's plan line, grouped by its template
/// ("worked out by the profile from others"); skipReasonWords is on the hover.
QString skipGroupWords(const SkippedVariation& skipped);
/// "Body mass 81.2 kg (+16 %), …": the varied values of member `member` against the nominal.
QString memberValuesText(const Study& study, const StudySamples& samples, long long member);

class RehearseFieldList : public QWidget {
  Q_OBJECT

 public:
  explicit RehearseFieldList(QWidget* parent = nullptr);
  /// The ticked rows, in the schema's order.
  std::vector<PresetVariation> variations() const;
  /// Ticks exactly the fields of `variations` with their percentages (no changed() signal).
  void setVariations(const std::vector<PresetVariation>& variations);
  /// The row of a field ("patient.body_mass_kg"), or nullptr.
  QCheckBox* check(const QString& path) const;
  QDoubleSpinBox* percent(const QString& path) const;

 signals:
  void changed();

 private:
  struct Row {
    std::string path;
    QCheckBox* check = nullptr;
    QDoubleSpinBox* percent = nullptr;
  };
  std::vector<Row> rows_;
};

}  // namespace kjosim::ui
