// The external torque in the closed loop (engine/run/simulator.h, docs/model.md §10): a scheduled
// row's zero-order hold, the live inputs recorded and rerun bit for bit, the emergency stop's
// row, the record's cap, a run without a push equal to one with zero rows, and the session file's
// external_torque (round trip, absent when empty, hostile files).
#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <vector>

#include "engine/io/recorder.h"
#include "engine/run/signals.h"
#include "test_support.h"

using namespace kjosim;

namespace {

using test::csvOfRun;
using test::shortDefaultScenario;

/// A point d_m ahead of the ankle the way the knee flexes, at theta.
SagittalPoint aheadOfAnkle(const Simulation& sim, double theta, double d_m) {
  const LegGeometry leg = legGeometry(sim.scenario().profile);
  const SagittalPoint a = anklePoint(leg, theta);
  return {a.x_m - d_m * std::sin(theta), a.y_m - d_m * std::cos(theta)};
}

std::string problemsOf(const std::string& text) {
  Problems problems;
  parseSession(text, "s.json", {}, problems);
  std::string all;
  for (const auto& p : problems) all += p.str() + "\n";
  return all;
}

/// A session's text with `rows` as its external_torque.
std::string withRows(const std::string& rows, double duration_s = 2.0) {
  std::string text = sessionToJson(shortDefaultScenario(duration_s));
  text.insert(text.rfind('}'), ",\n  \"external_torque\": " + rows + "\n");
  return text;
}

}  // namespace

TEST_CASE("a scheduled row holds from the first control instant at or after its time",
          "[external_torque]") {
  Scenario sc = shortDefaultScenario();
  sc.external_torque = {{0.5004, 7.0}, {1.0, 0.0}, {1.5, -3.0}};
  Simulation sim(sc);
  Simulation plain(shortDefaultScenario());
  long long first_different = -1;
  while (sim.advance()) {
    REQUIRE(plain.advance());
    const long long n = sim.stepsDone() - 1;
    const double expected = n >= 501 && n < 1000 ? 7.0 : n >= 1500 ? -3.0 : 0.0;
    INFO("row " << n);
    REQUIRE(sim.sample().external_torque_Nm == expected);
    if (first_different < 0 && sim.sample().theta_rad != plain.sample().theta_rad)
      first_different = n;
  }
  // 0.5004 s is no control instant: the push starts at row 501 (t = 0.501 s) and acts over its
  // period, so the angle first moves at row 502.
  CHECK(first_different == 502);
  const std::vector<ExternalTorqueRow> applied = {{0.501, 7.0}, {1.0, 0.0}, {1.5, -3.0}};
  CHECK(sim.appliedExternalTorque() == applied);
}

TEST_CASE("no external_torque, an empty one and rows of 0 give the run of today, bit for bit",
          "[external_torque]") {
  Scenario sc = shortDefaultScenario();
  Simulation plain(sc);
  const std::string plain_csv = csvOfRun(plain);
  sc.external_torque = {{0.0, 0.0}, {1.25, 0.0}};
  Simulation zeros(sc);
  CHECK(csvOfRun(zeros) == plain_csv);
  CHECK(zeros.appliedExternalTorque().empty());
  CHECK(metricsToJson(zeros.metrics(), 0.0) == metricsToJson(plain.metrics(), 0.0));
  // The session file: no field and an empty list read the same, and are written without it.
  const std::string text = sessionToJson(shortDefaultScenario());
  CHECK(text.find("external_torque") == std::string::npos);
  Problems problems;
  const auto empty = parseSession(withRows("[]", 3.0), "s.json", {}, problems);
  REQUIRE(empty);
  CHECK(empty->external_torque.empty());
  CHECK(sessionToJson(*empty) == text);
}

