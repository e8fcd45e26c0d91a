// The man pages kjosim(1) and kjosim-cli(1) against --help: every option (and positional) that
// --help lists, of the program and of each kjosim-cli command, is in the page, and the page lists
// nothing --help does not; the pages the build installs are these bytes; man renders them without
// a warning. And --help / --version / --help-man of the GUI work with no display at all.
#include <catch2/catch.hpp>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include "../support/process.h"
#include "../support/test_paths.h"

namespace {

using kjosim::test::ProcessResult;

const std::filesystem::path& workDir() {
  static const std::filesystem::path dir = kjosim::test::makeWorkDir("kjosim-man-test");
  return dir;
}

// No display of any kind: the environment of a package build or an ssh session.
ProcessResult headless(const std::string& program, const std::string& args) {
  return kjosim::test::runShell(
      workDir(),
      "env -u DISPLAY -u WAYLAND_DISPLAY -u QT_QPA_PLATFORM ASAN_OPTIONS=detect_leaks=0 '" +
          program + "' " + args);
}

// "--name" and "-n" tokens of a --help text's option column (the first word(s) of each line
// that starts with spaces and a dash), and the positionals of CLI11's "Positionals:" block.
std::set<std::string> helpOptions(const std::string& help) {
  std::set<std::string> out;
  std::istringstream in(help);
  std::string line;
  bool positionals = false;
  // The option column starts at most 4 spaces in; wrapped descriptions are further right.
  const std::regex option_line(R"(^ {1,4}(-[^ ].*?)(\s{2,}|$))");
  const std::regex name(R"((--?[A-Za-z?][A-Za-z0-9-]*))");
  while (std::getline(in, line)) {
    if (line.rfind("Positionals:", 0) == 0) {
      positionals = true;
      continue;
    }
    if (!line.empty() && line[0] != ' ') positionals = false;
    std::smatch m;
    if (positionals && std::regex_search(line, m, std::regex(R"(^\s+([A-Z][A-Z_]*)\s)"))) {
      out.insert(m[1]);
    } else if (std::regex_search(line, m, option_line)) {
      const std::string names = m[1];
      // Only the names before the value placeholder (<P>, TEXT, FLOAT ...).
      for (std::sregex_iterator it(names.begin(), names.end(), name), end; it != end; ++it)
        out.insert((*it)[1]);
    }
  }
  return out;
}

// The names of a man page's .TP tags (\fB\-\-name\fR and \fIFILE\fR), within one section or
// subsection: from the line `.SS "title"` (or `.SH`) to the next heading.
std::set<std::string> manOptions(const std::string& roff, const std::string& heading) {
  std::set<std::string> out;
  const auto start = roff.find(heading + "\n");
  REQUIRE(start != std::string::npos);
  auto end = roff.find("\n.S", start + heading.size());
  const std::string part = roff.substr(start, end == std::string::npos ? end : end - start);
  std::istringstream in(part);
  std::string line;
  bool tag = false;
  const std::regex name(R"(\\f[BI]([^\\]|\\-)+\\fR)");
  while (std::getline(in, line)) {
    if (tag) {
      // The names; a value placeholder (italic, after a name) is not one, a positional is.
      bool first = true;
      for (std::sregex_iterator it(line.begin(), line.end(), name), e; it != e; ++it) {
        std::string n = it->str();
        n = std::regex_replace(n.substr(3, n.size() - 6), std::regex(R"(\\-)"), "-");
        if (n[0] == '-' || first) out.insert(n);
        first = false;
      }
    }
    tag = line == ".TP";
  }
  return out;
}

std::string gunzip(const std::string& path) {
  return headless("zcat", "'" + path + "'").out;
}

}  // namespace

TEST_CASE("kjosim --help, --version and --help-man need no display", "[man]") {
  const ProcessResult help = headless(kjosim::test::guiProgram(), "--help");
  INFO(help.err);
  CHECK(help.code == 0);
  CHECK_THAT(help.out, Catch::Contains("--autostart"));
  const ProcessResult version = headless(kjosim::test::guiProgram(), "--version");
  CHECK(version.code == 0);
  CHECK(version.out == "kjosim " KJOSIM_VERSION "\n");
  const ProcessResult man = headless(kjosim::test::guiProgram(), "--help-man");
  CHECK(man.code == 0);
  CHECK_THAT(man.out, Catch::StartsWith(".TH \"KJOSIM\" 1"));
  // The hidden generator option is not advertised.
  CHECK_THAT(help.out, !Catch::Contains("--help-man"));
}

TEST_CASE("kjosim(1) lists exactly the options kjosim --help lists", "[man]") {
  const std::string help = headless(kjosim::test::guiProgram(), "--help").out;
  const std::string roff = headless(kjosim::test::guiProgram(), "--help-man").out;
  const std::set<std::string> from_help = helpOptions(help);
  REQUIRE(from_help.count("--quit-after") == 1);
  REQUIRE(from_help.count("-p") == 1);
  CHECK(manOptions(roff, ".SH \"OPTIONS\"") == from_help);
  CHECK(gunzip(kjosim::test::manDir() + "/kjosim.1.gz") == roff);  // the page the build installs
}

TEST_CASE("kjosim-cli(1) lists every option of the program and of each command", "[man]") {
  const std::string roff = headless(kjosim::test::cliProgram(), "--help-man").out;
  const std::string help = headless(kjosim::test::cliProgram(), "--help").out;
  CHECK(manOptions(roff, ".SH \"OPTIONS\"") == helpOptions(help));
  // The commands: the "Subcommands:" block of --help.
  std::set<std::string> commands;
  const std::string block = help.substr(help.find("Subcommands:"));
  const std::regex command_line(R"(\n  ([a-z][a-z-]*)\s)");
  for (std::sregex_iterator it(block.begin(), block.end(), command_line), e; it != e; ++it)
    commands.insert((*it)[1]);
  REQUIRE(commands.count("run") == 1);
  REQUIRE(commands.count("study-merge") == 1);
  for (const std::string& command : commands) {
    INFO(command);
    const std::set<std::string> from_help =
        helpOptions(headless(kjosim::test::cliProgram(), command + " --help").out);
    CHECK(from_help.count("--help") == 1);
    // Headings are roff text too: '-' is written \-.
    const std::string title = std::regex_replace(command, std::regex("-"), "\\-");
    CHECK(manOptions(roff, ".SS \"" + title + "\"") == from_help);
  }
  CHECK(manOptions(roff, ".SS \"validate\"").count("FILE") == 1);
  CHECK(manOptions(roff, ".SS \"run\"").count("--set") == 1);
  CHECK(gunzip(kjosim::test::manDir() + "/kjosim-cli.1.gz") == roff);
}

TEST_CASE("man renders both pages without a warning", "[man]") {
  for (const char* page : {"kjosim.1.gz", "kjosim-cli.1.gz"}) {
    INFO(page);
    // What lintian runs: warnings go to stderr.
    const ProcessResult r = headless(
        "env", std::string("LC_ALL=C.UTF-8 MANROFFSEQ= MANWIDTH=80 man --warnings -E UTF-8 -l "
                           "-Tutf8 -Z '" +
                           kjosim::test::manDir() + "/") +
                   page + "'");
    CHECK(r.code == 0);
    CHECK(r.err.empty());
    CHECK_THAT(r.out, Catch::Contains("KJOSIM_DATA_DIR"));
  }
}
