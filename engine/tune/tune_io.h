// The tuning report file, tuned.report.json (docs/tuning.md "The report"): what was tuned (the
// box, the variation set, the seed, the target, the budget), the before and after controllers
// with their nominal figures, every constraint of the kept set with its value, limit and margin,
// the runs and candidates used, the wall time, the long-session switching note, and the message.
// `kjosim-cli tune` writes it next to the tuned session; the PDF report's tuning section and the
// GUI read it back with readTuneReport().
//
// The file: {"kind": "tune_report", "version": 1, ...}; keys in docs/tuning.md. Pure functions;
// any thread.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "engine/schema/problem.h"
#include "engine/tune/tune.h"

namespace kjosim {

/// What a report file holds: the result (its RunMetrics are not in the file and stay default)
/// and where it came from.
struct TuneReport {
  TuneResult result;
  std::string session_file;  // the tuned session written beside it (file name as written)
  std::string profile_name, trajectory_name;
  std::string controller;  // the law's token, "ffoasmc"
  // The device the tuning judged candidates on (docs/device.md): "ideal", "typical" or "custom"
  // ("" in a report from before the device option), and each preset field's value as the base
  // scenario held it ({"profile.sensing.encoder_counts_per_rev", "4096"}, ...).
  std::string device;
  std::vector<std::pair<std::string, std::string>> device_settings;
};

/// The report of a tuning of `base` whose tuned session is `session_file` (stored as given).
/// Numbers are written so that they read back exactly; the text ends with a newline.
std::string tuneReportJson(const TuneResult& result, const Scenario& base,
                           const std::string& session_file);

/// Reads a report's text; `file` names it in problems. nullopt with problems when invalid.
std::optional<TuneReport> parseTuneReport(const std::string& text, const std::string& file,
                                          Problems& problems);
std::optional<TuneReport> readTuneReport(const std::string& path, Problems& problems);

/// "t.json" -> "t.report.json" (the report's name beside a tuned session file).
std::string tuneReportPathFor(const std::string& session_path);

}  // namespace kjosim
