// A manual page in roff (man(7)), rendered from plain data that the programs build from their
// own option definitions: kjosim-cli from its CLI11 App, kjosim from its QCommandLineOption
// table. `kjosim-cli --help-man` and `kjosim --help-man` print them; the build turns them into
// kjosim-cli.1.gz and kjosim.1.gz, so the man pages and --help cannot drift apart
// (tests/app/man_page_test.cpp checks that every option --help lists is in the page).
// No Qt and no CLI11 here. Plain functions, any thread.
#pragma once

#include <string>
#include <vector>

namespace kjosim::man {

struct Option {
  std::vector<std::string> names;  // as typed, e.g. {"-p", "--profile"}; a positional: {"FILE"}
  std::string value;               // the value's placeholder, "" for a flag
  std::string help;
};

/// A section: optional prose paragraphs, then options (each a tagged paragraph).
struct Section {
  std::string title;  // e.g. "OPTIONS", "COMMANDS"
  std::vector<std::string> paragraphs;
  std::vector<Option> options;
  std::vector<Section> subsections;  // rendered as .SS
};

struct Page {
  std::string name;     // "kjosim-cli"
  std::string summary;  // the NAME line after "\-"
  std::string version;  // "0.1.0"
  std::vector<std::string> synopsis;
  std::vector<Section> sections;
};

/// The page as roff: .TH, NAME, SYNOPSIS, then the sections in order.
std::string render(const Page& page);

/// The sections both programs share: where the data comes from (the order of
/// engine/io/data_location.h), the environment, the files, and SEE ALSO.
std::vector<Section> commonSections(const std::string& other_program);

}  // namespace kjosim::man
