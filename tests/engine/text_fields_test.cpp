// Hostile text in names and ids (issue 22, item 9): every text field of every file type refuses
// control characters (C0 with tab and newline, DEL, C1) and bidi controls, counts its length in
// characters, and messages never carry such a character raw (printableText). Also the cap on a
// session's controller changes (item 7).
#include <catch2/catch.hpp>
#include <string>

#include "../support/test_paths.h"
#include "engine/io/io.h"
#include "engine/run/simulator.h"
#include "engine/schema/problem.h"
#include "engine/schema/schema.h"
#include "engine/study/study_io.h"
#include "engine/tune/tune_io.h"
#include "test_support.h"

using namespace kjosim;

namespace {

const std::string kProfile = R"({"kind": "profile", "name": "NAME",
  "patient": {"id": "ID", "body_mass_kg": 70, "height_m": 1.7},
  "orthosis": {"mass_kg": 0.8}, "drive": {"km_Nm_per_A": 8, "i_max_A": 8}})";

std::string with(std::string text, const std::string& from, const std::string& to) {
  const auto pos = text.find(from);
  REQUIRE(pos != std::string::npos);
  return text.replace(pos, from.size(), to);
}

/// The problems of a profile whose patient.id is `id_json` (JSON string contents).
std::string profileProblems(const std::string& id_json, const std::string& name = "Test") {
  Problems problems;
  const auto p =
      parseProfile(with(with(kProfile, "ID", id_json), "NAME", name), "p.json", problems);
  std::string all;
  for (const Problem& pr : problems) all += pr.str() + "\n";
  if (p) CHECK(all.empty());
  return all;
}

}  // namespace

TEST_CASE("text fields refuse each class of control and bidi character", "[text]") {
  struct Case {
    const char* what;
    std::string json;   // as written in the file
    std::string found;  // "U+XXXX at character N"
  };
  const Case cases[] = {
      {"NUL (JSON \\u0000 arrives as a real NUL)", "a\\u0000b", "U+0000 at character 2"},
      {"ESC", "\\u001b[2Jx", "U+001B at character 1"},
      {"tab", "a\\tb", "U+0009 at character 2"},
      {"newline", "a\\nb", "U+000A at character 2"},
      {"carriage return", "ab\\r", "U+000D at character 3"},
      {"DEL", "x\\u007f", "U+007F at character 2"},
      {"C1 U+0080", "\\u0080", "U+0080 at character 1"},
      {"C1 CSI U+009B", "é\\u009b", "U+009B at character 2"},
      {"C1 U+009F", "\\u009f", "U+009F at character 1"},
      {"arabic letter mark U+061C", "a\\u061c", "U+061C at character 2"},
      {"LRM U+200E", "\\u200e", "U+200E at character 1"},
      {"RLM U+200F", "\\u200f", "U+200F at character 1"},
      {"LRE U+202A", "\\u202a", "U+202A at character 1"},
      {"RLE U+202B", "\\u202b", "U+202B at character 1"},
      {"PDF U+202C", "\\u202c", "U+202C at character 1"},
      {"LRO U+202D", "\\u202d", "U+202D at character 1"},
      {"RLO U+202E (\"evil\" reads \"live\")", "\\u202eevil", "U+202E at character 1"},
      {"LRI U+2066", "\\u2066", "U+2066 at character 1"},
      {"RLI U+2067", "\\u2067", "U+2067 at character 1"},
      {"FSI U+2068", "\\u2068", "U+2068 at character 1"},
      {"PDI U+2069", "ab\\u2069", "U+2069 at character 3"},
  };
  for (const Case& c : cases) {
    CAPTURE(c.what);
    CHECK(profileProblems(c.json) ==
          "p.json: patient.id: must not contain control or bidi-override characters (" + c.found +
              ")\n");
  }
  // The neighbours of each range pass: printable text, accents and other scripts are names.
  CHECK(profileProblems("~\\u00a0\\u00ff\\u200d\\u2029\\u202f\\u2065\\u206a").empty());
  CHECK(profileProblems("Zoë Müller-Ødegård 李").empty());
}

TEST_CASE("text lengths are characters (UTF-8 code points), not bytes", "[text]") {
  std::string e80, e81;
  for (int i = 0; i < 80; ++i) e80 += "é";  // 2 bytes each: 160 bytes
  e81 = e80 + "é";
  CHECK(profileProblems("x", e80).empty());
  CHECK(profileProblems("x", e81) == "p.json: name: must be at most 80 characters (got 81)\n");
  CHECK(characterCount("é李x") == 3);
  CHECK(characterCount(e81) == 81);
}

