// A protocol's skips through the engine thread (EngineBridge::requestProtocolSkip): posted from
// the UI thread, applied between two steps, answered through the mailbox with the reason ("" when
// applied) and the new plan, and the run ends when the plan does. No window, no event loop but
// the bridge's notice timer: a ThreadSanitizer room.
#include <catch2/catch.hpp>

#include <vector>

#include "protocol_support.h"
#include "ui/run/engine_bridge.h"

using namespace kjosim;
using namespace kjosim::ui;
using kjosim::ui::test::protocolScenario;
using kjosim::ui::test::waitUntil;

namespace {
/// Takes the rows as the UI would (the ring must not fill, or the engine waits for it).
void drain(EngineBridge& bridge) {
  std::vector<Sample> rows;
  bridge.samples().popInto(rows);
}
}  // namespace

TEST_CASE("skips reach the engine thread and come back with the new plan", "[protocol_bridge]") {
  EngineBridge bridge;
  struct Answer {
    QString reason;
    ProtocolSkip what;
    double at_s;
  };
  std::vector<Answer> answers;
  QObject::connect(&bridge, &EngineBridge::protocolSkipped,
                   [&](const QString& r, ProtocolSkip what, double at) {
                     answers.push_back({r, what, at});
                   });
  const Scenario sc = protocolScenario(2, 2, 1, 300.0);
  REQUIRE(bridge.start(sc, {}, true).isEmpty());  // paused at t = 0
  const auto first = bridge.protocolPlan();
  REQUIRE(first);
  CHECK(bridge.protocolStart_s() == exerciseStart_s(sc.run));

  // Paused at t = 0, in the first set: a rest skip is refused with its reason, the plan stays.
  bridge.requestProtocolSkip(ProtocolSkip::Rest);
  REQUIRE(waitUntil([&] { return !answers.empty(); }, 5000));
  CHECK(answers[0].reason.contains("rest"));
  CHECK(bridge.protocolPlan() == first);

  // Running: into the first rest, skip it.
  bridge.setSpeed(0.0);
  bridge.resume();
  const double rest_s = bridge.protocolStart_s() + first->blocks()[0].sets[0].t_end_s + 5.0;
  REQUIRE(waitUntil(
      [&] {
        drain(bridge);
        return bridge.simTime_s() > rest_s;
      },
      30000));
  bridge.pause();
  REQUIRE(waitUntil([&] { return bridge.state() == EngineBridge::State::Paused; }, 5000));
  bridge.requestProtocolSkip(ProtocolSkip::Rest);
  REQUIRE(waitUntil([&] { return answers.size() == 2; }, 5000));
  CHECK(answers[1].reason.isEmpty());
  CHECK(answers[1].what == ProtocolSkip::Rest);
  const auto skipped = bridge.protocolPlan();
  REQUIRE(skipped);
  CHECK(skipped != first);
  CHECK(skipped->duration_s() < first->duration_s() - 250.0);

  // Stop session: the run then ends by itself, well before the old plan's end.
  bridge.requestProtocolSkip(ProtocolSkip::Session);
  REQUIRE(waitUntil([&] { return answers.size() == 3; }, 5000));
  CHECK(answers[2].reason.isEmpty());
  bridge.resume();
  REQUIRE(waitUntil(
      [&] {
        drain(bridge);
        return bridge.state() == EngineBridge::State::Finished;
      },
      30000));
  CHECK(bridge.simTime_s() < bridge.protocolStart_s() + first->duration_s() - 250.0);
  CHECK(bridge.metrics().blocks.size() == skipped->blocks().size());
}
