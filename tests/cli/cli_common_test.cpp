// The CLI prologue (app/cli_common.h): Ctrl-C turned into the cancel flag only while the guard
// lives, the handler before it put back; the shared parsers of numbers and --controller.
#include "cli_common.h"

#include <catch2/catch.hpp>
#include <csignal>

#include "engine/control/control_law.h"

namespace {

volatile std::sig_atomic_t g_own_handler_calls = 0;

extern "C" void countInterrupt(int) {
  g_own_handler_calls = g_own_handler_calls + 1;
}

}  // namespace

using namespace kjosim;

TEST_CASE("CancelOnInterrupt: SIGINT sets the flag while it lives, then the old handler is back",
          "[cli]") {
  struct sigaction own {
  }, before{};
  own.sa_handler = countInterrupt;
  sigemptyset(&own.sa_mask);
  REQUIRE(sigaction(SIGINT, &own, &before) == 0);
  g_own_handler_calls = 0;
  {
    const cli::CancelOnInterrupt interrupt;
    REQUIRE(interrupt.flag() != nullptr);
    CHECK_FALSE(interrupt.flag()->load());
    std::raise(SIGINT);  // the process goes on: the guard's handler only sets the flag
    CHECK(interrupt.flag()->load());
    CHECK(g_own_handler_calls == 0);
  }
  std::raise(SIGINT);  // the handler in place before the guard again
  CHECK(g_own_handler_calls == 1);
  {
    const cli::CancelOnInterrupt again;  // a new guard starts uncancelled
    CHECK_FALSE(again.flag()->load());
  }
  REQUIRE(sigaction(SIGINT, &before, nullptr) == 0);
}

TEST_CASE("parseWholeNumber: the whole text as a number, nothing after it", "[cli]") {
  CHECK(cli::parseWholeNumber("3") == 3.0);
  CHECK(cli::parseWholeNumber("-2.5e-3") == -2.5e-3);
  CHECK_FALSE(cli::parseWholeNumber(""));
  CHECK_FALSE(cli::parseWholeNumber("x"));
  CHECK_FALSE(cli::parseWholeNumber("1.5A"));
  CHECK_FALSE(cli::parseWholeNumber("1e999"));  // out of range
}

TEST_CASE("applyControllerOption: a law's token, nothing for \"\", a problem otherwise", "[cli]") {
  Scenario sc;
  Problems problems;
  const ControllerType before = sc.controller.type;
  CHECK(cli::applyControllerOption("", sc, problems));
  CHECK(sc.controller.type == before);
  CHECK(cli::applyControllerOption("pd", sc, problems));
  CHECK(sc.controller.type == ControllerType::Pd);
  CHECK(problems.empty());
  CHECK_FALSE(cli::applyControllerOption("nope", sc, problems));
  CHECK(sc.controller.type == ControllerType::Pd);
  REQUIRE(problems.size() == 1);
  CHECK(problems[0].str() == "--controller: must be " + controlLawTokens("|") + " (got \"nope\")");
}
