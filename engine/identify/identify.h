// Identification of the plant from a recording (docs/identification.md): the model of
// docs/model.md §1 with the patient relaxed (tau_k = 0) is linear in its parameters,
//
//   km i = J theta'' + B theta' + A sgn(theta') - tau_g cos(theta),
//
// so [J, B, A, tau_g] follow from a least-squares fit of the current over a recording of the
// angle and the current. Angle and current pass the same zero-phase low-pass (forward-backward
// Butterworth), so the filter's lag and attenuation cancel between the two sides; velocity and
// acceleration are derivatives of the filtered angle. Samples the model does not describe are
// left out, each by its reason. The fit is solved by column-pivoting QR on scaled columns; each
// parameter gets a 95 % interval from a covariance that allows for correlated residuals
// (Newey-West over the filter's memory), and a recording that cannot separate the parameters is
// refused with what motion it lacks.
//
// Pure function; reentrant, any thread. `cancel` may be set from another thread.
#pragma once

#include <array>
#include <atomic>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/identify/recording.h"
#include "engine/model/identification.h"
#include "engine/model/profile.h"

namespace kjosim {

struct IdentifyOptions {
  double km_Nm_per_A = 8.0;  // the drive's torque constant (the base profile's drive)
  double i_max_A = 8.0;      // the drive's limit: samples at it are left out as saturated
  // The fitted window of the recording's time; unset = from its start / to its end.
  std::optional<double> from_s;
  std::optional<double> to_s;
  // Left out at the window's start when it is the recording's start (no from_s): the device's
  // start-up approach (3 s by default, run.approach_s) and the controller's first transient.
  double startup_s = 3.0;
  double cutoff_Hz = 0.0;        // the low-pass cutoff; 0 = chosen from the recording
  double min_speed_deg_s = 6.0;  // slower samples are left out (static friction, sgn)
  double stop_margin_deg = 2.0;  // samples this close to 0 or 120 deg are left out
  double theta_min_rad = 0.0;    // the mechanical stops
  double theta_max_rad = 2.0943951023931953;
};

/// Why a sample was left out of the fit, in the order they are tested (a sample counts once).
enum class LeftOut { Window, Startup, FilterEdge, Stop, Saturated, Slow, Count };
/// "outside the window", "start-up", …: the keys of the identification's JSON record.
const char* leftOutName(LeftOut reason);
/// "%1 start-up": the reason with its count, as a refusal and the GUI write it (a template of
/// identifyTemplates()).
const char* leftOutCountTemplate(LeftOut reason);
/// Every template a refusal, a warning or a left-out name is made of (identify_words.h; the GUI
/// lists them for translation).
const std::vector<std::string_view>& identifyTemplates();

struct ParameterFit {
  const char* key;     // the override it sets: "inertia_kgm2", "viscous_Nms_per_rad", ...
  const char* symbol;  // "J", "B", "A", "τg"
  const char* unit;    // "kg·m²", "N·m·s/rad", "N·m", "N·m"
  double value = 0.0;
  double std_error = 0.0;   // of the estimate (correlated residuals allowed for)
  double systematic = 0.0;  // the bound of what the recording cannot decide (see identify.cpp)
  double low = 0.0;         // 95 % interval: value -+ (1.96 std_error + systematic)
  double high = 0.0;
};

struct PlantFit {
  std::array<ParameterFit, 4> parameters;  // J, B, A, tau_g
  double r_squared = 0.0;                  // of the filtered current by the fit
  double residual_rms_A = 0.0;
  double condition_number = 0.0;     // of the regressor, columns scaled to unit norm
  double cutoff_Hz = 0.0;            // used
  double motion_bandwidth_Hz = 0.0;  // the recording's, that the automatic cutoff came from
  double sample_period_s = 0.0;
  double from_s = 0.0, to_s = 0.0;  // the window fitted
  long long samples_total = 0;      // rows in the recording
  long long samples_used = 0;
  std::array<long long, static_cast<int>(LeftOut::Count)> left_out{};  // by reason
  std::vector<std::string> warnings;  // doubtful but not refused (e.g. a short recording)
  // For the fit chart: every row's time, filtered current, predicted current (NaN only within
  // the filter's edge at either end: a row left out for another reason is still predicted) and
  // whether it was used.
  std::vector<double> t_s, measured_A, predicted_A;
  std::vector<std::uint8_t> used;
};

struct IdentifyOutcome {
  std::optional<PlantFit> fit;  // set when the fit succeeded
  // Why there is no fit, as the user reads it: what the recording lacks ("it moves only in
  // flexion: record both directions"), an impossible result (J <= 0), or "cancelled".
  std::string refusal;
};

/// Fits [J, B, A, tau_g] to a recording. Never throws for a bad recording: the refusal says why.
IdentifyOutcome identifyPlant(const Recording& recording, const IdentifyOptions& options,
                              const std::atomic<bool>* cancel = nullptr);

/// The options a base profile gives: its drive's km and i_max, its stops.
IdentifyOptions identifyOptionsFor(const Profile& base);

/// What the profile keeps of a fit (identification.h). `date` is ISO 8601.
IdentificationRecord identificationRecord(const PlantFit& fit, const Recording& recording,
                                          double km_Nm_per_A, const std::string& date);

/// The base profile with the fit's estimates as its overrides (J, B, A, tau_g), the record as
/// its identification, and a description that says where they came from.
Profile identifiedProfile(const Profile& base, const IdentificationRecord& record);

}  // namespace kjosim
