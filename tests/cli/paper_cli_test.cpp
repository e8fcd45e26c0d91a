// `kjosim-cli paper --out DIR` as a user runs it: every figure's CSV with its columns and
// physically sane content, the gnuplot scripts, the PNGs when gnuplot is installed (and a clear
// message and the CSVs when it is not), the captions file and the claims table.
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "../support/process.h"
#include "../support/test_paths.h"

namespace fs = std::filesystem;

namespace {

using Result = kjosim::test::ProcessResult;
using kjosim::test::slurp;

const kjosim::test::CliFolder work("kjosim-paper-test", kjosim::test::cliProgram());

bool haveGnuplot() {
  return std::system("command -v gnuplot >/dev/null 2>&1") == 0;
}

struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  std::size_t col(const std::string& name) const {
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return i;
    FAIL("no column " << name);
    return 0;
  }
  double min(const std::string& name) const {
    double m = INFINITY;
    for (const auto& r : rows) m = std::min(m, r[col(name)]);
    return m;
  }
  double max(const std::string& name) const {
    double m = -INFINITY;
    for (const auto& r : rows) m = std::max(m, r[col(name)]);
    return m;
  }
};

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  for (std::string f; std::getline(ss, f, ',');) out.push_back(f);
  return out;
}

/// Reads a CSV, checking: the header, numbers in every field, finite, t strictly increasing.
Csv readCsv(const fs::path& path, const std::string& header) {
  INFO(path.string());
  REQUIRE(fs::exists(path));
  std::ifstream in(path);
  std::string line;
  REQUIRE(std::getline(in, line));
  REQUIRE(line == header);
  Csv csv;
  csv.header = split(header);
  while (std::getline(in, line)) {
    const auto fields = split(line);
    REQUIRE(fields.size() == csv.header.size());
    std::vector<double> row;
    for (const auto& f : fields) {
      std::size_t used = 0;
      const double v = std::stod(f, &used);
      REQUIRE(used == f.size());
      REQUIRE(std::isfinite(v));
      row.push_back(v);
    }
    if (!csv.rows.empty()) REQUIRE(row[0] > csv.rows.back()[0]);
    csv.rows.push_back(row);
  }
  return csv;
}

/// A PNG of at least w x h pixels, from its IHDR chunk.
void checkPng(const fs::path& path, unsigned w, unsigned h) {
  INFO(path.string());
  const std::string png = slurp(path);
  REQUIRE(png.size() > 10000);
  REQUIRE(png.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0);
  auto be32 = [&](std::size_t at) {
    return (static_cast<unsigned>(static_cast<unsigned char>(png[at])) << 24) |
           (static_cast<unsigned>(static_cast<unsigned char>(png[at + 1])) << 16) |
           (static_cast<unsigned>(static_cast<unsigned char>(png[at + 2])) << 8) |
           static_cast<unsigned>(static_cast<unsigned char>(png[at + 3]));
  };
  CHECK(be32(16) >= w);
  CHECK(be32(20) >= h);
}

const double kPi = 3.141592653589793;

}  // namespace

