// `kjosim-cli paper`: the paper's claims checked (Markdown table) and the data and gnuplot
// figures of its Figures 3 to 9. Called from kjosim_cli.cpp's main() (UI-free, one thread).
#pragma once

#include <string>

namespace CLI {
class App;
}

namespace kjosim::cli {

struct PaperOptions {
  std::string out_dir;  // --out DIR: CSVs, .gp scripts, PNGs, README.md, claims.md
  bool claims = false;  // --claims: print the claims table on stdout
};

/// Registers the `paper` subcommand on `app`, filling `options`.
CLI::App* addPaperCommand(CLI::App& app, PaperOptions& options);

/// Runs it. Exit 0 on success (also when gnuplot is missing: the CSVs and scripts are written
/// and stderr says how to draw them), 2 on bad usage or a folder that cannot be written.
int paperCommand(const PaperOptions& options);

}  // namespace kjosim::cli
