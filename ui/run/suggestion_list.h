// "What to do next": the suggestions of a verdict's reasons (engine/run/suggestions.h) as a
// list, each reason's text with its suggestions under it, every suggestion a row of its words
// (the why beside them and on hover) and its buttons: Apply and Try it, or Open Tune for a
// tuning. Above them, once a suggestion was tried, the verdict before and after it. Every button
// is reachable with Tab and has an accessible name that says what it does.
//
// The list only shows and asks (its signals); what a button does is the window's
// (suggestion_actions.h). UI thread only.
#pragma once

#include <QFrame>
#include <QString>
#include <vector>

#include "engine/run/suggestions.h"

class QLabel;
class QPushButton;
class QVBoxLayout;

namespace kjosim::ui {

/// "Tried “Slow the exercise to 80 %”: Not OK (2 reasons) → Caution (1 reason)".
QString comparisonText(const Verdict& before, const Verdict& after, const QString& words);

class SuggestionList : public QFrame {
  Q_OBJECT

 public:
  explicit SuggestionList(QWidget* parent = nullptr);

  /// Lists each reason of `verdict` with its suggestions for `scenario` (the setup now).
  void setVerdict(const Verdict& verdict, const Scenario& scenario);
  /// The before → after of the last suggestion tried (both verdicts' reasons below it); none:
  /// clearComparison().
  void setComparison(const QString& headline, const Verdict& before, const Verdict& after);
  void clearComparison();

  /// What is listed (tests): every suggestion in order, and the button of one by its id and
  /// kind ("apply", "try", "tune"); null when there is none.
  const std::vector<Suggestion>& suggestions() const { return suggestions_; }
  QPushButton* button(const std::string& id, const QString& kind) const;
  QString comparisonShown() const;

 signals:
  void applyRequested(const kjosim::Suggestion& suggestion);
  void tryRequested(const kjosim::Suggestion& suggestion);
  void tuneRequested();

 private:
  void addSuggestionRow(const Suggestion& s);
  QVBoxLayout* rows_ = nullptr;
  QLabel* comparison_ = nullptr;
  std::vector<Suggestion> suggestions_;
  std::vector<QWidget*> row_widgets_;
};

}  // namespace kjosim::ui
