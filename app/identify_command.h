// `kjosim-cli identify RECORDING.csv --profile BASE --out FILE.json` (docs/identification.md): the
// plant of engine/identify/identify.h fitted to a device recording, written as BASE with the
// estimates as its overrides and the fit as its identification, and FILE.report.json beside it.
// Called from kjosim_cli.cpp's main() on its one thread; SIGINT during the fit cancels it.
#pragma once

#include <optional>
#include <string>

namespace CLI {
class App;
}

namespace kjosim::cli {

struct IdentifyCliOptions {
  std::string recording;   // RECORDING.csv
  std::string profile;     // --profile BASE: a bundled or user name, or FILE.json
  std::string columns;     // --columns t=COL,theta=COL,current=COL ("" = the run CSV's names)
  std::string theta_unit;  // --theta-unit rad|deg ("" = rad, or deg for a column named *_deg)
  std::optional<double> from_s, to_s;  // --from, --to: the fitted window of the recording's time
  std::optional<double> cutoff_Hz;     // --cutoff-Hz: the low-pass (default: from the recording)
  std::string out;                     // the identified profile FILE.json
};

/// Registers `identify` on `app`, filling `options`.
CLI::App* addIdentifyCommand(CLI::App& app, IdentifyCliOptions& options);

/// Exit codes (cli_common.h): 0 identified, both files written; 2 bad usage, a bad recording or
/// profile, or a fit refused (the message says what the recording lacks), nothing written; 130
/// cancelled (Ctrl-C), nothing written.
int identifyCommand(const IdentifyCliOptions& options);

}  // namespace kjosim::cli
