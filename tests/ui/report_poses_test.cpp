// The report's pose strip (ui/report/report_poses.h): the moments of a run with the approach and
// an emergency stop are the run's own (found in its rows, not typed in), in time order, and the
// PDF prints each with its time and reason under a drawing of the leg.
#include <QTemporaryDir>
#include <catch2/catch.hpp>
#include <cmath>
#include <memory>
#include <vector>

#include "report_test_support.h"
#include "ui/report/report_poses.h"
#include "ui_test_support.h"

using namespace kjosim;
using namespace kjosim::ui;

namespace {

constexpr double kRadToDeg = 57.295779513082320876798;

struct StoppedRun {
  Scenario scenario;
  ReportRun run;
  std::vector<Sample> rows;
};

/// The default scenario from the rest angle (a 2.5 s approach), stopped by the emergency stop
/// at the first row after 6.2 s, as the window's STOP does.
StoppedRun stoppedRun() {
  StoppedRun r;
  r.scenario = test::defaultScenario();
  r.scenario.run.start = StartMode::Approach;
  r.scenario.run.approach_s = 2.5;
  r.scenario.run.duration_s = 10.0;
  Simulation sim(r.scenario);
  auto history = std::make_shared<RunHistory>();
  while (sim.advance()) {
    r.rows.push_back(sim.sample());
    history->append(sim.sample());
    if (sim.sample().t_s >= 6.2) break;
  }
  REQUIRE(sim.emergencyStop());
  r.rows.push_back(sim.sample());
  history->append(sim.sample());
  r.run.history = history;
  r.run.metrics = sim.metrics();
  r.run.stop_s = sim.sample().t_s;
  return r;
}

/// The row of the largest |value| (as the chart store keeps it: a float in display units).
double timeOfLargest(const std::vector<Sample>& rows, double from_s,
                     double (*read)(const Sample&)) {
  double best = -1.0, t = 0.0;
  for (const Sample& s : rows) {
    const double v = std::abs(static_cast<double>(static_cast<float>(read(s))));
    if (s.t_s >= from_s && v > best) {
      best = v;
      t = s.t_s;
    }
  }
  return t;
}

}  // namespace

TEST_CASE("the pose strip's moments are the run's: start, approach, error, current, stop",
          "[report]") {
  const StoppedRun r = stoppedRun();
  const std::vector<PoseMoment> moments = poseMoments(r.scenario, r.run);
  using K = PoseMoment::Kind;
  auto find = [&](K kind) -> const PoseMoment* {
    for (const PoseMoment& m : moments)
      if (m.kind == kind) return &m;
    return nullptr;
  };
  REQUIRE(find(K::Start));
  CHECK(find(K::Start)->t_s == r.rows.front().t_s);
  REQUIRE(find(K::ApproachEnd));
  CHECK(find(K::ApproachEnd)->t_s == Approx(2.5).margin(1e-9));  // the row at the approach's end
  REQUIRE(find(K::LargestError));
  const double judged_from = r.run.metrics.verdict.startup_end_s;
  CHECK(judged_from == Approx(2.5));
  CHECK(find(K::LargestError)->t_s == timeOfLargest(r.rows, judged_from, [](const Sample& s) {
          return s.error_rad * kRadToDeg;
        }));
  CHECK(find(K::LargestError)->t_s >= judged_from);
  REQUIRE(find(K::PeakCurrent));
  CHECK(find(K::PeakCurrent)->t_s ==
        timeOfLargest(r.rows, 0.0, [](const Sample& s) { return s.current_A; }));
  REQUIRE(find(K::EmergencyStop));
  CHECK(find(K::EmergencyStop)->t_s == *r.run.stop_s);
  CHECK(find(K::EmergencyStop)->t_s == r.rows.back().t_s);
  CHECK(find(K::StopContact) == nullptr);  // the exercise stays inside 0–120°
  for (std::size_t i = 1; i < moments.size(); ++i) CHECK(moments[i - 1].t_s <= moments[i].t_s);

  // The PDF: the section after the charts, each moment's time and reason under its drawing.
  ReportInputs in = test::inputsFor(r.scenario, "stopped.json");
  in.run = r.run;
  QTemporaryDir dir;
  const QString pdf = dir.path() + "/poses.pdf";
  QString error;
  REQUIRE(writeReport(in, pdf, &error));
  const QString words = test::pdfWords(pdf);
  const int section = words.indexOf("Poses at the moments that matter");
  REQUIRE(section > words.indexOf("Charts over the whole run"));
  const QString strip = words.mid(section, words.indexOf("Metrics", section) - section);
  for (const PoseMoment& m : moments) {
    INFO(m.reason.toStdString());
    CHECK(strip.contains(QString("t = %1 s").arg(QString::number(m.t_s, 'f', 3))));
    CHECK(strip.contains(m.reason));
  }
  CHECK(strip.contains("End of the approach: the exercise begins"));
  CHECK(strip.contains("Emergency stop: the drive is off"));
  CHECK(strip.contains("Drive off (emergency stop)"));  // the stopped pose's own readout
}

TEST_CASE("the pose strip finds the first stop contact in the rows", "[report]") {
  Scenario sc = test::defaultScenario();
  auto history = std::make_shared<RunHistory>();
  Sample s{};
  for (int n = 0; n <= 3000; ++n) {
    s.t_s = n * 1e-3;
    // Through the 120° stop at 1.234 s and back out; 2.4 s later through it again.
    s.theta_rad = (n >= 1234 && n < 1300) || n >= 2400 ? 2.12 : 1.9;
    s.theta_d_rad = 1.9;
    history->append(s);
  }
  ReportRun run;
  run.history = history;
  const std::vector<PoseMoment> moments = poseMoments(sc, run);
  const PoseMoment* contact = nullptr;
  for (const PoseMoment& m : moments)
    if (m.kind == PoseMoment::Kind::StopContact) contact = &m;
  REQUIRE(contact);
  CHECK(contact->t_s == Approx(1.234).margin(1e-12));
  CHECK(contact->reason == QString::fromUtf8("First stop contact, at the 120° stop"));
}
