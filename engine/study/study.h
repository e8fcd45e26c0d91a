// Population studies: one base scenario x a population of variations of the profile x
// an optional grid of controller settings, every run an ordinary Simulation, judged by its
// verdict (verdict.h) and summarised.
//
// - Study: plain data, what a study file says (study_io.h reads and writes it). Any thread may
//   use a const Study.
// - sampleStudy(): the population, reproducibly from Study::seed (see "Sampling" below); pure.
// - memberScenario(): the scenario of one run (member x grid point); running it alone with a
//   Simulation gives the same bits as inside the study.
// - runStudy(): runs the runs of one shard on `jobs` threads and returns one MemberResult per run
//   (in run order, whatever the thread count) and the merged envelope. Called from one thread;
//   it blocks until every worker has stopped. Progress and cancellation are described at
//   StudyRunOptions.
// - StudyEnvelope: per time bin, for the error, the current and s, an exact mergeable summary of
//   the population (counts in fixed cells, exact min/max): merge() of shards in any order gives
//   the same bits as one run of all members.
//
// Sampling (reproducible, and portable as far as said below). The generator is
// std::mt19937_64 (its sequence is fixed by the standard) seeded with Study::seed; the uniform
// and normal transforms are our own (std distributions differ between libraries):
//   u = ((x >> 11) + 0.5) 2^-53 in (0, 1); integers below n by rejection of x >= n floor(2^64/n).
// Member 0 is the base scenario itself (nothing set). For members 1..N-1, Latin hypercube
// (default): per variation, in file order, a Fisher-Yates permutation p of the N-1 strata (draws
// for i = N-2 down to 1) and then N-1 jitters u_i; u = (p_i + u_i) / (N-1). Random: for member
// 1..N-1, for each variation in order, one u. Then, when spasm_seeds is set, one draw per member
// 1..N-1 gives its human_torque.seed (x >> 32). u maps to the value by the variation's
// distribution: uniform lo + u (hi - lo); normal (truncated to [lo, hi]) centre + sigma z with
// z = inverse normal CDF of Phi(-k) + u (Phi(k) - Phi(-k)), k = sigmas, sigma = half-width / k
// (Acklam's rational approximation, relative error < 1.2e-9). Uniform variations and LHS
// strata use integer and IEEE arithmetic only (the same bits everywhere); the normal transform
// also calls std::log and std::erfc, which the standard does not require to be correctly
// rounded: its values are the same on the same C library (glibc here), maybe not elsewhere.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/run/parallel_runs.h"
#include "engine/run/signals.h"
#include "engine/run/simulator.h"

namespace kjosim {

enum class StudyDistribution { Uniform, Normal };
inline constexpr std::array<std::string_view, 2> kStudyDistributionNames = {"uniform", "normal"};
enum class StudySampling { LatinHypercube, Random };
inline constexpr std::array<std::string_view, 2> kStudySamplingNames = {"lhs", "random"};

/// One varied profile field, by its dotted path in the profile JSON ("patient.body_mass_kg").
struct StudyVariation {
  std::string field;
  bool relative = true;  // true: nominal x (1 +- percent / 100); false: [low, high]
  double percent = 0.0;
  double low = 0.0, high = 0.0;  // the range (filled from percent by the reader too)
  StudyDistribution distribution = StudyDistribution::Uniform;
  double sigmas = 2.0;   // normal: the half-range is this many standard deviations
  double nominal = 0.0;  // the base profile's value (member 0)
};

/// One axis of the controller grid: a ControllerParams field by its key (a number: values; a
/// choice such as type or switching: tokens).
struct StudyGridAxis {
  std::string name;
  bool choice = false;
  std::vector<double> values;
  std::vector<std::string> tokens;
  std::size_t size() const { return choice ? tokens.size() : values.size(); }
};

struct Study {
  std::string name = "Study";
  std::string description;
  Scenario base;
  long long members = 100;  // including member 0, the nominal scenario
  std::uint64_t seed = 1;
  StudySampling sampling = StudySampling::LatinHypercube;
  std::vector<StudyVariation> variations;
  bool spasm_seeds = false;  // draw human_torque.seed per member (spasm mode, random onsets)
  std::vector<StudyGridAxis> grid;
  double envelope_bin_s = 0.05;  // width of the envelope's time bins