TEST_CASE("paper --out: data, scripts, figures, captions and claims of Figs. 3-9", "[paper]") {
  // One run for the files and the --claims table (a sanitizer build is slow).
  const Result r = work.cli("paper --claims --out figs");
  INFO(r.err);
  REQUIRE(r.code == 0);
  CHECK_THAT(r.out, Catch::StartsWith("| claim of the paper |"));
  const fs::path dir = work.dir() / "figs";

  const Csv f3 = readCsv(dir / "fig3_sliding_mode_error.csv", "t_s,e_integer_rad,e_fractional_rad");
  CHECK(f3.rows.size() == 10001);  // 10 s at 1 ms
  CHECK(f3.rows.front()[1] == Approx(kPi / 4));
  CHECK(f3.rows.front()[2] == Approx(kPi / 4));
  CHECK(f3.max("e_integer_rad") <= kPi / 4);
  CHECK(std::abs(f3.rows.back()[1]) < 1e-3);  // on the layer at the end
  CHECK(std::abs(f3.rows.back()[2]) < 1e-3);

  const Csv f4 = readCsv(dir / "fig4_decay_2d.csv",
                         "t_s,a_e1_integer,a_e2_integer,a_e1_fractional,a_e2_fractional,"
                         "b_e1_integer,b_e2_integer,b_e1_fractional,b_e2_fractional");
  CHECK(f4.rows.size() == 2001);  // 20 s every 10 ms
  const std::vector<double> start = {0, 1, 1, 1, 1, -1, 0.5, -1, 0.5};
  for (std::size_t c = 1; c < start.size(); ++c) CHECK(f4.rows.front()[c] == start[c]);
  for (const auto& row : f4.rows)
    for (std::size_t c = 1; c < row.size(); ++c) REQUIRE(std::abs(row[c]) <= 1.0 + 1e-12);
  // At 20 s the fractional error is still visible, the exponential is gone.
  CHECK(f4.rows.back()[3] > 0.01);
  CHECK(f4.rows.back()[1] < 1e-8);

  const Csv f5 =
      readCsv(dir / "fig5_position.csv", "t_s,theta_d_rad,theta_rad,omega_d_rad_s,omega_rad_s");
  CHECK(f5.rows.size() == 20001);
  CHECK(f5.min("theta_d_rad") == Approx(kPi / 12).margin(1e-6));  // pi/4 - pi/6
  CHECK(f5.max("theta_d_rad") == Approx(5 * kPi / 12).margin(1e-6));
  CHECK(f5.min("theta_rad") >= 0.0);
  CHECK(f5.max("theta_rad") <= 2 * kPi / 3);
  CHECK(f5.rows.front()[2] == 0.0);  // theta(0) = 0

  const Csv f6 = readCsv(dir / "fig6_surface_error.csv",
                         "t_s,s,error_rad,s_matched_Mbar,error_matched_Mbar_rad");
  CHECK(f6.rows.size() == 20001);
  CHECK(f6.rows.front()[2] == Approx(kPi / 4));
  // Late in the run the matched-Mbar error is far below the paper scenario's.
  double late_paper = 0, late_matched = 0;
  for (const auto& row : f6.rows)
    if (row[0] >= 10) {
      late_paper = std::max(late_paper, std::abs(row[2]));
      late_matched = std::max(late_matched, std::abs(row[4]));
    }
  CHECK(late_paper > 3 * late_matched);

  const Csv f7 = readCsv(dir / "fig7_sign.csv", "t_s,s,error_rad");
  CHECK(f7.rows.size() == 20001);

  const Csv f8 = readCsv(dir / "fig8_estimates.csv", "t_s,psi_1,psi_2,psi_3,psi_4");
  CHECK(f8.rows.size() == 20001);
  for (std::size_t c = 1; c <= 4; ++c) CHECK(f8.rows.front()[c] == 0.0);  // psi_hat(0) = 0
  for (const char* psi : {"psi_1", "psi_2", "psi_3", "psi_4"}) {
    CHECK(f8.max(psi) < 10.0);
    CHECK(f8.min(psi) > -10.0);
  }

  const Csv f9 = readCsv(dir / "fig9_current.csv", "t_s,current_A,current_cmd_A");
  CHECK(f9.rows.size() == 20001);
  CHECK(f9.max("current_A") <= 8.0);
  CHECK(f9.min("current_A") >= -8.0);
  CHECK(f9.max("current_cmd_A") > 8.0);  // clipped at start-up

  const std::string readme = slurp(dir / "README.md");
  for (int n = 3; n <= 9; ++n) {
    const std::string name = "fig" + std::to_string(n);
    INFO(name);
    CHECK(fs::exists(dir / (name + ".gp")));
    const auto at = readme.find("## Fig. " + std::to_string(n) + ":");
    REQUIRE(at != std::string::npos);
    const auto next = readme.find("\n## ", at + 1);
    const std::string section = readme.substr(at, next == std::string::npos ? next : next - at);
    CHECK_THAT(section, Catch::Contains("**Caption.**"));
    CHECK_THAT(section, Catch::Contains("**What differs from the paper.**"));
    if (haveGnuplot()) checkPng(dir / (name + ".png"), 1000, 600);
  }
  const std::string claims = slurp(dir / "claims.md");
  CHECK(claims == "# The paper's claims, checked\n\n" + r.out);         // the same table
  CHECK(std::count(claims.begin(), claims.end(), '\n') == 2 + 2 + 13);  // title, blank, table
  CHECK_THAT(claims, Catch::Contains("**does not hold**"));
  CHECK_THAT(claims, Catch::Contains("**holds only when"));
}

TEST_CASE("paper --out without gnuplot: the CSVs, and a message saying how to draw them",
          "[paper]") {
  const Result r = work.cli("paper --out nognuplot", "KJOSIM_GNUPLOT=/nonexistent/gnuplot");
  REQUIRE(r.code == 0);
  CHECK_THAT(r.err, Catch::Contains("gnuplot was not found, so no PNG was drawn"));
  CHECK_THAT(r.err, Catch::Contains("apt-get install gnuplot-nox"));
  const fs::path dir = work.dir() / "nognuplot";
  for (const char* csv :
       {"fig3_sliding_mode_error.csv", "fig4_decay_2d.csv", "fig5_position.csv",
        "fig6_surface_error.csv", "fig7_sign.csv", "fig8_estimates.csv", "fig9_current.csv"}) {
    INFO(csv);
    CHECK(fs::file_size(dir / csv) > 1000);
  }
  for (int n = 3; n <= 9; ++n) CHECK_FALSE(fs::exists(dir / ("fig" + std::to_string(n) + ".png")));
}

TEST_CASE("paper: neither --out nor --claims is a usage error", "[paper]") {
  const Result none = work.cli("paper");
  CHECK(none.code == 2);
  CHECK_THAT(none.err, Catch::Contains("give --out DIR"));
}
