// `kjosim --session S.json --report OUT.pdf`, the real GUI executable as a batch job would run
// it: no display and no QT_QPA_PLATFORM (the program chooses offscreen itself), then the PDF
// read back with poppler (pdftotext, pdfinfo). The report must carry the patient id, the verdict
// and the metrics exactly as the window formats them (verdictPlainText, metricRows: the GUI's
// own functions, called here on the same session), number its pages, refuse an invalid session
// with the reason and exit 2 leaving no file at all, and be enough on its own to rerun: the
// session copied out of its appendix gives kjosim-cli the same metrics, bit for bit.
#include <QCoreApplication>
#include <catch2/catch.hpp>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "../support/process.h"
#include "../support/test_paths.h"
#include "engine/control/controller_changes.h"
#include "engine/io/io.h"
#include "ui/report/report.h"
#include "ui/run/metrics_panel.h"
#include "ui/run/verdict_banner.h"
#include "ui/widgets/language.h"

namespace fs = std::filesystem;
using kjosim::test::ProcessResult;
using kjosim::test::slurp;

namespace {

const fs::path& workDir() {
  static const fs::path dir = kjosim::test::makeWorkDir("kjosim-report-test");
  return dir;
}

/// Runs a command line in the work folder with no display, no platform chosen and private
/// user folders (a batch job on a server).
ProcessResult run(const std::string& command) {
  const fs::path home = workDir() / "home";
  return kjosim::test::runShell(
      workDir(), "env -u DISPLAY -u WAYLAND_DISPLAY -u QT_QPA_PLATFORM KJOSIM_PROFILES_DIR='" +
                     kjosim::test::sourceDir() + "/profiles' KJOSIM_USER_DIR='" +
                     (home / "user").string() + "' XDG_CONFIG_HOME='" + (home / "config").string() +
                     "' XDG_CACHE_HOME='" + (home / "cache").string() + "' XDG_DATA_HOME='" +
                     (home / "data").string() + "' " + command);
}

ProcessResult report(const std::string& args) {
  return run("'" + kjosim::test::guiProgram() + "' " + args);
}

void write(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

/// pdftotext of the whole PDF (or one page), white space runs made one space.
std::string words(const fs::path& pdf, int page = 0) {
  const std::string range =
      page > 0 ? "-f " + std::to_string(page) + " -l " + std::to_string(page) + " " : "";
  const ProcessResult r = run("pdftotext " + range + "'" + pdf.string() + "' -");
  REQUIRE(r.code == 0);
  return QString::fromStdString(r.out).simplified().toStdString();
}

int pages(const fs::path& pdf) {
  const ProcessResult r = run("pdfinfo '" + pdf.string() + "'");
  REQUIRE(r.code == 0);
  std::smatch m;
  REQUIRE(std::regex_search(r.out, m, std::regex("Pages:\\s+(\\d+)")));
  return std::stoi(m[1]);
}

std::vector<std::string> filesIn(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  return names;
}

/// The bundled profile's pseudonymous id, from its file.
std::string patientId(const std::string& profile) {
  const auto j = nlohmann::json::parse(
      slurp(fs::path(kjosim::test::sourceDir()) / "profiles" / (profile + ".json")));
  return j.at("patient").at("id").get<std::string>();
}

const char* kDefaultSession = R"({"kind": "session", "version": 1, "profile": "reference-adult",
 "trajectory": {"type": "sinusoid", "offset_deg": 45, "amplitude_deg": 30, "frequency_Hz": 0.16},
 "controller": {"type": "ffoasmc"},
 "run": {"duration_s": 20}}
)";

}  // namespace

