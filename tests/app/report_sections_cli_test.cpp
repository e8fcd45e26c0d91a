// kjosim --session S --report OUT.pdf --study DIR --tune-report FILE (issue 15), the real
// executables: kjosim-cli study and kjosim-cli tune write the folder and the file, kjosim adds
// their sections to the PDF (pdftotext finds the pass rate, the verdict words and the tuning's
// constraint rows); a folder or file that is not one is refused with the reason, exit 2, no PDF.
#include <algorithm>
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "../support/process.h"
#include "../support/test_paths.h"

namespace fs = std::filesystem;
using kjosim::test::ProcessResult;
using kjosim::test::slurp;

namespace {

const fs::path& workDir() {
  static const fs::path dir = kjosim::test::makeWorkDir("kjosim-report-sections");
  return dir;
}

/// `exe args` in the work folder with a private user, settings and cache folder.
ProcessResult run(const std::string& exe, const std::string& args) {
  const fs::path home = workDir() / "home";
  return kjosim::test::runShell(
      workDir(), "KJOSIM_USER_DIR='" + (home / "user").string() + "' XDG_CONFIG_HOME='" +
                     (home / "config").string() + "' XDG_CACHE_HOME='" + (home / "cache").string() +
                     "' XDG_DATA_HOME='" + (home / "data").string() + "' '" + exe + "' " + args);
}

/// pdftotext, with every run of white space removed (a sentence wraps anywhere on the page) and
/// the "ﬁ"/"ﬂ" ligatures spelt out.
std::string pdfWords(const fs::path& pdf) {
  const ProcessResult r = run("pdftotext", "'" + pdf.string() + "' -");
  REQUIRE(r.code == 0);
  std::string out;
  for (std::size_t i = 0; i < r.out.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(r.out[i]);
    if (c == ' ' || c == '\n' || c == '\t' || c == '\f' || c == '\r') continue;
    // U+FB01 fi = EF AC 81, U+FB02 fl = EF AC 82
    if (c == 0xEF && i + 2 < r.out.size() && static_cast<unsigned char>(r.out[i + 1]) == 0xAC) {
      const unsigned char d = static_cast<unsigned char>(r.out[i + 2]);
      if (d == 0x81 || d == 0x82) {
        out += d == 0x81 ? "fi" : "fl";
        i += 2;
        continue;
      }
    }
    out += static_cast<char>(c);
  }
  return out;
}
std::string squeezed(std::string s) {
  s.erase(std::remove_if(s.begin(), s.end(), [](char c) { return c == ' ' || c == '\n'; }),
          s.end());
  return s;
}

/// A 4 s rehearsal of 12 members (the bundled study, shortened) and its member 0's session.
struct Inputs {
  fs::path study_dir, session, tune_report;
};
const Inputs& inputs() {
  static const Inputs in = [] {
    Inputs i;
    auto study = nlohmann::json::parse(slurp(fs::path(kjosim::test::sourceDir()) /
                                             "profiles/studies/seated-extension-rehearsal.json"));
    study["members"] = 12;
    study["base"]["run"]["duration_s"] = 4.0;
    study["base"]["trajectory"] =
        (fs::path(kjosim::test::sourceDir()) / "profiles/trajectories/seated-extension.json")
            .string();
    const fs::path file = workDir() / "short-study.json";
    std::ofstream(file) << study.dump(2);
    i.study_dir = workDir() / "study";
    const ProcessResult s =
        run(kjosim::test::cliProgram(),
            "study '" + file.string() + "' --jobs 2 --out '" + i.study_dir.string() + "'");
    INFO(s.err);
    REQUIRE(s.code == 0);
    const ProcessResult m =
        run(kjosim::test::cliProgram(), "study '" + file.string() + "' --out '" +
                                            (workDir() / "m0").string() + "' --export-member 0");
    REQUIRE(m.code == 0);
    i.session = workDir() / "m0" / "member-0.json";
    const ProcessResult t =
        run(kjosim::test::cliProgram(), "tune --session '" + i.session.string() +
                                            "' --budget 6 --jobs 2 --long-session 0 --out '" +
                                            (workDir() / "tuned.json").string() + "'");
    INFO(t.err);
    REQUIRE((t.code == 0 || t.code == 4));  // 4: the target missed, the best set written
    i.tune_report = workDir() / "tuned.report.json";
    REQUIRE(fs::exists(i.tune_report));
    return i;
  }();
  return in;
}

}  // namespace

TEST_CASE("--study and --tune-report add the rehearsal and the tuning to the report",
          "[report_sections_cli]") {
  const Inputs& in = inputs();
  const fs::path pdf = workDir() / "with-sections.pdf";
  const ProcessResult r =
      run(kjosim::test::guiProgram(), "--session '" + in.session.string() + "' --report '" +
                                          pdf.string() + "' --study '" + in.study_dir.string() +
                                          "' --tune-report '" + in.tune_report.string() + "'");
  INFO(r.err);
  REQUIRE(r.code == 0);
  const std::string words = pdfWords(pdf);
  const auto summary = nlohmann::json::parse(slurp(in.study_dir / "summary.json"));
  CHECK(words.find("Rehearsaloverlikelyvariationsofthepatient") != std::string::npos);
  // summary.json's verdict words and its pass rate (runs OK of runs).
  CHECK(words.find(squeezed(summary["summary"].get<std::string>())) != std::string::npos);
  const std::string counts = "(" + std::to_string(summary["ok"].get<long long>()) + "of" +
                             std::to_string(summary["runs"].get<long long>()) + "runsOK,";
  CHECK(words.find("Passrate") != std::string::npos);
  CHECK(words.find(counts) != std::string::npos);
  // The tuning: every constraint of the report file by name.
  const auto tune = nlohmann::json::parse(slurp(in.tune_report));
  CHECK(words.find("Tuningofthecontroller:beforeandafter") != std::string::npos);
  REQUIRE_FALSE(tune["constraints"].empty());
  for (const auto& c : tune["constraints"]) {
    INFO(c["name"].get<std::string>());
    CHECK(words.find(squeezed(c["name"].get<std::string>())) != std::string::npos);
  }
}

TEST_CASE("a folder or file that is not a study or a tuning report is refused: exit 2, no PDF",
          "[report_sections_cli]") {
  const Inputs& in = inputs();
  const fs::path pdf = workDir() / "refused.pdf";
  auto refused = [&](const std::string& extra, const std::string& why) {
    fs::remove(pdf);
    const ProcessResult r =
        run(kjosim::test::guiProgram(),
            "--session '" + in.session.string() + "' --report '" + pdf.string() + "' " + extra);
    INFO(extra);
    INFO(r.err);
    CHECK(r.code == 2);
    CHECK(r.err.find(why) != std::string::npos);
    CHECK_FALSE(fs::exists(pdf));
  };
  refused("--study '" + (workDir() / "nowhere").string() + "'", "is not a folder");
  refused("--study '" + (workDir() / "m0").string() + "'", "summary.json: is missing");
  refused("--tune-report '" + (workDir() / "nowhere.json").string() + "'", "is not a file");
  refused("--tune-report '" + in.session.string() + "'", "member-0.json");
  refused("--study ''", "--study needs a DIR");
  // Without --report there is nothing to add a section to.
  const ProcessResult r =
      run(kjosim::test::guiProgram(), "--study '" + in.study_dir.string() + "'");
  CHECK(r.code == 2);
  CHECK(r.err.find("give --report OUT.pdf") != std::string::npos);
}
