#include "identify_command.h"

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <iostream>

#include "cli_common.h"
#include "engine/identify/identify.h"
#include "engine/identify/identify_io.h"
#include "engine/identify/recording.h"
#include "engine/io/io.h"

namespace kjosim::cli {
namespace {

namespace fs = std::filesystem;

/// --columns t=COL,theta=COL,current=COL: the keys given name their columns; the rest keep the
/// run CSV's names.
bool parseColumns(const std::string& text, RecordingColumns& columns, Problems& problems) {
  const std::size_t before = problems.size();
  std::size_t at = 0;
  while (!text.empty() && at <= text.size()) {
    const std::size_t comma = std::min(text.find(',', at), text.size());
    const std::string item = text.substr(at, comma - at);
    at = comma + 1;
    const std::size_t eq = item.find('=');
    const std::string key = item.substr(0, eq);
    std::string* target = key == "t" || key == "time" ? &columns.time
                          : key == "theta"            ? &columns.theta
                          : key == "current"          ? &columns.current
                                                      : nullptr;
    if (eq == std::string::npos || eq + 1 == item.size()) {
      problems.push_back({"", "--columns",
                          "\"" + item + "\" must be KEY=COLUMN (e.g. t=time_s,theta=knee_deg," +
                              "current=motor_A)"});
    } else if (!target) {
      problems.push_back(
          {"", "--columns",
           "unknown key \"" + key + "\" in \"" + item + "\" (the keys: t, theta, current)"});
    } else if (!target->empty()) {
      problems.push_back({"", "--columns", "the key \"" + key + "\" is given twice"});
    } else {
      *target = item.substr(eq + 1);
    }
  }
  return problems.size() == before;
}

/// Today's date, ISO 8601 (UTC): the fit's date in the profile's record.
std::string today() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char buf[16];
  std::strftime(buf, sizeof buf, "%Y-%m-%d", &utc);
  return buf;
}

std::string figure(double v, const char* format) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

/// The human summary: the four estimates with their intervals beside the base's values, the fit,
/// what was left out and why, the warnings.
void printSummary(const PlantFit& fit, const std::string& base_values_text) {
  for (const ParameterFit& p : fit.parameters) {
    std::cout << "  " << p.symbol << " = " << figure(p.value, "%.4g") << " " << p.unit
              << "  (95 %: " << figure(p.low, "%.4g") << " to " << figure(p.high, "%.4g") << ")\n";
  }
  std::cout << base_values_text;
  std::cout << "fit: R² " << figure(fit.r_squared, "%.4f") << ", residual "
            << figure(fit.residual_rms_A, "%.3g") << " A RMS, condition number "
            << figure(fit.condition_number, "%.3g") << ", cutoff " << figure(fit.cutoff_Hz, "%.3g")
            << " Hz (motion bandwidth " << figure(fit.motion_bandwidth_Hz, "%.3g") << " Hz)\n";
  std::cout << "samples: " << fit.samples_used << " of " << fit.samples_total << " used";
  std::string why;
  for (int r = 0; r < static_cast<int>(LeftOut::Count); ++r) {
    const long long n = fit.left_out[static_cast<std::size_t>(r)];
    if (n > 0)
      why += (why.empty() ? "" : ", ") + std::to_string(n) + " " +
             leftOutName(static_cast<LeftOut>(r));
  }
  std::cout << (why.empty() ? std::string() : "; left out: " + why) << "\n";
  for (const std::string& w : fit.warnings) std::cout << printableText("warning: " + w) << "\n";
}

/// The outputs refused before any work (engine/io/io.h: WriteTarget): the profile's folder must
/// exist and the path be a file or a stream; the report beside it must not land on a folder or
/// a refused target. `stream` is set when the profile goes to a device or FIFO (no report then).
void checkOutputs(const std::string& out, const std::string& report, bool& stream,
                  Problems& problems) {
  const fs::path path(out);
  const fs::path dir = path.has_parent_path() ? path.parent_path() : fs::path(".");
  std::error_code ec;
  std::string why;
  if (!fs::is_directory(dir, ec)) {
    problems.push_back({out, "", "cannot be written: folder " + dir.string() + " does not exist"});
    return;
  }
  const WriteTarget target = inspectWriteTarget(out, &why);
  if (target == WriteTarget::Refused) {
    problems.push_back({out, "", "cannot be written: " + why});
    return;
  }
  stream = target == WriteTarget::Stream;
  if (!stream && inspectWriteTarget(report, &why) == WriteTarget::Refused)
    problems.push_back({report, "", "the report beside --out cannot be written: " + why});
}

}  // namespace

CLI::App* addIdentifyCommand(CLI::App& app, IdentifyCliOptions& o) {
  CLI::App* c = app.add_subcommand(
      "identify",
      "Identify the patient's plant (J, B, A, tau_g) from a device recording; writes the "
      "identified profile and FILE.report.json. Exit 0 identified; 2 bad input or a fit refused "
      "(nothing written); 130 cancelled");
  c->add_option("RECORDING", o.recording,
                "CSV with a header: a kjosim run CSV, or any log with --columns")
      ->required();
  c->add_option("--profile", o.profile,
                "Base profile NAME (bundled or user) or FILE.json: its drive's km, i_max, stops")
      ->required();
  c->add_option("--columns", o.columns,
                "t=COL,theta=COL,current=COL: the columns of time (s), knee angle and motor "
                "current (A) (default: the run CSV's t_s, theta_meas_rad or theta_rad, current_A)");
  c->add_option("--theta-unit", o.theta_unit,
                "rad | deg: the angle column's unit (default rad; deg for a column named *_deg)");
  c->add_option("--from", o.from_s, "Fit from this time of the recording, s (default its start)");
  c->add_option("--to", o.to_s, "Fit up to this time of the recording, s (default its end)");
  c->add_option("--cutoff-Hz", o.cutoff_Hz,
                "Low-pass cutoff of angle and current, Hz (default: from the motion's bandwidth)");
  c->add_option("--out", o.out, "The identified profile FILE.json (report: FILE.report.json)")
      ->required();
  return c;
}

