#include "cli_common.h"

#include <iostream>

#include "engine/control/control_law.h"

namespace kjosim::cli {
namespace {

std::atomic<bool> g_interrupted{false};  // the handler may touch only a lock-free atomic
static_assert(std::atomic<bool>::is_always_lock_free);

extern "C" void onInterrupt(int) {
  g_interrupted.store(true);
}

}  // namespace

CancelOnInterrupt::CancelOnInterrupt() {
  g_interrupted = false;
  struct sigaction action {};
  action.sa_handler = onInterrupt;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, &previous_);
}

CancelOnInterrupt::~CancelOnInterrupt() {
  sigaction(SIGINT, &previous_, nullptr);
}

const std::atomic<bool>* CancelOnInterrupt::flag() const {
  return &g_interrupted;
}

int reportProblems(const Problems& problems) {
  for (const auto& p : problems) std::cerr << p.str() << "\n";
  return kExitInvalid;
}

std::optional<double> parseWholeNumber(const std::string& text) {
  try {
    std::size_t used = 0;
    const double v = std::stod(text, &used);
    if (used == text.size()) return v;
  } catch (...) {  // no number at all, or out of range
  }
  return std::nullopt;
}

bool applyControllerOption(const std::string& token, Scenario& sc, Problems& problems) {
  if (token.empty()) return true;
  if (const ControlLawInfo* law = findControlLaw(token)) {
    sc.controller.type = law->type;
    return true;
  }
  problems.push_back(
      {"", "--controller", "must be " + controlLawTokens("|") + " (got \"" + token + "\")"});
  return false;
}

}  // namespace kjosim::cli