  long long gridPoints() const;
  /// members x grid points; run r is member r % members at grid point r / members.
  long long runs() const { return members * gridPoints(); }
  /// Control steps of one run (all runs have the same duration and dt_s).
  long long stepsPerRun() const;
  /// Steps of the run per envelope bin, and the number of bins.
  long long stepsPerBin() const;
  long long envelopeBins() const;
};

/// The study file's own fields (name, description, members, seed, sampling, spasm_seeds,
/// envelope_bin_s), a variation's and a grid axis's: the one table the reader (study_io.h), the
/// writer and `kjosim-cli schema` walk. `base`, a variation's `range` and an axis's `values`
/// are structured and read beside it (docs/studies.md).
void visitFields(FieldVisitor& v, Study& study);
void visitFields(FieldVisitor& v, StudyVariation& variation);
void visitFields(FieldVisitor& v, StudyGridAxis& axis);

/// Limits a study file is held to (refused beyond them).
inline constexpr long long kMaxStudyMembers = 100000;
inline constexpr long long kMaxStudyRuns = 1000000;
inline constexpr double kMaxStudySteps = 2e10;  // runs x steps per run
inline constexpr std::size_t kMaxStudyVariations = 32;
inline constexpr long long kMaxStudyGridPoints = 1000;
inline constexpr std::size_t kMaxStudyGridAxes = 4;
inline constexpr std::size_t kMaxStudyGridValues = 100;         // values per axis
inline constexpr long long kMaxStudySeed = 9007199254740991LL;  // 2^53 - 1: exact in JSON
inline constexpr long long kMaxEnvelopeCells = 4000000;         // grid points x bins (memory bound)

/// The sampled population: values[m][v] of variation v for member m (member 0 nominal), and the
/// human_torque.seed of each member.
struct StudySamples {
  std::vector<std::vector<double>> values;
  std::vector<long long> seeds;
};
StudySamples sampleStudy(const Study& study);

/// The grid point's settings as "name=value" texts, in axis order ("rho=3", "switching=sat").
std::vector<std::string> gridSettings(const Study& study, long long grid_point);
/// Applies a grid point's settings to a controller (values were checked when the study was read).
void applyGridPoint(const Study& study, long long grid_point, ControllerParams& params);

/// The scenario of run r (member r % members at grid point r / members).
Scenario memberScenario(const Study& study, const StudySamples& samples, long long run);

// --- the fields a study names: lookups in the field index (FieldIndex) -----------------------

/// A numeric profile field and its value in one profile.
struct FieldRef {
  bool found = false;
  bool optional = false;  // an optionalNumber
  bool has_value = false;
  double value = 0.0;
  NumberSpec spec{};  // key/unit/help views point into the static specs of visitFields()
};
/// The numeric profile field (a number or an optional number, not the whole-number seed) at the
/// dotted path `path` ("patient.body_mass_kg"); found = false if none.
FieldRef findProfileField(const Profile& profile, const std::string& path);
/// Sets it if `value` keeps its rule; false (profile unchanged) if no such field or it does not.
bool setProfileField(Profile& profile, const std::string& path, double value);
/// Every numeric profile field's dotted path, in the schema's order.
std::vector<std::string> profileFieldPaths();

/// A ControllerParams field by key (or dotted path): a number (spec) or a choice (options).
struct ControllerFieldRef {
  bool found = false;
  bool choice = false;
  NumberSpec spec{};
  std::vector<std::string> options;
};
ControllerFieldRef findControllerField(const std::string& key);
/// Sets a controller choice field by its token; false if unknown.
bool setControllerChoice(ControllerParams& params, const std::string& key,
                         const std::string& token);

// --- results -------------------------------------------------------------------------------

/// The metric columns of members.csv, in order (NaN = absent, e.g. no reaching time).
inline constexpr std::array<std::string_view, 16> kStudyMetricNames = {"rms_error_rad",
                                                                       "max_error_rad",
                                                                       "rms_error_after_reach_rad",
                                                                       "max_error_after_reach_rad",
                                                                       "reaching_time_s",
                                                                       "ts_bound_s",
                                                                       "peak_current_A",
                                                                       "current_sq_integral_A2s",
                                                                       "saturation_time_s",
                                                                       "saturation_events",
                                                                       "stop_contact_time_s",
                                                                       "stop_contact_events",
                                                                       "chattering_index_A_per_s",
                                                                       "steps",
                                                                       "duration_s",
                                                                       "aborted_at_s"};

struct MemberResult {
  long long run = -1;  // index; -1: not run (cancelled, or another shard's)
  std::array<double, kStudyMetricNames.size()> metrics{};
  VerdictLevel level = VerdictLevel::Ok;
  std::string reasons;     // the verdict's reasons, " | "-separated ("" when OK)
  double first_t_s = 0.0;  // time of the first reason of the worst level (0 if OK)
  /// Machine-readable kind of that first reason: its VerdictReason::what ("current_limit",
  /// "chattering", "abort", ...; verdict.h), kCannotRunReason for a run that could not be built,
  /// "" when OK. The plain-words summary groups runs by it (members.csv `first_reason`).
  std::string kind;
  bool ran() const { return run >= 0; }
};
inline constexpr const char* kCannotRunReason = "cannot_run";

/// Metrics row of a finished (or faulted) Simulation; `error` when it could not be built.
MemberResult resultOf(long long run, const RunMetrics& metrics, const std::optional<Fault>& fault);
MemberResult resultOfInvalid(long long run, const std::string& why);

/// Mergeable per-time-bin summary of a signal over the population. Each run contributes per
/// bin one value: its sample of largest magnitude in the bin (signed; the peak the bin saw).
/// Cells: 0 for |x| < 2^-20; else per sign 4 cells per octave from 2^-20 to 2^10 (the last
/// open-ended), cut exactly by frexp, so a cell is at most 19 % wide relative to its value.
class EnvelopeStats {
 public:
  static constexpr int kOctaves = 30, kPerOctave = 4, kMinExponent = -19;  // 2^-20 = 0.5 2^-19
  static constexpr int kCellsPerSign = kOctaves * kPerOctave;
  static constexpr int kCells = 2 * kCellsPerSign + 1;
  static int cellOf(double x);
  static double cellValue(int cell);  // a representative value inside the cell

