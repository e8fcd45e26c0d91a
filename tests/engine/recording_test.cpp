// The recording reader of engine/identify/recording.h: the project's run CSV (the measured angle
// preferred, the flags read), any CSV with named columns and an angle unit, and the messages of a
// bad file (each names the line or the column).
#include <catch2/catch.hpp>
#include <cmath>
#include <functional>

#include "engine/identify/recording.h"
#include "engine/io/recorder.h"

namespace kjosim {

namespace {

std::string rows(const std::string& header, int count, const std::function<std::string(int)>& row) {
  std::string text = header + "\n";
  for (int k = 0; k < count; ++k) text += row(k) + "\n";
  return text;
}

std::string problemText(const Problems& problems) {
  std::string out;
  for (const Problem& p : problems) out += p.str() + "\n";
  return out;
}

}  // namespace

TEST_CASE("a run CSV reads its measured angle, current and flags", "[recording]") {
  std::string text = csvHeader(4);
  for (int k = 0; k < 150; ++k) {
    Sample r{};
    r.t_s = k * 0.001;
    r.theta_rad = 0.5;
    r.theta_meas_rad = 0.75;
    r.current_A = 0.01 * k;
    r.saturated = k == 3;
    appendCsvRow(text, r, 4);
  }
  Problems problems;
  const auto rec = parseRecordingCsv(text, "run.csv", {}, problems);
  INFO(problemText(problems));
  REQUIRE(rec);
  CHECK(rec->theta_column == "theta_meas_rad");
  CHECK(rec->theta_rad[10] == 0.75);
  CHECK(rec->current_A[100] == Approx(1.0));
  REQUIRE(rec->saturated.size() == 150);
  CHECK(rec->saturated[3] == 1);
  CHECK(rec->saturated[4] == 0);
  REQUIRE(rec->stop_contact.size() == 150);
}

TEST_CASE("any CSV with its columns named and the angle in degrees", "[recording]") {
  const std::string text = rows("time,knee,motor_amps,other", 120, [](int k) {
    return std::to_string(k * 0.002) + ",90," + std::to_string(-0.5) + ",x";
  });
  RecordingColumns columns{"time", "knee", "motor_amps", AngleUnit::Degree};
  Problems problems;
  const auto rec = parseRecordingCsv(text, "log.csv", columns, problems);
  INFO(problemText(problems));
  REQUIRE(rec);
  CHECK(rec->theta_rad[0] == Approx(std::acos(0.0)));
  CHECK(rec->current_A[5] == -0.5);
  CHECK(rec->saturated.empty());
  // A column named *_deg is read in degrees without being told.
  const std::string deg = rows("t_s,theta_deg,current_A", 120,
                               [](int k) { return std::to_string(k * 0.001) + ",45,0"; });
  const auto rec_deg =
      parseRecordingCsv(deg, "deg.csv", {"", "theta_deg", "", std::nullopt}, problems);
  REQUIRE(rec_deg);
  CHECK(rec_deg->theta_rad[0] == Approx(std::atan(1.0)));
}

TEST_CASE("a bad recording is refused with the line or the column", "[recording]") {
  const auto message = [](const std::string& text, RecordingColumns columns = {}) {
    Problems problems;
    const auto rec = parseRecordingCsv(text, "bad.csv", columns, problems);
    CHECK_FALSE(rec);
    return problemText(problems);
  };
  const auto good = [](int k) { return std::to_string(k * 0.001) + ",0.5,0.1"; };
  CHECK_THAT(message(""), Catch::Contains("has no header line"));
  CHECK_THAT(message(rows("t_s,angle,amps", 200, good)),
             Catch::Contains("the header has no column theta_rad, current_A") &&
                 Catch::Contains("(it has: t_s, angle, amps)"));
  CHECK_THAT(
      message(rows("t_s,theta_rad,current_A", 200,
                   [&](int k) { return k == 50 ? std::string("0.05,abc,0.1") : good(k); })),
      Catch::Contains("bad.csv: line 52: column theta_rad: not a finite number (got \"abc\")"));
  CHECK_THAT(message(rows("t_s,theta_rad,current_A", 200,
                          [&](int k) { return k == 70 ? std::string("0.01,0.5,0.1") : good(k); })),
             Catch::Contains("line 72: column t_s: time must increase (got 0.01 s after 0.069 s)"));
  CHECK_THAT(message(rows("t_s,theta_rad,current_A", 200,
                          [&](int k) { return k == 9 ? std::string("0.009,0.5") : good(k); })),
             Catch::Contains("line 11: has 2 fields, the header has 3"));
  CHECK_THAT(message(rows("t_s,theta_rad,current_A", 20, good)),
             Catch::Contains("needs at least 100 data rows to identify from (got 20)"));
  CHECK_THAT(message(rows("t_s,theta_rad,current_A", 200, good), {"", "", "amps", std::nullopt}),
             Catch::Contains("the header has no column amps"));
}

TEST_CASE("the SHA-256 of a recording's bytes", "[recording]") {
  CHECK(sha256Hex("abc") == "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  CHECK(sha256Hex("") == "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
}

}  // namespace kjosim