TEST_CASE("kjosim --report writes the report of a session headless", "[report_cli]") {
  const fs::path dir = workDir() / "ok";
  fs::create_directories(dir);
  const fs::path session = dir / "default.json", pdf = dir / "default.pdf";
  write(session, kDefaultSession);
  const ProcessResult r =
      report("--session '" + session.string() + "' --report '" + pdf.string() + "'");
  INFO(r.err);
  REQUIRE(r.code == 0);
  REQUIRE(fs::exists(pdf));
  CHECK(r.out.empty());

  // What the window would show for this session: the GUI's own formatting functions, in its
  // English with the plural forms the window installs ("1 reason").
  int argc = 1;
  char name[] = "report_cli_test";
  char* argv[] = {name, nullptr};
  const QCoreApplication app(argc, argv);
  REQUIRE(kjosim::ui::installLanguage("en"));
  kjosim::Problems problems;
  const auto sc = kjosim::parseSession(kDefaultSession, session.string(),
                                       {kjosim::test::sourceDir() + "/profiles", ""}, problems);
  REQUIRE(sc);
  const kjosim::ui::ReportRun expected = kjosim::ui::rerunForReport(*sc);
  const std::string text = words(pdf);
  CHECK(text.find("Patient id (pseudonymous) " + patientId("reference-adult")) !=
        std::string::npos);
  const QString verdict = kjosim::ui::verdictPlainText(expected.metrics.verdict);
  CHECK(text.find(kjosim::ui::verdictChipText(expected.metrics.verdict.level).toStdString()) !=
        std::string::npos);
  for (const QString& line : verdict.split('\n')) {
    INFO(line.toStdString());
    CHECK(text.find(line.simplified().toStdString()) != std::string::npos);
  }
  const QList<kjosim::ui::MetricRow> rows = kjosim::ui::metricRows(expected.metrics);
  REQUIRE(rows[0].key == "rms_error");
  CHECK(text.find("RMS error " + rows[0].value.toStdString() + " Root mean square") !=
        std::string::npos);
  // Page n of m on every page, m = what pdfinfo counts.
  const int n = pages(pdf);
  CHECK(n >= 5);
  for (int p = 1; p <= n; ++p) {
    INFO("page " << p);
    CHECK(words(pdf, p).find("page " + std::to_string(p) + " of " + std::to_string(n)) !=
          std::string::npos);
  }
  CHECK(filesIn(dir).size() == 2);  // the session and the report: no temporary file left

  SECTION("the report alone is enough to rerun: its appendix gives the same run") {
    const ProcessResult layout = run("pdftotext -layout '" + pdf.string() + "' -");
    REQUIRE(layout.code == 0);
    // The session as the appendix prints it: from its first line to the next heading, the
    // page footers left out, broken lines joined (what the appendix tells the reader to do).
    std::string copy;
    bool in_session = false;
    std::istringstream lines(layout.out);
    for (std::string line; std::getline(lines, line);) {
      if (!in_session && line.rfind("{\"kind\": \"session\"", 0) == 0) in_session = true;
      if (!in_session) continue;
      if (line.find("The same session, self-contained") != std::string::npos) break;
      if (line.find("not a clinical guarantee") != std::string::npos ||
          line.find("Session fingerprint") != std::string::npos || line.find('\f') == 0)
        continue;
      const std::string mark = "\u21AA";
      const std::size_t at = line.find_first_not_of(' ');
      if (at != std::string::npos && line.compare(at, mark.size(), mark) == 0) {
        copy += line.substr(at + mark.size());
      } else {
        copy += (copy.empty() ? "" : "\n") + line;
      }
    }
    const fs::path copied = dir / "copied.json";
    write(copied, copy + "\n");
    const ProcessResult from_copy =
        run("'" + kjosim::test::cliProgram() + "' run --session '" + copied.string() + "'");
    const ProcessResult from_file =
        run("'" + kjosim::test::cliProgram() + "' run --session '" + session.string() + "'");
    REQUIRE(from_copy.code == 0);
    REQUIRE(from_file.code == 0);
    auto metrics = [](const std::string& out) {
      nlohmann::json j = nlohmann::json::parse(out);
      j.erase("wall_time_s");
      return j;
    };
    CHECK(metrics(from_copy.out) == metrics(from_file.out));
    fs::remove(copied);
  }
}

TEST_CASE("kjosim --report with --compare adds the comparison run", "[report_cli]") {
  const fs::path dir = workDir() / "compare";
  fs::create_directories(dir);
  write(dir / "s.json", kDefaultSession);
  const ProcessResult r =
      report("--session '" + (dir / "s.json").string() +
             "' --compare itsmc,ffoasmc:sign --report '" + (dir / "r.pdf").string() + "'");
  INFO(r.err);
  REQUIRE(r.code == 0);
  const std::string text = words(dir / "r.pdf");
  CHECK(text.find("Comparisons") != std::string::npos);
  CHECK(text.find("Main run FFOASMC, pseudo-sign") != std::string::npos);
  CHECK(text.find("Comparison 1 ITSMC, pseudo-sign") != std::string::npos);
  CHECK(text.find("Comparison 2 FFOASMC, sign") != std::string::npos);
}

