// The one quoting function of the emitted cluster scripts and the check of what they may hold
// (app/script_text.h): every hostile string comes back from bash as the very bytes quoted;
// control, line-separator and bidi characters are refused with their position in characters.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "../support/process.h"
#include "script_text.h"

namespace fs = std::filesystem;
using kjosim::cli::scriptTextProblem;
using kjosim::cli::shellQuote;

TEST_CASE("shellQuote: bash reads back exactly the bytes quoted, whatever they are",
          "[script-text][hostile]") {
  const fs::path dir = kjosim::test::makeWorkDir("kjosim-script-text-test");
  const std::vector<std::string> hostile = {
      "",
      "plain",
      "two words",
      "new\nline",
      "carriage\rreturn",
      "line\xe2\x80\xa8separator",
      "it's",
      "'",
      "''",
      "'\\''",
      "\"double\"",
      "$(touch PWNED)",
      "`touch PWNED`",
      "${HOME}",
      "{}",
      "{=system(\"touch PWNED\")=}",
      "back\\slash\\",
      "semi;colon && or || pipe | amp &",
      "!history",
      "* ? [glob]",
      "#comment",
      "-n",
      "tab\there",
      "\x1b[31mred",
      "x\ntouch PWNED\n#",
  };
  for (std::size_t i = 0; i < hostile.size(); ++i) {
    INFO("case " << i);
    const fs::path script = dir / ("s" + std::to_string(i) + ".sh");
    const fs::path out = dir / ("out" + std::to_string(i));
    std::ofstream(script, std::ios::binary)
        << "printf '%s' " << shellQuote(hostile[i]) << " >'" << out.string() << "'\n";
    const auto r = kjosim::test::runShell(dir, "bash '" + script.string() + "'");
    CHECK(r.code == 0);
    CHECK(kjosim::test::slurp(out) == hostile[i]);
    // One word: `set --` with it gives exactly one argument.
    const fs::path count = dir / ("count" + std::to_string(i));
    std::ofstream(script, std::ios::binary)
        << "set -- " << shellQuote(hostile[i]) << "\necho $# >'" << count.string() << "'\n";
    CHECK(kjosim::test::runShell(dir, "bash '" + script.string() + "'").code == 0);
    CHECK(kjosim::test::slurp(count) == "1\n");
  }
  CHECK_FALSE(fs::exists(dir / "PWNED"));
}

TEST_CASE("scriptTextProblem: control, line-separator and bidi characters are refused",
          "[script-text][hostile]") {
  CHECK(scriptTextProblem("/home/anna/Studien/über 70").empty());
  CHECK(scriptTextProblem("").empty());
  CHECK(scriptTextProblem("a\nb") == "holds a line feed (U+000A) at character 2");
  CHECK(scriptTextProblem("\r") == "holds a carriage return (U+000D) at character 1");
  CHECK(scriptTextProblem("\t") == "holds a tab (U+0009) at character 1");
  CHECK(scriptTextProblem(std::string("a\0b", 3)) == "holds a NUL (U+0000) at character 2");
  CHECK(scriptTextProblem("\x1b[0m") == "holds a control character (U+001B) at character 1");
  CHECK(scriptTextProblem("\x7f") == "holds a control character (U+007F) at character 1");
  CHECK(scriptTextProblem("\xc2\x85") == "holds a control character (U+0085) at character 1");
  // Characters, not bytes: three é before it.
  CHECK(scriptTextProblem("\xc3\xa9\xc3\xa9\xc3\xa9\xe2\x80\xa8") ==
        "holds a line separator (U+2028) at character 4");
  CHECK(scriptTextProblem("\xe2\x80\xa9") == "holds a line separator (U+2029) at character 1");
  for (const char* bidi : {"\xe2\x80\xae", "\xe2\x80\xaa", "\xe2\x81\xa6", "\xe2\x81\xa9",
                           "\xe2\x80\x8e", "\xe2\x80\x8f", "\xd8\x9c"}) {
    INFO(bidi);
    CHECK_THAT(scriptTextProblem(std::string("x") + bidi),
               Catch::StartsWith("holds a bidi control (U+") && Catch::EndsWith("at character 2"));
  }
  CHECK(scriptTextProblem("\xff") == "is not UTF-8 text (at character 1)");
  CHECK(scriptTextProblem("ab\xe2\x80") == "is not UTF-8 text (at character 3)");
  CHECK(scriptTextProblem("\xc0\xaf") == "is not UTF-8 text (at character 1)");      // overlong
  CHECK(scriptTextProblem("\xed\xa0\x80") == "is not UTF-8 text (at character 1)");  // surrogate
  // What a context refuses on top: GNU Parallel's braces, Slurm's '%'.
  CHECK(scriptTextProblem("/a/{}", "{}") == "holds '{' at character 4");
  CHECK(scriptTextProblem("/a/%j", "%") == "holds '%' at character 4");
  CHECK(scriptTextProblem("/a/%j").empty());
}
