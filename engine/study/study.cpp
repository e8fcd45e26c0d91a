#include "engine/study/study.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
#include <random>
#include <stdexcept>
#include <thread>
#include <tuple>

namespace kjosim {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// --- dotted paths ---------------------------------------------------------------------------

/// Walks visitFields() keeping the dotted path; finds, reads or sets the numeric field at one
/// path, or lists every numeric path.
class PathVisitor final : public NumericFieldVisitor {
 public:
  enum class Mode { Find, Set, List };
  PathVisitor(Mode mode, std::string path, double value = 0.0)
      : mode_(mode), target_(std::move(path)), value_(value) {}
  FieldRef ref;
  std::vector<std::string> paths;

  void number(const NumberSpec& spec, double& value) override {
    if (!matches(spec.key)) return;
    ref.found = true;
    ref.spec = spec;
    ref.has_value = true;
    ref.value = value;
    if (mode_ == Mode::Set) value = value_;
  }
  void optionalNumber(const NumberSpec& spec, std::optional<double>& value) override {
    if (!matches(spec.key)) return;
    ref.found = true;
    ref.optional = true;
    ref.spec = spec;
    ref.has_value = value.has_value();
    ref.value = value.value_or(0.0);
    if (mode_ == Mode::Set) value = value_;
  }
  void integer(const IntegerSpec&, long long&) override {}  // seeds: see spasm_seeds
  bool beginObject(std::string_view key, std::string_view) override {
    path_.emplace_back(key);
    return true;
  }
  void endObject() override { path_.pop_back(); }

 private:
  bool matches(std::string_view key) {
    std::string full;
    for (const auto& p : path_) full += p + ".";
    full += std::string(key);
    if (mode_ == Mode::List) {
      paths.push_back(full);
      return false;
    }
    return !ref.found && full == target_;
  }
  Mode mode_;
  std::string target_;
  double value_;
  std::vector<std::string> path_;
};

/// Finds a controller field by key: numbers and choices.
class ControllerKeyVisitor final : public FieldVisitor {
 public:
  ControllerKeyVisitor(std::string key, const std::string* token = nullptr)
      : key_(std::move(key)), token_(token) {}
  ControllerFieldRef ref;
  bool set = false;
  void number(const NumberSpec& spec, double&) override {
    if (spec.key != key_ || ref.found) return;
    ref.found = true;
    ref.spec = spec;
  }
  void optionalNumber(const NumberSpec&, std::optional<double>&) override {}
  void integer(const IntegerSpec&, long long&) override {}
  void flag(const FlagSpec&, bool&) override {}
  void text(const TextSpec&, std::string&) override {}
  void choice(const ChoiceSpec& spec, std::string& token) override {
    if (spec.key != key_ || ref.found) return;
    ref.found = true;
    ref.choice = true;
    for (auto o : spec.options) ref.options.emplace_back(o);
    if (token_ &&
        std::find(spec.options.begin(), spec.options.end(), *token_) != spec.options.end()) {
      token = *token_;
      set = true;
    }
  }
  void table(const TableSpec&, std::vector<std::vector<double>>&) override {}
  void require(std::initializer_list<std::string_view>) override {}
  bool beginObject(std::string_view, std::string_view) override { return true; }
  void endObject() override {}

