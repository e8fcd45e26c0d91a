#include "ui/run/suggestion_actions.h"

#include <QCoreApplication>

#include "ui/run/verdict_banner.h"
#include "ui/setup/edit_history.h"
#include "ui/setup/scenario_model.h"
#include "ui/widgets/phrase_text.h"

namespace kjosim::ui {

QString applySuggestionToSetup(const Suggestion& s, ScenarioModel* model, EditHistory* history) {
  Scenario next = model->edited();
  const std::string why = applySuggestion(next, s);
  if (!why.empty())
    return QCoreApplication::translate("SuggestionActions", "It no longer applies: %1")
        .arg(QString::fromStdString(why));
  if (!history->applySetup(next, localText(s.words_phrase, s.words)))
    return QCoreApplication::translate(
        "SuggestionActions", "Nothing changed (stop the run first, or it is applied already)");
  return {};
}

void connectSuggestions(VerdictBanner* banner, ScenarioModel* model, EditHistory* history,
                        SuggestionHooks hooks) {
  banner->setScenarioSource([model] { return model->edited(); });
  auto refused = [hooks](const Suggestion& s, const QString& why) {
    if (hooks.show_status) {
      hooks.show_status(
          QCoreApplication::translate("SuggestionActions", "\u201C%1\u201D was not applied. %2")
              .arg(localText(s.words_phrase, s.words), why));
    }
  };
  QObject::connect(banner, &VerdictBanner::applyRequested, banner, [=](const Suggestion& s) {
    const QString why = applySuggestionToSetup(s, model, history);
    if (!why.isEmpty()) refused(s, why);
  });
  QObject::connect(banner, &VerdictBanner::tryRequested, banner, [=](const Suggestion& s) {
    const QString why = applySuggestionToSetup(s, model, history);
    if (!why.isEmpty()) return refused(s, why);
    banner->beginTry(localText(s.words_phrase, s.words));
    if (hooks.start_run) hooks.start_run();
  });
  QObject::connect(banner, &VerdictBanner::tuneRequested, banner, [hooks] {
    if (hooks.open_tune) hooks.open_tune();
  });
}

}  // namespace kjosim::ui