int identifyCommand(const IdentifyCliOptions& o) {
  Problems problems;
  RecordingColumns columns;
  parseColumns(o.columns, columns, problems);
  if (o.theta_unit == "rad") {
    columns.theta_unit = AngleUnit::Radian;
  } else if (o.theta_unit == "deg") {
    columns.theta_unit = AngleUnit::Degree;
  } else if (!o.theta_unit.empty()) {
    problems.push_back({"", "--theta-unit", "must be rad or deg (got \"" + o.theta_unit + "\")"});
  }
  for (const auto& [flag, value] : {std::pair{"--from", o.from_s}, std::pair{"--to", o.to_s}}) {
    if (value && !(std::isfinite(*value) && *value >= 0.0))
      problems.push_back({"", flag, "must be a time >= 0 s (got " + formatNumber(*value) + ")"});
  }
  if (o.from_s && o.to_s && !(*o.from_s < *o.to_s))
    problems.push_back({"", "--to",
                        "must be after --from (got --from " + formatNumber(*o.from_s) +
                            " s, --to " + formatNumber(*o.to_s) + " s)"});
  if (o.cutoff_Hz && !(std::isfinite(*o.cutoff_Hz) && *o.cutoff_Hz > 0.0))
    problems.push_back(
        {"", "--cutoff-Hz", "must be a frequency > 0 Hz (got " + formatNumber(*o.cutoff_Hz) + ")"});
  const std::string report_path = reportPathBeside(o.out);
  bool stream = false;
  checkOutputs(o.out, report_path, stream, problems);
  if (!problems.empty()) return reportProblems(problems);

  const auto base = resolveProfile(o.profile, defaultProfileDirs(), problems);
  if (!base) return reportProblems(problems);
  const auto recording = loadRecording(o.recording, columns, problems);
  if (!recording) {
    for (Problem& p : problems) {
      if (p.what.rfind("the header has no column", 0) == 0)
        p.what += "; name the columns with --columns t=COL,theta=COL,current=COL";
    }
    return reportProblems(problems);
  }
  IdentifyOptions options = identifyOptionsFor(*base);
  options.from_s = o.from_s;
  options.to_s = o.to_s;
  if (o.cutoff_Hz) options.cutoff_Hz = *o.cutoff_Hz;

  const IdentifyOutcome outcome = [&] {
    const CancelOnInterrupt interrupt;  // Ctrl-C cancels the fit only, not what follows
    return identifyPlant(*recording, options, interrupt.flag());
  }();
  if (!outcome.fit) {
    if (outcome.refusal == "cancelled") {
      std::cerr << "kjosim-cli: identification cancelled; nothing written to " << o.out << "\n";
      return kExitCancelled;
    }
    problems.push_back({o.recording, "", "cannot be identified: " + outcome.refusal});
    return reportProblems(problems);
  }
  const PlantFit& fit = *outcome.fit;
  const IdentificationRecord record =
      identificationRecord(fit, *recording, options.km_Nm_per_A, today());
  const Profile identified = identifiedProfile(*base, record);
  // Written only if it reads back: an estimate past a field's range (or a recording's name no
  // file may hold) is refused here, not found when the profile is next opened.
  const std::string text = profileToJson(identified);
  Problems reread;
  if (!parseProfile(text, o.out, reread)) {
    for (Problem& p : reread)
      problems.push_back({o.recording, "",
                          "the identified profile would not be valid: " + p.where + ": " + p.what});
    return reportProblems(problems);
  }
  const std::string theta_unit = recording->theta_unit == AngleUnit::Degree ? "deg" : "rad";
  const std::string report = identifyReportJson(
      fit, record, {&*recording, theta_unit, &*base, fs::path(o.out).filename().string()});
  std::string err;
  if (!writeFileAtomically(o.out, text, &err) ||
      (!stream && !writeFileAtomically(report_path, report, &err)))
    return reportProblems({{"", "", err}});

  const PlantParameters table = derivePlant(*base);
  std::cout << printableText("identified from " + record.recording + " (SHA-256 " +
                             recording->sha256.substr(0, 16) + "...), " + formatNumber(fit.from_s) +
                             " to " + formatNumber(fit.to_s) + " s:")
            << "\n";
  printSummary(fit, printableText("  base profile \"" + base->name + "\": J " +
                                  figure(table.inertia_kgm2, "%.4g") + ", B " +
                                  figure(table.viscous_Nms_per_rad, "%.4g") + ", A " +
                                  figure(table.coulomb_Nm, "%.4g") + ", τg " +
                                  figure(table.gravity_Nm, "%.4g")) +
                        "\n");
  if (stream)
    std::cout << "wrote " << o.out << "; no report: --out is a device or FIFO, not a file\n";
  else
    std::cout << "wrote " << o.out << " and " << report_path << "\n";
  return kExitOk;
}

}  // namespace kjosim::cli
