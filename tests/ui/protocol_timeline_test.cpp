// The session timeline (ui/protocol/protocol_timeline.h) against the plan it draws: one bar per
// block spanning its time, one rectangle per segment at its times, in order, inside its block;
// a click on a block names it. The preview draws the whole session with its units. The results
// table (protocol_results.h) shows each block's metrics of a real run, as the engine computed
// them, coloured by its verdict.
#include <catch2/catch.hpp>

#include <QTest>
#include <cmath>

#include "protocol_support.h"
#include "ui/protocol/protocol_preview.h"
#include "ui/protocol/protocol_results.h"
#include "ui/protocol/protocol_timeline.h"
#include "ui/run/verdict_banner.h"

using namespace kjosim;
using namespace kjosim::ui;
using kjosim::ui::test::protocolScenario;

TEST_CASE("the timeline draws every block and segment of the plan at its time",
          "[protocol_timeline]") {
  const Scenario sc = protocolScenario(2, 3, 2, 20.0);
  const std::shared_ptr<const ProtocolPlan> plan = protocolPlanOf(sc);
  REQUIRE(plan);
  ProtocolTimeline timeline;
  timeline.resize(800, timeline.sizeHint().height());
  timeline.setPlan(plan);
  const auto drawn = timeline.drawnSegments();
  REQUIRE(drawn.size() == plan->blocks().size() + plan->segments().size());

  // Blocks: contiguous bars whose widths are their shares of the session (1 px: rounding).
  const double bar_left = drawn.front().rect.left();
  const double bar_width = drawn[plan->blocks().size() - 1].rect.right() - bar_left;
  for (std::size_t b = 0; b < plan->blocks().size(); ++b) {
    const ProtocolBlockPlan& block = plan->blocks()[b];
    const QRectF r = drawn[b].rect;
    CHECK(drawn[b].is_block);
    CHECK(drawn[b].block == static_cast<int>(b));
    CHECK(r.left() ==
          Approx(bar_left + bar_width * block.t_begin_s / plan->duration_s()).margin(1.0));
    CHECK(r.right() ==
          Approx(bar_left + bar_width * block.t_end_s / plan->duration_s()).margin(1.0));
    CHECK(timeline.blockAt(r.center()) == static_cast<int>(b));
  }
  // Segments: one each, in time order, inside their block's bar, phase as planned.
  for (std::size_t i = 0; i < plan->segments().size(); ++i) {
    const ProtocolSegment& s = plan->segments()[i];
    const auto& d = drawn[plan->blocks().size() + i];
    CHECK_FALSE(d.is_block);
    CHECK(d.phase == s.phase);
    CHECK(d.block == s.block);
    CHECK(d.rect.left() ==
          Approx(bar_left + bar_width * s.t_begin_s / plan->duration_s()).margin(1.0));
    CHECK(d.rect.width() ==
          Approx(bar_width * (s.t_end_s - s.t_begin_s) / plan->duration_s()).margin(1.0));
    const QRectF block_bar = drawn[static_cast<std::size_t>(s.block)].rect;
    CHECK(d.rect.left() >= block_bar.left() - 0.5);
    CHECK(d.rect.right() <= block_bar.right() + 0.5);
  }
  // Sets and rests are visible: 2 blocks x 3 sets of exercise, 2 x 2 rests.
  int exercises = 0, rests = 0;
  for (const auto& d : drawn) {
    if (d.is_block) continue;
    exercises += d.phase == ProtocolPhase::Exercise;
    rests += d.phase == ProtocolPhase::Rest;
  }
  CHECK(exercises == 6);
  CHECK(rests == 4);
  CHECK(timeline.totalText() == "total " + QString::fromStdString(clockText(plan->duration_s())));

  int clicked = -1;
  QObject::connect(&timeline, &ProtocolTimeline::blockClicked, [&](int b) { clicked = b; });
  QTest::mouseClick(&timeline, Qt::LeftButton, {}, drawn[1].rect.center().toPoint());
  CHECK(clicked == 1);
}

TEST_CASE("the preview draws the whole session over 0-120 deg with units", "[protocol_timeline]") {
  const Scenario sc = protocolScenario(2, 3, 2, 60.0);
  const auto plan = protocolPlanOf(sc);
  REQUIRE(plan);
  REQUIRE(plan->duration_s() >= ProtocolPreview::kMinutesFrom_s);
  ProtocolPreview preview;
  preview.setPlan(plan);
  CHECK(preview.pointCount() > 100);
  CHECK(preview.timeAxisTitle().contains("[min]"));
  preview.setPlan(plan, 0.0, 30.0);
  CHECK(preview.timeAxisTitle().contains("[s]"));
}

TEST_CASE("the results table shows each block's metrics and verdict of a real run",
          "[protocol_timeline]") {
  const Scenario sc = protocolScenario(2, 2, 1, 3.0);
  Simulation sim(sc);
  while (sim.advance()) {
  }
  const RunMetrics m = sim.metrics();
  REQUIRE(m.blocks.size() == 2);
  ProtocolResults table;
  table.showResults(m.blocks);
  REQUIRE(table.rowCount() == 2);
  constexpr double kRadToDeg = 57.295779513082320876798;
  for (int b = 0; b < 2; ++b) {
    const BlockMetrics& block = m.blocks[static_cast<std::size_t>(b)];
    const RunMetrics& bm = block.whole.metrics;
    CHECK(table.item(b, ProtocolResults::kBlock)
              ->text()
              .endsWith(QString::fromStdString(block.name)));
    CHECK(table.item(b, ProtocolResults::kSets)->text() == "2 of 2");
    CHECK(table.item(b, ProtocolResults::kRms)->text() ==
          QString::number(bm.rms_error_rad * kRadToDeg, 'f', 2));
    CHECK(table.item(b, ProtocolResults::kMax)->text() ==
          QString::number(bm.max_error_rad * kRadToDeg, 'f', 2));
    CHECK(table.item(b, ProtocolResults::kPeak)->text() ==
          QString::number(bm.peak_current_A, 'f', 2));
    CHECK(table.item(b, ProtocolResults::kVerdict)
              ->text()
              .startsWith(QString::fromUtf8(verdictWords(bm.verdict.level).data())));
    CHECK(table.item(b, ProtocolResults::kVerdict)->background().color() ==
          verdictColours(bm.verdict.level).band_bg);
  }
  double from = -1, to = -1;
  QObject::connect(&table, &ProtocolResults::blockSelected, [&](int, double a, double z) {
    from = a;
    to = z;
  });
  table.selectRow(1);
  CHECK(from == m.blocks[1].whole.t_begin_s);
  CHECK(to == m.blocks[1].whole.t_end_s);
}