TEST_CASE("kjosim --report refuses an invalid session with the reason and writes nothing",
          "[report_cli]") {
  const fs::path dir = workDir() / "refused";
  fs::create_directories(dir);
  const fs::path out = dir / "out";
  fs::create_directories(out);
  const fs::path pdf = out / "r.pdf";
  struct Case {
    std::string name, session, args, reason;
    int code;
  };
  const std::string negative = std::string(kDefaultSession)
                                   .replace(std::string(kDefaultSession).find("\"duration_s\": 20"),
                                            16, "\"duration_s\": -3");
  const std::vector<Case> cases = {
      {"missing.json", "", "", "cannot read", 2},
      {"garbage.json", "{ this is not JSON", "", "garbage.json", 2},
      {"negative.json", negative, "", "run.duration_s", 2},
      {"unknown-profile.json",
       R"({"kind": "session", "version": 1, "profile": "nobody", "trajectory": {"type": "sinusoid"}})",
       "", "nobody", 2},
      {"ok.json", kDefaultSession, "--duration 5", "--duration", 2},
      {"ok.json", kDefaultSession, "--compare nothing", "--compare", 2},
  };
  for (const Case& c : cases) {
    INFO(c.name << " " << c.args);
    const fs::path session = dir / c.name;
    if (!c.session.empty()) write(session, c.session);
    const ProcessResult r = report("--session '" + session.string() + "' " + c.args +
                                   " --report '" + pdf.string() + "'");
    CHECK(r.code == c.code);
    CHECK(r.err.find("kjosim: ") != std::string::npos);
    CHECK(r.err.find(c.reason) != std::string::npos);
    CHECK(filesIn(out).empty());  // no report, no temporary file
  }
  // An output folder that does not exist: not written (exit 1), nothing made.
  write(dir / "ok.json", kDefaultSession);
  const ProcessResult r = report("--session '" + (dir / "ok.json").string() + "' --report '" +
                                 (out / "no" / "r.pdf").string() + "'");
  CHECK(r.code == 1);
  CHECK(r.err.find("report not written") != std::string::npos);
  CHECK(filesIn(out).empty());
  // --report without --session.
  CHECK(report("--report '" + pdf.string() + "'").code == 2);
  CHECK(filesIn(out).empty());
}