  void add(double x);
  void merge(const EnvelopeStats& other);
  long long count() const { return count_; }
  double min() const { return min_; }
  double max() const { return max_; }
  /// Nearest-rank quantile q in [0, 1] from the cells, clamped to [min, max]; NaN if empty.
  double quantile(double q) const;
  const std::vector<std::uint32_t>& cells() const { return cells_; }
  /// Restores from saved state (study-merge).
  void restore(long long count, double min, double max, std::vector<std::uint32_t> cells);

 private:
  long long count_ = 0;
  double min_ = 0.0, max_ = 0.0;
  std::vector<std::uint32_t> cells_;  // empty until the first add (most bins of a shard are)
};

/// The signals a study's envelope keeps per bin (their peak by magnitude), in its order: rows of
/// the signal table (engine/run/signals.h), whose CSV column names them in envelope.csv.
inline constexpr std::array<Signal, 3> kEnvelopeSignals = {Signal::Error, Signal::Current,
                                                           Signal::Surface};

/// Stats per grid point x bin x signal.
class StudyEnvelope {
 public:
  StudyEnvelope() = default;
  StudyEnvelope(long long grid_points, long long bins);
  long long gridPoints() const { return grid_points_; }
  long long bins() const { return bins_; }
  EnvelopeStats& at(long long grid, long long bin, std::size_t signal) {
    return stats_[index(grid, bin, signal)];
  }
  const EnvelopeStats& at(long long grid, long long bin, std::size_t signal) const {
    return stats_[index(grid, bin, signal)];
  }
  /// Adds other's counts (same shape); exact and order-independent.
  void merge(const StudyEnvelope& other);

 private:
  std::size_t index(long long grid, long long bin, std::size_t signal) const {
    return (static_cast<std::size_t>(grid) * static_cast<std::size_t>(bins_) +
            static_cast<std::size_t>(bin)) *
               kEnvelopeSignals.size() +
           signal;
  }
  long long grid_points_ = 0, bins_ = 0;
  std::vector<EnvelopeStats> stats_;
};

/// Which runs a shard runs: r with r % count == index - 1 (index 1..count).
struct StudyShard {
  long long index = 1, count = 1;
  bool contains(long long run) const { return run % count == index - 1; }
};

struct StudyRunOptions {
  unsigned jobs = 0;  // worker threads; 0 = std::thread::hardware_concurrency()
  StudyShard shard;
  /// Set by any thread (or a signal handler: it is a lock-free atomic) to stop: every worker
  /// checks it every kCancelCheckSteps control steps (< 1 ms of a run) and between runs.
  const std::atomic<bool>* cancel = nullptr;
  /// Called after each finished run with (runs done, runs of this shard), from a worker thread;
  /// calls are serialised by the runner (never two at once) but not on the caller's thread. It
  /// must be quick (it holds up that worker) and must not call runStudy.
  std::function<void(long long done, long long total)> progress;
};
inline constexpr long long kCancelCheckSteps = 2048;
inline constexpr unsigned kMaxStudyJobs = kMaxParallelWorkers;  // more are not started

struct StudyRunResult {
  std::vector<MemberResult> results;  // one per run of the study, by run index; other shards'
                                      // (and cancelled) runs have run = -1
  StudyEnvelope envelope;
  bool cancelled = false;
  long long runs_done = 0;
};

/// Runs the shard's runs. Throws std::invalid_argument for a bad shard or a study whose runs
/// exceed the limits above (the reader refuses those files before).
StudyRunResult runStudy(const Study& study, const StudyRunOptions& options);

/// Runs one run alone as the study does, adding its envelope values to `envelope` when given.
MemberResult runStudyMember(const Study& study, const StudySamples& samples, long long run,
                            StudyEnvelope* envelope, const std::atomic<bool>* cancel = nullptr);

// --- the study's verdict -------------------------------------------------------------------

/// Worst run: highest verdict level, then the longest saturation time, then the largest RMS
/// error, then the lowest run index. -1 if nothing ran.
long long worstRun(const std::vector<MemberResult>& results);

}  // namespace kjosim