TEST_CASE("live drag, spasm and effort, recorded, rerun from the record bit for bit",
          "[external_torque]") {
  Scenario sc = shortDefaultScenario();
  sc.external_torque = {{0.25, 2.0}, {0.35, 0.0}};  // a scheduled push too: both add up
  Simulation live(sc);
  std::vector<Sample> live_rows;
  bool drag_flexed = false;
  while (live.advance()) {
    live_rows.push_back(live.sample());
    const long long n = live.stepsDone();  // the next row's index
    const double theta = live.sample().theta_rad;
    if (n == 300) live.setDragPointer(aheadOfAnkle(live, theta, 0.3));  // during the schedule
    if (n == 301) drag_flexed = live.sample().external_torque_Nm > 2.0;
    if (n == 700) live.setDragPointer(std::nullopt);
    if (n == 1000) live.startSpasm(true);
    if (n == 1150) live.startSpasm(false);  // overlapping pulses add up
    if (n == 1800) live.setEffort(Effort::Resists, 4.0);
    if (n == 2300) live.setEffort(Effort::Helps, 3.0);
    if (n == 2600) live.setEffort(Effort::None, 0.0);
  }
  REQUIRE_FALSE(live.fault());
  CHECK(drag_flexed);
  // The live inputs did act, where and how they were given.
  CHECK(live_rows[299].external_torque_Nm == 2.0);   // the schedule alone
  CHECK(live_rows[300].external_torque_Nm > 2.0);    // the drag ahead in flexion, beside it
  CHECK(live_rows[700].external_torque_Nm == 0.0);   // released
  CHECK(live_rows[1000].external_torque_Nm == 0.0);  // the pulse starts at sin^2(0)
  CHECK(live_rows[1100].external_torque_Nm > 0.0);   // flexor
  CHECK(live_rows[1800].external_torque_Nm ==
        Approx(-4.0 * (live_rows[1800].omega_d_rad_s > 0 ? 1 : -1)));
  CHECK(live_rows[2599].external_torque_Nm != 0.0);
  CHECK(live_rows[2600].external_torque_Nm == 0.0);
  const auto& record = live.appliedExternalTorque();
  CHECK(record.size() > 400);  // a row per changing drag period
  CHECK(record.front().t_s == 0.25);
  CHECK(record.back() == ExternalTorqueRow{2.6, 0.0});

  // The record as a session's schedule, through the file, with no live input.
  Scenario session = sc;
  session.external_torque = record;
  Problems problems;
  const auto loaded = parseSession(sessionToJson(session), "s.json", {}, problems);
  REQUIRE(problems.empty());
  REQUIRE(loaded);
  REQUIRE(loaded->external_torque == record);
  Simulation rerun(*loaded);
  std::size_t n = 0;
  std::string live_csv = csvHeader(rerun.regressorSize()), rerun_csv = live_csv;
  while (rerun.advance()) {
    REQUIRE(n < live_rows.size());
    appendCsvRow(live_csv, live_rows[n++], rerun.regressorSize());
    appendCsvRow(rerun_csv, rerun.sample(), rerun.regressorSize());
  }
  CHECK(n == live_rows.size());
  CHECK(rerun_csv == live_csv);  // every value of every row, shortest round-trip digits
  CHECK(metricsToJson(rerun.metrics(), 0.0) == metricsToJson(live.metrics(), 0.0));
  CHECK(rerun.appliedExternalTorque() == record);
  // And the pushes changed the run.
  Simulation plain(shortDefaultScenario());
  CHECK(metricsToJson(plain.metrics(), 0.0) != metricsToJson(live.metrics(), 0.0));
}

TEST_CASE("the emergency stop's row keeps the live push: the hand does not let go",
          "[external_torque]") {
  Simulation sim(shortDefaultScenario());
  for (int n = 0; n < 500; ++n) REQUIRE(sim.advance());
  sim.setEffort(Effort::Resists, 6.0);
  REQUIRE(sim.advance());
  const double pushing = sim.sample().external_torque_Nm;
  CHECK(std::fabs(pushing) == 6.0);
  REQUIRE(sim.emergencyStop());
  CHECK(sim.sample().emergency_stop);
  CHECK(sim.sample().external_torque_Nm == pushing);
  CHECK(sim.appliedExternalTorque().size() == 1);
}

TEST_CASE("live input that would pass the record's cap is let go, and the rest is kept",
          "[external_torque]") {
  // A drag on a long run records a row per period; near the cap the inputs are released with
  // one row, room kept for the schedule's rows still to come.
  Scenario sc = shortDefaultScenario(static_cast<double>(kMaxExternalTorqueRows) * 1e-3 + 20.0);
  sc.trajectory.type = TrajectoryType::Sinusoid;
  const double end_s = sc.run.duration_s;
  sc.external_torque = {{end_s - 1.0, 1.0}, {end_s - 0.5, 0.0}};
  Simulation sim(sc);
  sim.setEffort(Effort::Resists, 2.0);  // flips with the sinusoid: a few rows
  sim.startSpasm(true);
  REQUIRE(sim.advance());
  sim.setEffort(Effort::None, 0.0);
  bool released = false;
  while (sim.advance()) {
    if (!released) sim.setDragPointer(aheadOfAnkle(sim, sim.sample().theta_rad, 0.05));
    if (!released && sim.externalTorqueRecordFull()) {
      released = true;
      CHECK(sim.sample().external_torque_Nm == 0.0);                        // let go at once
      sim.setDragPointer(aheadOfAnkle(sim, sim.sample().theta_rad, 0.05));  // ignored now
      sim.startSpasm(true);
      sim.setEffort(Effort::Helps, 5.0);
    }
    if (released && sim.time_s() < end_s - 1.0) REQUIRE(sim.sample().external_torque_Nm == 0.0);
  }
  REQUIRE_FALSE(sim.fault());
  CHECK(released);
  const auto& record = sim.appliedExternalTorque();
  CHECK(record.size() <= kMaxExternalTorqueRows);
  CHECK(record.size() >= kMaxExternalTorqueRows - 2);
  CHECK(record.back() == ExternalTorqueRow{end_s - 0.5, 0.0});  // the schedule still applied
  // The record is a schedule a session may hold.
  CHECK(checkExternalTorque(record, sc.run.duration_s, false).empty());
}