TEST_CASE("kjosim --report: many controller changes are refused fast or summarised, bounded",
          "[report_cli]") {
  // Before the cap and the merged chart marks, 2000 changes took 2-3 s and 20 000 ran past
  // 100 s at 1.2 GB (every chart mark re-laid out its siblings): now a session over the cap is
  // refused at load, and one at the cap is a report of bounded size and time.
  const fs::path dir = workDir() / "changes";
  fs::create_directories(dir);
  const auto session = [](std::size_t n) {
    std::string changes;
    for (std::size_t i = 0; i < n; ++i) {
      // Within the first 10 s of the 12 s run: valid but for their number.
      changes += (i ? ",\n[" : "[") +
                 std::to_string(10.0 / static_cast<double>(n) * static_cast<double>(i)) +
                 ", \"k\", " + (i % 2 ? "1.5" : "1.6") + "]";
    }
    return std::string(R"({"kind": "session", "version": 1, "profile": "reference-adult",
 "trajectory": {"type": "sinusoid", "offset_deg": 45, "amplitude_deg": 30, "frequency_Hz": 0.16},
 "run": {"duration_s": 12}, "controller_changes": [)") +
           changes + "]}\n";
  };
  using Clock = std::chrono::steady_clock;
  const fs::path too_many = dir / "too-many.json", at_cap = dir / "at-cap.json";
  write(too_many, session(20000));
  write(at_cap, session(kjosim::kMaxControllerChanges));
  const fs::path refused_pdf = dir / "refused.pdf", pdf = dir / "at-cap.pdf";
  auto t0 = Clock::now();
  const ProcessResult refused =
      report("--session '" + too_many.string() + "' --report '" + refused_pdf.string() + "'");
  const double refused_s = std::chrono::duration<double>(Clock::now() - t0).count();
  CHECK(refused.code == 2);
  CHECK(refused.err.find("too-many.json: controller_changes: 20000 changes; a session holds at "
                         "most 1000") != std::string::npos);
  CHECK_FALSE(fs::exists(refused_pdf));
  CHECK(refused_s < 5.0);  // refused before anything runs (0.1 s unloaded)

  t0 = Clock::now();
  const ProcessResult r =
      report("--session '" + at_cap.string() + "' --report '" + pdf.string() + "'");
  const double report_s = std::chrono::duration<double>(Clock::now() - t0).count();
  INFO(r.err);
  REQUIRE(r.code == 0);
  CHECK(report_s < 15.0);  // about 1.5 s unloaded
  const std::string text = words(pdf);
  CHECK(text.find("… and 950 more changes") != std::string::npos);
  CHECK(text.find("marked in at most 40 groups") != std::string::npos);
  CHECK(fs::file_size(pdf) < 3'000'000);
}

TEST_CASE("kjosim --report killed at any moment leaves a whole report or none", "[report_cli]") {
  // A crash (kill -9) at twelve moments spread over the command's run time: the report at the
  // path is then the earlier whole one, or the new whole one, never a part.
  const fs::path dir = workDir() / "killed";
  fs::create_directories(dir);
  write(dir / "s.json", kDefaultSession);
  const std::string args =
      "--session '" + (dir / "s.json").string() + "' --report '" + (dir / "r.pdf").string() + "'";
  const auto t0 = std::chrono::steady_clock::now();
  REQUIRE(report(args).code == 0);
  const double full_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (int i = 0; i <= 11; ++i) {
    const double delay_s = full_s * 1.5 * i / 11.0;  // the last ones may end before the kill
    INFO("killed after " << delay_s << " s of " << full_s << " s");
    write(workDir() / "killer.sh", "'" + kjosim::test::guiProgram() + "' " + args +
                                       " &\npid=$!\nsleep " + std::to_string(delay_s) +
                                       "\nkill -9 $pid 2>/dev/null\nwait $pid\nexit 0\n");
    REQUIRE(run("sh '" + (workDir() / "killer.sh").string() + "'").code == 0);
    REQUIRE(fs::exists(dir / "r.pdf"));
    const std::string now = slurp(dir / "r.pdf");
    CHECK(now.rfind("%PDF-", 0) == 0);
    CHECK(now.find("%%EOF", now.size() - 16) != std::string::npos);
    CHECK(run("pdfinfo '" + (dir / "r.pdf").string() + "' >/dev/null").code == 0);
    // Only the session and the report are visible; a killed write may leave its hidden
    // temporary file (".r.pdf.tmp-XXXXXX"), never anything named like a report.
    for (const std::string& name : filesIn(dir)) {
      CHECK((name == "s.json" || name == "r.pdf" || name.rfind(".r.pdf.tmp-", 0) == 0));
    }
  }
}

TEST_CASE("kjosim --help lists --report", "[report_cli]") {
  const ProcessResult r = report("--help");
  REQUIRE(r.code == 0);
  CHECK(r.out.find("--report <OUT.pdf>") != std::string::npos);
}

namespace {

/// kjosim --language LANGUAGE --report PDF of the default session.
ProcessResult reportInLanguage(const std::string& language, const fs::path& pdf) {
  const fs::path session = workDir() / ("default-" + language + ".json");
  write(session, kDefaultSession);
  return report("--language " + language + " --session '" + session.string() + "' --report '" +
                pdf.string() + "'");
}

}  // namespace

TEST_CASE("kjosim --language de --report writes the report in German, Seite n von m",
          "[report_cli]") {
  const fs::path pdf = workDir() / "german.pdf";
  const ProcessResult r = reportInLanguage("de", pdf);
  INFO(r.err);
  REQUIRE(r.code == 0);
  const int n = pages(pdf);
  for (int p = 1; p <= n; ++p) {
    INFO("page " << p);
    const std::string text = words(pdf, p);
    CHECK(text.find("Seite " + std::to_string(p) + " von " + std::to_string(n)) !=
          std::string::npos);
    CHECK(text.find("Simulation — keine klinische Garantie") != std::string::npos);
  }
}

TEST_CASE("kjosim --language refuses an unknown language, naming the ones there are",
          "[report_cli]") {
  const fs::path pdf = workDir() / "unknown-language.pdf";
  const ProcessResult r = reportInLanguage("xx", pdf);
  CHECK(r.code == 2);
  CHECK(r.err.find("--language must be one of en, de, pseudo (got \"xx\")") != std::string::npos);
  CHECK_FALSE(fs::exists(pdf));
  CHECK(report("--help").out.find("--language <CODE>") != std::string::npos);
}
