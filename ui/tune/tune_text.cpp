#include "ui/tune/tune_text.h"

#include "engine/tune/tune.h"
#include "ui/setup/engine_words.h"
#include "ui/widgets/phrase_text.h"

namespace kjosim::ui {

const std::vector<std::string_view>& allEngineTemplates() {
  static const std::vector<std::string_view> all = [] {
    std::vector<std::string_view> t = runTemplates();
    t.insert(t.end(), tuneTemplates().begin(), tuneTemplates().end());
    return t;
  }();
  return all;
}

QString tuneText(const std::string& english) {
  return engineText(english, allEngineTemplates());
}

}  // namespace kjosim::ui
