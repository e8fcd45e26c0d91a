// The signal table (engine/run/signals.h) and the CSV written from it (engine/io/recorder.h):
// the header text and one row's bytes pinned by hand, the recordings the header check accepts,
// a row added to a table reaching the CSV with nothing else changed, and the docs listing the
// table's columns.
#include "engine/run/signals.h"

#include <array>
#include <catch2/catch.hpp>
#include <cctype>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "../support/test_paths.h"
#include "engine/io/recorder.h"

using namespace kjosim;

namespace {

/// A row with a different value in every field; the values print short (and one does not).
Sample distinctSample() {
  Sample r{};
  r.t_s = 1.25;
  r.theta_d_rad = 0.11;
  r.theta_rad = 0.22;
  r.omega_d_rad_s = -0.33;
  r.omega_rad_s = 0.44;
  r.error_rad = 0.1 + 0.2;  // 0.30000000000000004: every digit of the shortest round trip
  r.surface_rad_s = 0.66;
  r.current_A = 7.5;
  r.current_cmd_A = -8;
  r.psi = {1.1, 1.2, 1.3, 1.4, 1.5};
  r.human_torque_Nm = 2.5e-7;
  r.saturated = true;
  r.stop_contact = false;
  r.emergency_stop = true;
  r.theta_meas_rad = 0.23;
  r.omega_meas_rad_s = 0.45;
  r.external_torque_Nm = -12.5;
  return r;
}

constexpr std::size_t kTestRows = std::size(kSignals) + 1;

/// kSignals and one more row: the time in milliseconds, a column of a newer header generation.
constexpr std::array<SignalSpec, kTestRows> withTimeInMilliseconds() {
  std::array<SignalSpec, kTestRows> t{};
  for (std::size_t k = 0; k < std::size(kSignals); ++k) t[k] = kSignals[k];
  t[kTestRows - 1] = {static_cast<Signal>(kTestRows - 1),
                      "t_ms",
                      "ms",
                      "t",
                      "t",
                      "ms",
                      1.0,
                      [](const Sample& r) { return r.t_s * 1000.0; },
                      kCsv | kChart,
                      0,
                      -1,
                      3};
  return t;
}
constexpr std::array<SignalSpec, kTestRows> kTestSignals = withTimeInMilliseconds();

}  // namespace

TEST_CASE("the CSV header, as every recording since the external torque has it", "[signals]") {
  CHECK(csvHeader(4) ==
        "t_s,theta_d_rad,theta_rad,omega_d_rad_s,omega_rad_s,error_rad,s,current_A,current_cmd_A,"
        "psi_1,psi_2,psi_3,psi_4,tau_k_Nm,saturated,stop_contact,emergency_stop,theta_meas_rad,"
        "omega_meas_rad_s,tau_ext_Nm\n");
  CHECK(csvHeader(5) ==
        "t_s,theta_d_rad,theta_rad,omega_d_rad_s,omega_rad_s,error_rad,s,current_A,current_cmd_A,"
        "psi_1,psi_2,psi_3,psi_4,psi_5,tau_k_Nm,saturated,stop_contact,emergency_stop,"
        "theta_meas_rad,omega_meas_rad_s,tau_ext_Nm\n");
  // The external torque's row: after every column of the generations before it.
  const SignalSpec& ext = signalSpec(Signal::ExternalTorque);
  CHECK(std::string(ext.column) == "tau_ext_Nm");
  CHECK(std::string(ext.unit) == "N·m");
  CHECK(std::string(ext.symbol) == "τext");
  CHECK(ext.flags == (kCsv | kChart));
  CHECK(ext.decimals == 2);
  CHECK(ext.csv_generation == 2);
  CHECK(&ext == &kSignals[kSignalCount - 1]);
}

TEST_CASE("one CSV row, byte for byte", "[signals]") {
  const Sample r = distinctSample();
  std::string out = "x";  // appended to, not replaced
  appendCsvRow(out, r, 4);
  CHECK(out ==
        "x1.25,0.11,0.22,-0.33,0.44,0.30000000000000004,0.66,7.5,-8,1.1,1.2,1.3,1.4,2.5e-07,1,0,1,"
        "0.23,0.45,-12.5\n");
  out.clear();
  appendCsvRow(out, r, 5);
  CHECK(out ==
        "1.25,0.11,0.22,-0.33,0.44,0.30000000000000004,0.66,7.5,-8,1.1,1.2,1.3,1.4,1.5,2.5e-07,1,0,"
        "1,0.23,0.45,-12.5\n");
}

