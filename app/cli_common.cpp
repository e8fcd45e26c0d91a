#include "cli_common.h"

#include <cstdarg>
#include <cstdio>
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

void ProgressLine::show(bool last, const char* format, ...) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (!last && now - last_ < std::chrono::milliseconds(100)) return;
  last_ = now;
  std::fputc('\r', stderr);
  va_list args;
  va_start(args, format);
  std::vfprintf(stderr, format, args);
  va_end(args);
  std::fputs("   ", stderr);  // over the tail of a longer line before
  std::fflush(stderr);
  shown_ = true;
}

double ProgressLine::elapsed_s() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void ProgressLine::end() {
  if (shown_) std::fprintf(stderr, "\n");
}

}  // namespace kjosim::cli