TEST_CASE("a session's external_torque round-trips with every digit, one row a line",
          "[external_torque]") {
  Scenario sc = shortDefaultScenario();
  sc.external_torque = {
      {0.0, 0.1 + 0.2}, {0.001, -1e-300}, {1.2345, 149.99999999999997}, {2.999, 0.0}};
  const std::string text = sessionToJson(sc);
  CHECK_THAT(text, Catch::Contains("  \"external_torque\": [\n    [0.0,0.30000000000000004],\n"
                                   "    [0.001,-1e-300],\n"));
  CHECK_THAT(text, Catch::EndsWith("    [2.999,0.0]\n  ]\n}\n"));
  Problems problems;
  const auto back = parseSession(text, "s.json", {}, problems);
  REQUIRE(back);
  CHECK(back->external_torque == sc.external_torque);
  CHECK(sessionToJson(*back) == text);
}

TEST_CASE("a session's external_torque is refused with the rule broken, hostile files too",
          "[external_torque]") {
  CHECK(problemsOf(withRows("[[0.5, 10], [0.8, 0]]")) == "");
  CHECK_THAT(problemsOf(withRows("{}")),
             Catch::Contains("s.json: external_torque: must be a list of [t_s, torque_Nm] rows"));
  CHECK_THAT(problemsOf(withRows("[[0.5, \"10\"]]")),
             Catch::Contains("external_torque[0]: each row must be [t_s, torque_Nm], two numbers "
                             "(got [0.5,\"10\"])"));
  CHECK_THAT(problemsOf(withRows("[[0.5]]")), Catch::Contains("external_torque[0]: each row"));
  CHECK_THAT(problemsOf(withRows("[[true, 1]]")), Catch::Contains("external_torque[0]: each row"));
  CHECK_THAT(problemsOf(withRows("[[0.5, 1, 2]]")),
             Catch::Contains("external_torque[0]: each row"));
  CHECK_THAT(problemsOf(withRows("[null]")), Catch::Contains("external_torque[0]: each row"));
  CHECK_THAT(problemsOf(withRows("[[1, 1], [0.5, 1]]")),
             Catch::Contains("external_torque[1]: t_s must be later than the previous row's"));
  CHECK_THAT(problemsOf(withRows("[[2.5, 1]]")),
             Catch::Contains("external_torque[0]: t_s must be within the run, 0 to 2 s"));
  CHECK_THAT(problemsOf(withRows("[[1, 1e308]]")),
             Catch::Contains("external_torque[0]: torque_Nm must be a finite number"));
  CHECK_THAT(problemsOf(withRows("[[1, NaN]]")), Catch::Contains("is not valid JSON"));
  CHECK_THAT(problemsOf(withRows("[[1, 1e400]]")), Catch::Contains("is not valid JSON"));
  // A million broken rows are not a million messages: ten named, then a count.
  std::string broken = "[";
  for (int i = 0; i < 1000; ++i) broken += std::string(i ? "," : "") + "\"x\"";
  const std::string many = problemsOf(withRows(broken + "]"));
  CHECK(std::count(many.begin(), many.end(), '\n') == 11);
  CHECK_THAT(many, Catch::Contains("990 more rows are not [t_s, torque_Nm]"));
  // Over the count cap: refused before a row is read (the rows here are not even rows).
  std::string huge = "[";
  for (std::size_t i = 0; i <= kMaxExternalTorqueRows; ++i) huge += i ? ",0" : "0";
  const std::string over = problemsOf(withRows(huge + "]"));
  CHECK(over ==
        "s.json: external_torque: 200001 rows; a session holds at most 200000 (200 s of "
        "a drag recorded at 1 kHz)\n");
}

TEST_CASE("a run CSV with tau_ext_Nm reads back as a trajectory, as one without it",
          "[external_torque]") {
  Scenario sc = shortDefaultScenario(0.5);
  sc.external_torque = {{0.1, 5.0}};
  Simulation sim(sc);
  const std::string csv = csvOfRun(sim);
  REQUIRE(csv.substr(0, csv.find('\n') + 1) == csvHeader(4));
  REQUIRE_THAT(csv.substr(0, csv.find('\n')), Catch::EndsWith(",tau_ext_Nm"));
  Problems problems;
  const auto with = parseTrajectoryCsv(csv, "run.csv", problems);
  REQUIRE(with);
  // The same rows without the column: an older recording.
  std::string older;
  std::istringstream lines(csv);
  for (std::string line; std::getline(lines, line);)
    older += line.substr(0, line.rfind(',')) + "\n";
  REQUIRE(isRunCsvHeader(older.substr(0, older.find('\n') + 1)));
  const auto without = parseTrajectoryCsv(older, "old.csv", problems);
  REQUIRE(without);
  CHECK(problems.empty());
  REQUIRE(with->samples.size() == 501);
  CHECK(with->samples == without->samples);
}
