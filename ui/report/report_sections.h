// The contents of the clinic report (report.h), section by section, drawn through a
// ReportPainter. Private to kjosim_ui: report.cpp builds one ReportContent per report and draws
// it twice (page counting, then for real).
//
// UI thread only.
#pragma once

#include <QCoreApplication>
#include <QString>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "ui/report/report.h"
#include "ui/widgets/phrase_text.h"  // localVerdictWords: the verdict levels' words

class QChartView;

namespace kjosim::ui {

class ChartsPanel;
class TrajectoryPreview;

/// A chart of the window prepared for paper: its text unshaped (the hat of ψ̂ on its letter, see
/// ReportPainter::font()) and room above the plot for the top tick label, which the window's
/// 2 px margin lets the view's edge cut in half.
void prepareForPaper(QChartView* view);

/// A number as the report prints it: `significant` digits ('g'), in the language's format
/// (German "1,5"), no group separators.
QString reportNumber(double v, int significant = 6);
/// A number with `decimals` after the point ('f'), in the language's format.
QString reportFixed(double v, int decimals);
/// A session's JSON as the appendix prints it: each array of numbers on one line, such lines
/// packed side by side up to `width` characters (a recorded exercise's samples); only whitespace
/// between values changes, so it reads back as the same session.
QString packedNumberArrays(const QString& json, int width = 110);

/// Its texts are in the context "ReportContent" (tr()).
class ReportContent {
  Q_DECLARE_TR_FUNCTIONS(ReportContent)

 public:
  /// `inputs` has its run and every comparison's run filled in (renderReport does that).
  explicit ReportContent(const ReportInputs& inputs);
  ~ReportContent();
  ReportContent(const ReportContent&) = delete;
  ReportContent& operator=(const ReportContent&) = delete;

  void draw(ReportPainter& page);
  /// The exercise preview as drawn on the report's page (tests).
  const TrajectoryPreview& preview() const { return *preview_; }

 private:
  void header(ReportPainter& page);
  void verdict(ReportPainter& page);
  void suggestions(ReportPainter& page);  // report_suggestions.cpp; under the verdict
  void patient(ReportPainter& page);
  void exercise(ReportPainter& page);
  void controller(ReportPainter& page);
  void charts(ReportPainter& page);
  void poses(ReportPainter& page);
  void metrics(ReportPainter& page);
  void comparisons(ReportPainter& page);
  void protocol(ReportPainter& page);  // report_protocol.cpp; nothing without a protocol run
  void appendix(ReportPainter& page);

  const ReportInputs& in_;
  QString main_label_;
  std::unique_ptr<ChartsPanel> charts_;
  std::unique_ptr<TrajectoryPreview> preview_;
  std::optional<ReportSection> identification_;  // the profile's, when it carries one
};

}  // namespace kjosim::ui
