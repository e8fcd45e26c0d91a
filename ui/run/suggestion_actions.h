// What the verdict banner's suggestions do in the window: Apply writes the suggestion into the
// setup as one undoable step named by its words (EditHistory::applySetup; the model follows
// through the views), Try it does the same, marks the banner's verdict as "before" and starts
// the run, and a tuning suggestion opens the Tune page. UI thread only.
#pragma once

#include <QString>
#include <functional>

#include "engine/run/suggestions.h"

namespace kjosim::ui {

class EditHistory;
class ScenarioModel;
class VerdictBanner;

struct SuggestionHooks {
  std::function<void()> start_run;                  // Start, as the Run menu does it
  std::function<void()> open_tune;                  // the Tune page of the Controller tab
  std::function<void(const QString&)> show_status;  // why a suggestion did nothing
};

/// Applies `s` to the setup the panels show (model->edited()) as one undoable step; returns ""
/// or why not (the setup changed since and the suggestion no longer applies, a run is going on).
QString applySuggestionToSetup(const Suggestion& s, ScenarioModel* model, EditHistory* history);

/// Connects the banner's signals (applyRequested, tryRequested, tuneRequested) and gives it the
/// setup to compute its suggestions from.
void connectSuggestions(VerdictBanner* banner, ScenarioModel* model, EditHistory* history,
                        SuggestionHooks hooks);

}  // namespace kjosim::ui
