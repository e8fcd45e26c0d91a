// kjosim-cli(1): walks the same CLI::App objects that --help prints, so neither can drift.
#include "cli_man_page.h"

#include <CLI/CLI.hpp>

#include "man_page.h"

namespace kjosim::cli {

namespace {

// The options of one App as --help lists them: options in an empty group are hidden there, so
// they are left out here too.
std::vector<man::Option> optionsOf(const CLI::App& app) {
  std::vector<man::Option> out;
  for (const CLI::Option* o : app.get_options()) {
    if (o->get_group().empty()) continue;
    man::Option m;
    if (o->get_positional() && o->get_lnames().empty() && o->get_snames().empty()) {
      m.names = {o->get_name(true)};
    } else {
      for (const std::string& s : o->get_snames()) m.names.push_back("-" + s);
      for (const std::string& l : o->get_lnames()) m.names.push_back("--" + l);
      if (o->get_expected_max() != 0) m.value = o->get_type_name();
    }
    m.help = o->get_description();
    if (o->get_required()) m.help += " (required)";
    out.push_back(std::move(m));
  }
  return out;
}

}  // namespace

std::string manPage(const CLI::App& app, const std::string& version) {
  man::Page page;
  page.name = app.get_name();
  page.summary = "the KJO Sim knee-orthosis simulator without the GUI";
  page.version = version;
  page.synopsis = {app.get_name() + " COMMAND [OPTIONS]", app.get_name() + " --help | --version"};
  man::Section description{"Description", {app.get_description()}, {}, {}};
  description.paragraphs.push_back(
      "Exit status: 0 success; 2 bad usage or invalid input, one line per problem on stderr "
      "naming the file, the field or CSV line, the rule and the value; 3 run aborted (NaN or "
      "divergence); 4 tune: the best set found misses the target or a check (written); 130 "
      "study, tune or identify cancelled.");
  page.sections.push_back(description);
  page.sections.push_back({"Options", {}, optionsOf(app), {}});
  man::Section commands{"Commands", {}, {}, {}};
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
    man::Section s{sub->get_name(), {sub->get_description()}, optionsOf(*sub), {}};
    commands.subsections.push_back(std::move(s));
    std::string line = app.get_name() + " " + sub->get_name() + " [OPTIONS]";
    for (const CLI::Option* o : sub->get_options()) {
      if (o->get_positional() && o->get_lnames().empty() && !o->get_group().empty())
        line += " " + o->get_name(true) + (o->get_expected_max() > 1 ? "..." : "");
    }
    page.synopsis.push_back(line);
  }
  page.sections.push_back(commands);
  for (man::Section& s : man::commonSections("kjosim")) page.sections.push_back(std::move(s));
  return man::render(page);
}

}  // namespace kjosim::cli