TEST_CASE(
    "a run recording's header: today's, or one before the external torque or the measured "
    "columns",
    "[signals]") {
  const std::string gen1_4 =
      "t_s,theta_d_rad,theta_rad,omega_d_rad_s,omega_rad_s,error_rad,s,current_A,current_cmd_A,"
      "psi_1,psi_2,psi_3,psi_4,tau_k_Nm,saturated,stop_contact,emergency_stop,theta_meas_rad,"
      "omega_meas_rad_s\n";
  const std::string gen1_5 =
      "t_s,theta_d_rad,theta_rad,omega_d_rad_s,omega_rad_s,error_rad,s,current_A,current_cmd_A,"
      "psi_1,psi_2,psi_3,psi_4,psi_5,tau_k_Nm,saturated,stop_contact,emergency_stop,"
      "theta_meas_rad,omega_meas_rad_s\n";
  CHECK(csvHeaderOf<kSignals>(4, 1) == gen1_4);
  CHECK(isRunCsvHeader(gen1_4));
  CHECK(isRunCsvHeader(gen1_5));
  const std::string older4 =
      "t_s,theta_d_rad,theta_rad,omega_d_rad_s,omega_rad_s,error_rad,s,current_A,current_cmd_A,"
      "psi_1,psi_2,psi_3,psi_4,tau_k_Nm,saturated,stop_contact,emergency_stop\n";
  const std::string older5 =
      "t_s,theta_d_rad,theta_rad,omega_d_rad_s,omega_rad_s,error_rad,s,current_A,current_cmd_A,"
      "psi_1,psi_2,psi_3,psi_4,psi_5,tau_k_Nm,saturated,stop_contact,emergency_stop\n";
  CHECK(isRunCsvHeader(csvHeader(4)));
  CHECK(isRunCsvHeader(csvHeader(5)));
  CHECK(isRunCsvHeader(older4));
  CHECK(isRunCsvHeader(older5));
  // Anything else is not a run recording: no newline, one measured column, a trajectory.
  std::string h = csvHeader(4);
  CHECK_FALSE(isRunCsvHeader(h.substr(0, h.size() - 1)));
  CHECK_FALSE(isRunCsvHeader(older4.substr(0, older4.size() - 1) + ",theta_meas_rad\n"));
  CHECK_FALSE(isRunCsvHeader(older4.substr(0, older4.size() - 1) + ",tau_ext_Nm\n"));
  CHECK_FALSE(isRunCsvHeader("t_s,theta_rad\n"));
  CHECK_FALSE(isRunCsvHeader(""));
  h.replace(h.find("psi_4"), 5, "psi_5");
  CHECK_FALSE(isRunCsvHeader(h));
}

TEST_CASE("a row added to the signal table is a CSV column, with nothing else changed",
          "[signals]") {
  const Sample r = distinctSample();
  std::string today = csvHeader(4);
  today.pop_back();
  CHECK(csvHeaderOf<kTestSignals>(4) == today + ",t_ms\n");

  std::string row;
  appendCsvRowOf<kTestSignals>(row, r, 4);
  std::string expected;
  appendCsvRow(expected, r, 4);
  expected.pop_back();
  CHECK(row == expected + ",1250\n");

  // Its header is a run recording's, and so are those written before the column came.
  CHECK(isRunCsvHeaderOf<kTestSignals>(today + ",t_ms\n"));
  CHECK(isRunCsvHeaderOf<kTestSignals>(csvHeader(5)));
  CHECK_FALSE(isRunCsvHeader(today + ",t_ms\n"));
}

TEST_CASE("the table's rows: unique ASCII columns, psi in regressor order, flags read 0 or 1",
          "[signals]") {
  std::set<std::string> columns;
  for (const SignalSpec& s : kSignals) {
    INFO("signal " << s.column);
    CHECK(columns.insert(s.column).second);
    for (const char* c = s.column; *c; ++c)
      CHECK((std::isalnum(static_cast<unsigned char>(*c)) || *c == '_'));
    CHECK(std::string(s.symbol).size() > 0);
    CHECK(std::string(s.label).size() > 0);
    CHECK(s.display_per_unit > 0.0);
    if (s.flags & kBoolean) {
      Sample r = distinctSample();
      const double v = s.read(r);
      CHECK((v == 0.0 || v == 1.0));
    }
  }
  for (std::size_t j = 0; j < 5; ++j) {
    CHECK(psiSignal(j).regressor_column == static_cast<int>(j));
    CHECK(psiSignal(j).column == "psi_" + std::to_string(j + 1));
    CHECK(psiSignal(j).read(distinctSample()) == distinctSample().psi[j]);
  }
}

TEST_CASE("docs/model.md §5 and the README list the table's columns, in order", "[signals]") {
  std::ifstream model(kjosim::test::sourceDir() + "/docs/model.md");
  REQUIRE(model);
  std::stringstream text;
  text << model.rdbuf();
  const std::string doc = text.str();
  const auto from = doc.find("## 5. Outputs and metrics");
  REQUIRE(from != std::string::npos);
  const auto table = doc.find("| column | meaning | unit |", from);
  REQUIRE(table != std::string::npos);
  const auto end = doc.find("\n\n", table);
  std::vector<std::string> listed;
  std::istringstream rows(doc.substr(table, end - table));
  for (std::string line; std::getline(rows, line);) {
    const std::string first_cell = line.substr(0, line.find('|', 1));
    static const std::regex name("`([A-Za-z0-9_]+)`");
    for (std::sregex_iterator m(first_cell.begin(), first_cell.end(), name), e; m != e; ++m)
      listed.push_back((*m)[1]);
  }
  std::vector<std::string> in_table;
  for (const SignalSpec& s : kSignals)
    if (s.flags & kCsv) in_table.push_back(s.column);
  CHECK(listed == in_table);

  std::ifstream readme(kjosim::test::sourceDir() + "/README.md");
  REQUIRE(readme);
  std::string header = csvHeader(4);
  header.pop_back();
  bool found = false;
  for (std::string line; std::getline(readme, line);) found = found || line == "    " + header;
  CHECK(found);
}