 private:
  std::string key_;
  const std::string* token_;
};

// --- portable random numbers (see study.h, "Sampling") ---------------------------------------

double uniformOpen01(std::mt19937_64& rng) {
  return (static_cast<double>(rng() >> 11) + 0.5) * 0x1.0p-53;
}

std::uint64_t uniformBelow(std::mt19937_64& rng, std::uint64_t n) {
  // Accept x < n floor(2^64 / n): every residue equally likely.
  const std::uint64_t limit = std::numeric_limits<std::uint64_t>::max() -
                              (std::numeric_limits<std::uint64_t>::max() % n + 1) % n;
  for (;;) {
    const std::uint64_t x = rng();
    if (x <= limit) return x % n;
  }
}

double normalCdf(double z) {
  return 0.5 * std::erfc(-z / std::sqrt(2.0));
}

/// Inverse of the standard normal CDF (P. J. Acklam's rational approximation).
double normalQuantile(double p) {
  static const double a[] = {-3.969683028665376e+01, 2.209460984245205e+02,  -2.759285104469687e+02,
                             1.383577518672690e+02,  -3.066479806614716e+01, 2.506628277459239e+00};
  static const double b[] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
                             6.680131188771972e+01, -1.328068155288572e+01};
  static const double c[] = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
                             -2.549732539343734e+00, 4.374664141464968e+00,  2.938163982698783e+00};
  static const double d[] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
                             3.754408661907416e+00};
  constexpr double lo = 0.02425, hi = 1.0 - lo;
  if (p < lo) {
    const double q = std::sqrt(-2.0 * std::log(p));
    return (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
           ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1.0);
  }
  if (p > hi) {
    const double q = std::sqrt(-2.0 * std::log(1.0 - p));
    return -(((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
           ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1.0);
  }
  const double q = p - 0.5, r = q * q;
  return (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
         (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1.0);
}

double valueOf(const StudyVariation& v, double u) {
  if (v.distribution == StudyDistribution::Uniform) return v.low + u * (v.high - v.low);
  const double centre = v.relative ? v.nominal : 0.5 * (v.low + v.high);
  const double half = v.relative ? 0.5 * (v.high - v.low) : 0.5 * (v.high - v.low);
  const double k = v.sigmas;
  const double p_lo = normalCdf(-k), p_hi = normalCdf(k);
  const double z = normalQuantile(p_lo + u * (p_hi - p_lo));
  return std::clamp(centre + (half / k) * z, v.low, v.high);
}

// --- results --------------------------------------------------------------------------------

double opt(const std::optional<double>& v) {
  return v ? *v : kNaN;
}

}  // namespace

// --- Study ----------------------------------------------------------------------------------

long long Study::gridPoints() const {
  long long n = 1;
  for (const auto& a : grid) n *= static_cast<long long>(a.size());
  return n;
}

long long Study::stepsPerRun() const {
  return static_cast<long long>(std::llround(base.run.duration_s / base.run.dt_s)) + 1;
}

long long Study::stepsPerBin() const {
  return std::max(1LL, static_cast<long long>(std::llround(envelope_bin_s / base.run.dt_s)));
}

long long Study::envelopeBins() const {
  const long long spb = stepsPerBin();
  return (stepsPerRun() + spb - 1) / spb;
}

FieldRef findProfileField(const Profile& profile, const std::string& path) {
  Profile copy = profile;
  PathVisitor v(PathVisitor::Mode::Find, path);
  visitFields(v, copy);
  return v.ref;
}

bool setProfileField(Profile& profile, const std::string& path, double value) {
  PathVisitor v(PathVisitor::Mode::Set, path, value);
  visitFields(v, profile);
  return v.ref.found;
}

std::vector<std::string> profileFieldPaths() {
  Profile p;
  PathVisitor v(PathVisitor::Mode::List, "");
  visitFields(v, p);
  return v.paths;
}

ControllerFieldRef findControllerField(const std::string& key) {
  ControllerParams p;
  ControllerKeyVisitor v(key);
  visitFields(v, p);
  return v.ref;
}

bool setControllerChoice(ControllerParams& params, const std::string& key,
                         const std::string& token) {
  ControllerKeyVisitor v(key, &token);
  visitFields(v, params);
  return v.set;
}

StudySamples sampleStudy(const Study& study) {
  const std::size_t n = static_cast<std::size_t>(std::max(1LL, study.members));
  const std::size_t dims = study.variations.size();
  StudySamples out;
  out.values.assign(n, std::vector<double>(dims));
  out.seeds.assign(n, study.base.profile.human_torque.seed);
  for (std::size_t d = 0; d < dims; ++d) out.values[0][d] = study.variations[d].nominal;
  std::mt19937_64 rng(study.seed);
  const std::size_t strata = n - 1;
  if (strata > 0 && study.sampling == StudySampling::LatinHypercube) {
    std::vector<std::uint64_t> perm(strata);
    for (std::size_t d = 0; d < dims; ++d) {
      for (std::size_t i = 0; i < strata; ++i) perm[i] = i;
      for (std::size_t i = strata - 1; i >= 1; --i) {
        std::swap(perm[i], perm[uniformBelow(rng, i + 1)]);
      }
      for (std::size_t i = 0; i < strata; ++i) {
        const double u =
            (static_cast<double>(perm[i]) + uniformOpen01(rng)) / static_cast<double>(strata);
        out.values[i + 1][d] = valueOf(study.variations[d], std::min(u, 1.0 - 0x1.0p-53));
      }
    }
  } else if (strata > 0) {
    for (std::size_t i = 1; i < n; ++i) {
      for (std::size_t d = 0; d < dims; ++d)
        out.values[i][d] = valueOf(study.variations[d], uniformOpen01(rng));
    }
  }
  if (study.spasm_seeds) {
    for (std::size_t i = 1; i < n; ++i) out.seeds[i] = static_cast<long long>(rng() >> 32);
  }
  return out;
}

std::vector<std::string> gridSettings(const Study& study, long long grid_point) {
  std::vector<std::string> out(study.grid.size());
  long long rest = grid_point;
  for (std::size_t a = study.grid.size(); a-- > 0;) {  // the last axis varies fastest
    const StudyGridAxis& axis = study.grid[a];
    const auto i = static_cast<std::size_t>(rest % static_cast<long long>(axis.size()));
    rest /= static_cast<long long>(axis.size());
    out[a] = axis.name + "=" + (axis.choice ? axis.tokens[i] : formatNumber(axis.values[i]));
  }
  return out;
}

void applyGridPoint(const Study& study, long long grid_point, ControllerParams& params) {
  long long rest = grid_point;
  for (std::size_t a = study.grid.size(); a-- > 0;) {
    const StudyGridAxis& axis = study.grid[a];
    const auto i = static_cast<std::size_t>(rest % static_cast<long long>(axis.size()));
    rest /= static_cast<long long>(axis.size());
    if (axis.choice) {
      setControllerChoice(params, axis.name, axis.tokens[i]);
    } else {
      setNumberField(params, axis.name, axis.values[i]);
    }
  }
}

Scenario memberScenario(const Study& study, const StudySamples& samples, long long run) {
  Scenario sc = study.base;
  const auto m = static_cast<std::size_t>(run % study.members);
  if (m > 0) {
    for (std::size_t d = 0; d < study.variations.size(); ++d)
      setProfileField(sc.profile, study.variations[d].field, samples.values[m][d]);
    if (study.spasm_seeds) sc.profile.human_torque.seed = samples.seeds[m];
  }
  applyGridPoint(study, run / study.members, sc.controller);
  return sc;
}

// --- results --------------------------------------------------------------------------------

MemberResult resultOf(long long run, const RunMetrics& m, const std::optional<Fault>& fault) {
  MemberResult r;
  r.run = run;
  r.metrics = {m.rms_error_rad,
               m.max_error_rad,
               opt(m.rms_error_after_reach_rad),
               opt(m.max_error_after_reach_rad),
               opt(m.reaching_time_s),
               opt(m.ts_bound_s),
               m.peak_current_A,
               m.current_sq_integral_A2s,
               m.saturation_time_s,
               static_cast<double>(m.saturation_events),
               m.stop_contact_time_s,
               static_cast<double>(m.stop_contact_events),
               m.chattering_index_A_per_s,
               static_cast<double>(m.steps),
               m.duration_s,
               fault ? fault->t_s : kNaN};
  r.level = m.verdict.level;
  bool first = true;
  for (const auto& reason : m.verdict.reasons) {
    r.reasons += (r.reasons.empty() ? "" : " | ") + reason.text;
    if (first && reason.level == r.level) {
      r.first_t_s = reason.t_s;
      r.kind = reason.what;
      first = false;
    }
  }
  return r;
}

MemberResult resultOfInvalid(long long run, const std::string& why) {
  MemberResult r;
  r.run = run;
  r.metrics.fill(kNaN);
  r.metrics[kStudyMetricNames.size() - 1] = 0.0;  // aborted at t = 0: it never started
  r.level = VerdictLevel::NotOk;
  r.reasons = "cannot run: " + why;
  r.kind = kCannotRunReason;
  return r;
}

// --- envelope -------------------------------------------------------------------------------

int EnvelopeStats::cellOf(double x) {
  const double a = std::fabs(x);
  if (!(a >= 0x1.0p-20)) return kCellsPerSign;  // the zero cell (NaN too; never added)
  int e = 0;
  const double mant = std::frexp(a, &e);  // a = mant 2^e, mant in [0.5, 1)
  int cell = 0;
  if (e - kMinExponent >= kOctaves) {
    cell = kCellsPerSign - 1;
  } else {
    const int sub = std::min(kPerOctave - 1, static_cast<int>((mant - 0.5) * 2.0 * kPerOctave));
    cell = (e - kMinExponent) * kPerOctave + sub;
  }
  return x < 0 ? kCellsPerSign - 1 - cell : kCellsPerSign + 1 + cell;
}

double EnvelopeStats::cellValue(int c) {
  if (c == kCellsPerSign) return 0.0;
  const bool negative = c < kCellsPerSign;
  const int cell = negative ? kCellsPerSign - 1 - c : c - kCellsPerSign - 1;
  const int e = cell / kPerOctave + kMinExponent, sub = cell % kPerOctave;
  const double mid = std::ldexp(0.5 + (sub + 0.5) / (2.0 * kPerOctave), e);
  return negative ? -mid : mid;
}

void EnvelopeStats::add(double x) {
  if (!std::isfinite(x)) return;
  if (cells_.empty()) cells_.assign(kCells, 0);
  ++cells_[static_cast<std::size_t>(cellOf(x))];
  if (count_ == 0) {
    min_ = max_ = x;
  } else {
    min_ = std::min(min_, x);
    max_ = std::max(max_, x);
  }
  ++count_;
}

void EnvelopeStats::merge(const EnvelopeStats& o) {
  if (o.count_ == 0) return;
  if (count_ == 0) {
    *this = o;
    return;
  }
  for (std::size_t i = 0; i < cells_.size(); ++i) cells_[i] += o.cells_[i];
  min_ = std::min(min_, o.min_);
  max_ = std::max(max_, o.max_);
  count_ += o.count_;
}

double EnvelopeStats::quantile(double q) const {
  if (count_ == 0) return kNaN;
  if (q <= 0.0) return min_;
  if (q >= 1.0) return max_;
  const auto rank =
      std::max(1LL, static_cast<long long>(std::ceil(q * static_cast<double>(count_))));
  long long seen = 0;
  for (std::size_t c = 0; c < cells_.size(); ++c) {
    seen += cells_[c];
    if (seen >= rank) return std::clamp(cellValue(static_cast<int>(c)), min_, max_);
  }
  return max_;
}

void EnvelopeStats::restore(long long count, double min, double max,
                            std::vector<std::uint32_t> cells) {
  count_ = count;
  min_ = min;
  max_ = max;
  cells_ = std::move(cells);
  if (count_ > 0 && cells_.size() != static_cast<std::size_t>(kCells))
    throw std::invalid_argument("envelope state: wrong number of cells");
}

StudyEnvelope::StudyEnvelope(long long grid_points, long long bins)
    : grid_points_(grid_points),
      bins_(bins),
      stats_(static_cast<std::size_t>(grid_points * bins) * kEnvelopeSignals.size()) {}

void StudyEnvelope::merge(const StudyEnvelope& other) {
  if (other.grid_points_ != grid_points_ || other.bins_ != bins_)
    throw std::invalid_argument("envelopes of different shapes cannot be merged");
  for (std::size_t i = 0; i < stats_.size(); ++i) stats_[i].merge(other.stats_[i]);
}

// --- runner ---------------------------------------------------------------------------------

MemberResult runStudyMember(const Study& study, const StudySamples& samples, long long run,
                            StudyEnvelope* envelope, const std::atomic<bool>* cancel) {
  const Scenario sc = memberScenario(study, samples, run);
  std::optional<Simulation> sim;
  try {
    sim.emplace(sc);
  } catch (const std::exception& e) {  // a sampled profile that breaks a cross-field rule
    return resultOfInvalid(run, e.what());
  }
  const long long spb = study.stepsPerBin(), grid = run / study.members;
  std::array<double, 3> peak{};
  long long bin = 0, in_bin = 0;
  auto flush = [&] {
    if (envelope && in_bin > 0) {
      for (std::size_t k = 0; k < peak.size(); ++k) envelope->at(grid, bin, k).add(peak[k]);
    }
    in_bin = 0;
  };
  long long n = 0;
  while (sim->advance()) {
    const Sample& s = sim->sample();
    const double v[3] = {s.error_rad, s.current_A, s.surface_rad_s};
    for (std::size_t k = 0; k < 3; ++k) {
      if (in_bin == 0 || std::fabs(v[k]) > std::fabs(peak[k])) peak[k] = v[k];
    }
    ++n;
    if (++in_bin == spb) {  // a count, not n % spb: no integer division per step
      flush();
      ++bin;
    }
    if (cancel && n % kCancelCheckSteps == 0 && cancel->load(std::memory_order_relaxed)) {
      MemberResult r;  // not a result: the caller drops it
      return r;
    }
  }
  flush();
  return resultOf(run, sim->metrics(), sim->fault());
}

StudyRunResult runStudy(const Study& study, const StudyRunOptions& options) {
  if (options.shard.count < 1 || options.shard.index < 1 ||
      options.shard.index > options.shard.count)
    throw std::invalid_argument("shard must be K/N with 1 <= K <= N");
  if (study.members < 1 || study.runs() > kMaxStudyRuns)
    throw std::invalid_argument("study has too many runs");
  const StudySamples samples = sampleStudy(study);
  std::vector<long long> todo;
  for (long long r = 0; r < study.runs(); ++r) {
    if (options.shard.contains(r)) todo.push_back(r);
  }
  StudyRunResult out;
  out.results.resize(static_cast<std::size_t>(study.runs()));
  unsigned jobs = options.jobs ? options.jobs : std::thread::hardware_concurrency();
  jobs = std::min(jobs, kMaxStudyJobs);
  jobs = std::max(
      1u, std::min<unsigned>(jobs, static_cast<unsigned>(std::max<std::size_t>(1, todo.size()))));
  const long long grid_points = study.gridPoints(), bins = study.envelopeBins();
  std::vector<StudyEnvelope> local(jobs);  // one per worker, merged at the end (exact)
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stopped{false};
  std::mutex progress_mutex;
  long long done = 0;
  const long long total = static_cast<long long>(todo.size());
  auto work = [&](unsigned w) {
    local[w] = StudyEnvelope(grid_points, bins);
    for (;;) {
      if (options.cancel && options.cancel->load(std::memory_order_relaxed)) {
        stopped = true;
        return;
      }
      const std::size_t i = next.fetch_add(1);
      if (i >= todo.size()) return;
      const long long run = todo[i];
      // A cancelled run leaves partial bins in local[w]: the study is then not complete and
      // its envelope is not reported.
      MemberResult r = runStudyMember(study, samples, run, &local[w], options.cancel);
      if (!r.ran()) {
        stopped = true;
        return;
      }
      out.results[static_cast<std::size_t>(run)] = std::move(r);  // own slot: no data race
      std::lock_guard<std::mutex> lock(progress_mutex);
      ++done;
      if (options.progress) options.progress(done, total);
    }
  };
  std::vector<std::thread> threads;
  for (unsigned w = 1; w < jobs; ++w) threads.emplace_back(work, w);
  work(0);
  for (auto& t : threads) t.join();
  out.cancelled = stopped.load();
  // A cancelled study reports no envelope (and returns at once: no merge of partial bins).
  if (!out.cancelled) {
    out.envelope = std::move(local[0]);
    for (std::size_t w = 1; w < local.size(); ++w) out.envelope.merge(local[w]);
  }
  out.runs_done = done;
  return out;
}

long long worstRun(const std::vector<MemberResult>& results) {
  long long worst = -1;
  auto key = [](const MemberResult& r) {
    auto nanLow = [](double v) { return std::isnan(v) ? -1.0 : v; };
    return std::make_tuple(static_cast<int>(r.level), nanLow(r.metrics[8]), nanLow(r.metrics[0]));
  };
  for (const auto& r : results) {
    if (!r.ran()) continue;
    if (worst < 0 || key(r) > key(results[static_cast<std::size_t>(worst)])) worst = r.run;
  }
  return worst;
}

}  // namespace kjosim
