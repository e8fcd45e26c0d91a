// What a profile keeps of the identification its plant values came from (docs/identification.md):
// the recording's name and fingerprint, the fitted window, each parameter with its 95 % interval
// and the fit's figures. A profile that carries one was made by `kjosim-cli identify` or the
// Patient tab's "Identify from a recording…"; its overrides hold the estimates, and the study
// preset "identified uncertainty" varies them inside these intervals.
//
// The file's "identification" object: read and written beside the profile's fields (it is a
// record of where numbers came from, not a setting, so the Patient form, `--set` and the field
// index do not list it). Plain data; any thread may use a copy.
#pragma once

#include <string>
#include <vector>

#include "engine/schema/schema.h"

namespace kjosim {

/// One identified parameter: the estimate and its 95 % interval [low, high], in the unit of the
/// field it replaces (overrides.*).
struct IdentifiedValue {
  double value = 0.0;
  double low = 0.0;
  double high = 0.0;
};

struct IdentificationRecord {
  std::string recording;         // the recording's file name (no folder)
  std::string recording_sha256;  // lowercase hex SHA-256 of its bytes
  std::string date;              // ISO 8601 date of the fit, "2026-12-24"
  double from_s = 0.0;           // the fitted window of the recording's time
  double to_s = 0.0;
  double km_Nm_per_A = 0.0;  // the torque constant the current was scaled by (the base profile's)
  IdentifiedValue inertia_kgm2;         // J
  IdentifiedValue viscous_Nms_per_rad;  // B
  IdentifiedValue coulomb_Nm;           // A
  IdentifiedValue gravity_Nm;           // tau_g
  double r_squared = 0.0;               // of the predicted (filtered) current
  double residual_rms_A = 0.0;          // of the filtered current
  double condition_number = 0.0;        // of the column-scaled regressor
  double filter_cutoff_Hz = 0.0;        // the zero-phase low-pass of angle and current
  long long samples_used = 0;
  long long samples_left_out = 0;
  // The fit's chart, kept so a report can draw it without the recording: at most
  // kMaxFitTraceRows rows [t_s, measured_A, predicted_A] of the filtered current over the window
  // (predicted NaN is not allowed in a file: rows left out of the fit are not kept).
  std::vector<std::vector<double>> fit_trace;
};

inline constexpr std::size_t kMaxFitTraceRows = 400;

/// The fields of the file's "identification" object (schema.h), in this order.
void visitFields(FieldVisitor& v, IdentificationRecord& record);

}  // namespace kjosim