TEST_CASE("every file type's text fields are checked: trajectory, session, study, tune report",
          "[text]") {
  const std::string rlo = "\\u202e";
  const std::string found =
      "must not contain control or bidi-override characters (U+202E at "
      "character 1)";
  Problems problems;
  CHECK_FALSE(
      parseTrajectory(R"({"kind": "trajectory", "name": ")" + rlo + R"(x", "type": "sinusoid"})",
                      "t.json", problems));
  REQUIRE(problems.size() == 1);
  CHECK(problems.front().str() == "t.json: name: " + found);

  problems.clear();
  const ProfileDirs dirs{kjosim::test::bundledProfilesDir(), "/nonexistent"};
  CHECK_FALSE(parseSession(R"({"kind": "session", "profile": {"name": "P", "description": ")" +
                               rlo + R"(", "patient": {"body_mass_kg": 70, "height_m": 1.7},
                               "orthosis": {"mass_kg": 0.8},
                               "drive": {"km_Nm_per_A": 8, "i_max_A": 8}},
                               "trajectory": {"name": "T", "type": "sinusoid"}})",
                           "s.json", dirs, problems));
  REQUIRE(problems.size() == 1);
  CHECK(problems.front().str() == "s.json: profile.description: " + found);

  problems.clear();
  CHECK_FALSE(parseStudy(R"({"kind": "study", "name": ")" + rlo + R"(", "members": 2,
      "base": {"profile": "reference-adult", "trajectory": {"type": "sinusoid"},
               "run": {"duration_s": 0.5}}})",
                         "st.json", dirs, problems));
  REQUIRE_FALSE(problems.empty());
  CHECK(problems.front().str() == "st.json: name: " + found);

  // A tune report as the program writes it, with a hostile message.
  Scenario sc;
  sc.profile = test::referenceAdult();
  sc.run.duration_s = 0.2;
  TuneResult r;
  r.message =
      "\xE2\x80\xAE"
      "evil";  // U+202E, raw in the string
  problems.clear();
  CHECK_FALSE(parseTuneReport(tuneReportJson(r, sc, "t.json"), "t.report.json", problems));
  REQUIRE_FALSE(problems.empty());
  CHECK(problems.front().str() == "t.report.json: message: " + found);
}

TEST_CASE("a scenario built in code or typed in the GUI is checked too (checkFields)", "[text]") {
  Scenario sc;
  sc.profile = test::referenceAdult();
  sc.profile.patient.id = std::string("a\x1b[31m", 6);
  const FieldProblems problems = checkScenario(sc);
  REQUIRE_FALSE(problems.empty());
  CHECK(problems.front().str() ==
        "profile.patient.id: must not contain control or bidi-override characters (U+001B at "
        "character 2)");
}

TEST_CASE("printableText escapes what could drive a terminal, keeps the rest", "[text]") {
  CHECK(printableText("plain é 李 — ok") == "plain é 李 — ok");
  CHECK(printableText(std::string("a\0b", 3)) == "a\\u{0}b");
  CHECK(printableText("\x1b[2J\t\n\x7f") == "\\u{1B}[2J\\u{9}\\u{A}\\u{7F}");
  CHECK(printableText("\xC2\x9B"
                      "1m") == "\\u{9B}1m");
  CHECK(printableText("\xE2\x80\xAE"
                      "evil") == "\\u{202E}evil");
  CHECK(printableText("\xFF\xC3") == "\\x{FF}\\x{C3}");  // not UTF-8: each byte
  const std::string once = printableText("\x1b\xE2\x81\xA6\xFF");
  CHECK(printableText(once) == once);  // idempotent: a message quoted in a message stays
  // Problems print through it, every part.
  const Problem p{"f\x1b.json", "na\nme", "got \"\xE2\x80\x8F\""};
  CHECK(p.str() == "f\\u{1B}.json: na\\u{A}me: got \"\\u{200F}\"");
  const FieldProblem fp{"k\x1b", "is unknown", "\x9b"};
  CHECK(fp.str() == "k\\u{1B}: is unknown (got \\x{9B})");
}

TEST_CASE("a session holds at most kMaxControllerChanges changes", "[text][changes]") {
  const ProfileDirs dirs{kjosim::test::bundledProfilesDir(), "/nonexistent"};
  const auto session = [](std::size_t n) {
    std::string changes;
    for (std::size_t i = 0; i < n; ++i)
      changes +=
          (i ? ", [" : "[") + std::to_string(0.001 * static_cast<double>(i)) + ", \"k\", 1.5]";
    return R"({"kind": "session", "profile": "reference-adult",
               "trajectory": {"type": "sinusoid"}, "run": {"duration_s": 30},
               "controller_changes": [)" +
           changes + "]}";
  };
  Problems problems;
  CHECK(parseSession(session(kMaxControllerChanges), "s.json", dirs, problems));
  CHECK(problems.empty());
  CHECK_FALSE(parseSession(session(20000), "s.json", dirs, problems));
  REQUIRE(problems.size() == 1);
  CHECK(problems.front().str() ==
        "s.json: controller_changes: 20000 changes; a session holds at most 1000");
  // Built in code (not from a file): checkScenario says the same.
  Scenario sc;
  sc.profile = test::referenceAdult();
  sc.run.duration_s = 30.0;
  sc.controller_changes.assign(kMaxControllerChanges + 1, ControllerChange{1.0, "k", 1.5, {}});
  const FieldProblems fp = checkScenario(sc);
  REQUIRE(fp.size() == 1);
  CHECK(fp.front().str() == "controller_changes: 1001 changes; a session holds at most 1000");
}

TEST_CASE("live changes stop at the cap, the scheduled ones keep their room", "[text][changes]") {
  Scenario sc;
  sc.profile = test::referenceAdult();
  sc.run.duration_s = 10.0;
  // Scheduled late: still to come when the live ones are asked for.
  for (std::size_t i = 0; i < 10; ++i)
    sc.controller_changes.push_back({5.0 + 0.01 * static_cast<double>(i), "k", 1.5, {}});
  Simulation sim(sc);
  std::size_t applied = 0;
  std::string reason;
  for (std::size_t i = 0; i < kMaxControllerChanges && reason.empty(); ++i) {
    REQUIRE(sim.advance());
    reason = sim.applyControllerChanges({{0.0, "k", 1.0 + 0.001 * static_cast<double>(i), {}}});
    if (reason.empty()) ++applied;
  }
  CHECK(applied == kMaxControllerChanges - 10);
  CHECK(reason ==
        "this run already holds 1000 controller changes, the most a session can hold (1000)");
  while (sim.advance()) {
  }
  CHECK(sim.appliedChanges().size() == kMaxControllerChanges);  // the 10 scheduled ones ran
}
