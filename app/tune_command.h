// `kjosim-cli tune` (docs/tuning.md): the robust gain tuner of engine/tune/tune.h on one scenario,
// writing the tuned session and tuned.report.json beside it. Called from kjosim_cli.cpp's main()
// on its one thread; the tuner's workers are its own. SIGINT during a tuning sets the cancel
// flag.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "device_option.h"

namespace CLI {
class App;
}

namespace kjosim::cli {

struct TuneCliOptions {
  std::string session, profile, trajectory, controller;
  std::string protocol;     // --protocol FILE: tune for a whole therapy session (its worst block)
  DeviceCliOptions device;  // applied to the base scenario before tuning (docs/tuning.md)
  std::optional<long long> budget;
  unsigned jobs = 0;
  std::optional<double> target_deg;
  std::optional<long long> seed;
  std::vector<std::string> params;  // KEY=LOW:HIGH (log-scaled when both > 0 unless :lin)
  std::vector<std::string> fixed;   // KEYs left out of the default box
  std::string variations = "table-uncertainty";
  std::optional<double> long_session_s;
  std::string out;  // the tuned session FILE.json (a protocol's: the tuned protocol; the report:
                    // FILE.report.json)
};

/// Registers `tune` on `app`, filling `options`.
CLI::App* addTuneCommand(CLI::App& app, TuneCliOptions& options);

/// Exit codes (cli_common.h; also in the command's help and docs/tuning.md): 0 tuned, the target
/// met and every check passed; 4 the best set found is written but it misses the target or a check
/// (the message says which); 2 bad usage or invalid input, nothing written; 130 cancelled (Ctrl-C),
/// nothing written.
int tuneCommand(const TuneCliOptions& options);

}  // namespace kjosim::cli
