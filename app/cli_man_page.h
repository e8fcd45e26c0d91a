// kjosim-cli(1) from the parsed CLI11 App: every visible option and positional of the program and
// of each command, with the description --help shows. Main thread.
#pragma once

#include <string>

namespace CLI {
class App;
}

namespace kjosim::cli {

std::string manPage(const CLI::App& app, const std::string& version);

}  // namespace kjosim::cli
