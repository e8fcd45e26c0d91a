#include "ui/setup/engine_words.h"

#include "engine/model/protocol.h"
#include "engine/model/verdict.h"
#include "engine/run/simulator.h"
#include "engine/run/suggestions.h"
#include "ui/widgets/phrase_text.h"

namespace kjosim::ui {

const std::vector<std::string_view>& runTemplates() {
  static const std::vector<std::string_view> all = [] {
    std::vector<std::string_view> t;
    for (const auto* list : {&verdictTemplates(), &suggestionTemplates(), &placeTemplates(),
                             &abortTemplates(), &boundTemplates(), &protocolProblemTemplates()})
      t.insert(t.end(), list->begin(), list->end());
    return t;
  }();
  return all;
}

QString runText(const std::string& english) {
  return engineText(english, runTemplates());
}

}  // namespace kjosim::ui
