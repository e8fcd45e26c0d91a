// The study's verdict in plain words (studyVerdictWords, study_io.h): how many runs are safe,
// the failing runs grouped by the kind of their first reason (MemberResult::kind, the verdict's
// VerdictReason::what) with their typical time, the phase of the run's reference then (on the
// run's clock: the start-up approach comes first), and what the failing runs share in the
// varied values. Pure functions of the results: the same words for a study and for the merge of
// its shards.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "engine/model/trajectory.h"
#include "engine/run/simulator.h"
#include "engine/study/study_io.h"

namespace kjosim {

namespace {

constexpr double kRadToDeg = 57.29577951308232;
const std::string kApprox = "\xE2\x89\x88";  // ≈
const std::string kMinus = "\xE2\x88\x92";   // − (a minus sign, not a hyphen)

/// What a reason kind means, as the subject and verb of a clause ("the drive reaches ...").
std::string kindWords(const std::string& kind) {
  if (kind == "current_limit") return "the drive reaches its current limit";
  if (kind == "current") return "the motor current goes above its clinical limit";
  if (kind == "error") return "the tracking error goes above its limit";
  if (kind == "chattering") return "the current chatters";
  if (kind == "chattering_burst") return "the current chatters in a burst";
  if (kind == "stop_contact") return "the knee reaches a mechanical stop";
  if (kind == "abort") return "the run is aborted";
  if (kind == "short_run") return "the run ends within start-up";
  if (kind == "emergency_stop") return "the run is stopped";
  if (kind == kCannotRunReason) return "the sampled profile breaks a profile rule and cannot run";
  return "the verdict gives no reason";
}

/// "body mass" from "patient.body_mass_kg", "orthosis coulomb friction" from
/// "orthosis.coulomb_Nm": the key's words up to its unit, after the object's name unless it is
/// the patient.
std::string fieldLabel(const std::string& path) {
  const auto dot = path.rfind('.');
  const std::string group = dot == std::string::npos ? "" : path.substr(0, path.find('.'));
  const std::string key = dot == std::string::npos ? path : path.substr(dot + 1);
  std::vector<std::string> words;
  std::size_t start = 0;
  for (;;) {
    const auto end = key.find('_', start);
    words.push_back(key.substr(start, end == std::string::npos ? std::string::npos : end - start));
    if (end == std::string::npos) break;
    start = end + 1;
  }
  auto isUnit = [](const std::string& w) {
    static const char* const kUnitWords[] = {"kg",  "m",    "s",   "deg",
                                             "rad", "kgm2", "per", "percent"};
    if (std::any_of(w.begin(), w.end(), [](char c) { return c >= 'A' && c <= 'Z'; })) return true;
    return std::find(std::begin(kUnitWords), std::end(kUnitWords), w) != std::end(kUnitWords);
  };
  std::string label = group.empty() || group == "patient" ? "" : group;
  for (char& c : label) c = c == '_' ? ' ' : c;
  for (std::size_t i = 0; i < words.size(); ++i) {
    if (i > 0 && isUnit(words[i])) break;
    label += (label.empty() ? "" : " ") + words[i];
    if (words[i] == "viscous" || words[i] == "coulomb") label += " friction";
  }
  return label;
}

/// "ρ" for "rho", "M̄" for "Mbar", "χ_n" for "chi_n": Greek letter names as letters.
std::string symbolOf(const std::string& key) {
  static const std::map<std::string, std::string> kGreek = {
      {"alpha", "\xCE\xB1"}, {"beta", "\xCE\xB2"},   {"gamma", "\xCE\xB3"}, {"delta", "\xCE\xB4"},
      {"eta", "\xCE\xB7"},   {"lambda", "\xCE\xBB"}, {"mu", "\xCE\xBC"},    {"rho", "\xCF\x81"},
      {"phi", "\xCF\x86"},   {"chi", "\xCF\x87"},    {"psi", "\xCF\x88"},   {"sigma", "\xCF\x83"}};
  std::string head = key, tail;
  if (const auto u = key.find('_'); u != std::string::npos)
    head = key.substr(0, u), tail = key.substr(u);
  std::string bar;
  if (head.size() > 3 && head.compare(head.size() - 3, 3, "bar") == 0) {
    head.resize(head.size() - 3);
    bar = "\xCC\x84";  // combining macron
  }
  const auto g = kGreek.find(head);
  return (g == kGreek.end() ? head : g->second) + bar + tail;
}

std::string fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", std::max(0, decimals), v);
  std::string s = buf;
  if (s == "-0" || s.rfind("-0.", 0) == 0) {
    if (s.find_first_not_of("-0.") == std::string::npos) s = s.substr(1);
  }
  if (!s.empty() && s[0] == '-') s = kMinus + s.substr(1);
  return s;
}

/// Seconds as read off a chart: one decimal below 10 s, whole seconds above.
std::string approxSeconds(double t_s) {
  return fixed(t_s, t_s < 10.0 ? 1 : 0) + " s";
}

/// A display step for a span of values: a power of ten near span / 20.
int decimalsFor(double span) {
  return span > 0.0 ? static_cast<int>(-std::floor(std::log10(span / 20.0))) : 2;
}

/// Nearest-rank lower median.
double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[(v.size() - 1) / 2];
}

/// The reference at run time t: "during the fast flexion", "during the extension", "during the
/// hold at 20°" (knee angle grows with flexion, docs/model.md §8), "during the approach". The
/// times are run times (MemberResult::first_t_s), so the reference is the run's own
/// (makeRunTrajectory): with start = approach the exercise begins at the approach's end.
class Phases {
 public:
  explicit Phases(const Study& st) {
    const Scenario& sc = st.base;
    try {
      // From the rest angle, as the device measures it with ideal sensing: the approach's shape
      // differs by an encoder count at most, which no phase word can tell.
      traj_ = makeRunTrajectory(sc, sc.profile.patient.rest_angle_deg / kRadToDeg);
    } catch (const std::exception&) {
      return;
    }
    exercise_from_s_ = exerciseStart_s(sc.run);
    // The exercise's peak speed over one span, sampled at 5 ms (at most 20 000 samples); the
    // approach is not the exercise and does not set what "fast" means.
    const double span = std::min(traj_->span_s() - exercise_from_s_, sc.run.duration_s);
    const double step = std::max(0.005, span / 20000.0);
    for (double t = 0.0; t <= span; t += step)
      peak_deg_s_ = std::max(
          peak_deg_s_, std::fabs(traj_->sample(exercise_from_s_ + t).velocity_rad_s) * kRadToDeg);
  }
  std::string at(double t_s) const {
    if (!traj_ || peak_deg_s_ <= 0.0) return "";
    if (t_s < exercise_from_s_) return "during the approach";
    const Reference r = traj_->sample(t_s);
    const double v = r.velocity_rad_s * kRadToDeg;
    if (std::fabs(v) < std::max(1.0, 0.05 * peak_deg_s_))
      return "during the hold at " + fixed(r.angle_rad * kRadToDeg, 0) + "\xC2\xB0";
    return std::string("during the ") + (std::fabs(v) >= 0.75 * peak_deg_s_ ? "fast " : "") +
           (v > 0 ? "flexion" : "extension");
  }

 private:
  std::unique_ptr<Trajectory> traj_;
  double exercise_from_s_ = 0.0;
  double peak_deg_s_ = 0.0;
};

/// What the runs of a group share in the varied values, against the OK runs: the variation and
/// side of a threshold that the group's runs all lie beyond with the fewest OK runs beyond it
/// ("all of them with body mass above +12 %"); failing that, the threshold that separates most
/// of them best ("most of them (5 of 6) with ..."). Said only when at most a fifth of the OK runs
/// lie beyond it (else the threshold does not tell them apart). "" when nothing holds.
std::string sharedWords(const Study& st, const StudySamples& samples,
                        const std::vector<const MemberResult*>& bad,
                        const std::vector<const MemberResult*>& good) {
  if (good.empty() || bad.empty() || st.variations.empty()) return "";
  auto value = [&](const MemberResult* r, std::size_t d) {
    return samples.values[static_cast<std::size_t>(r->run % st.members)][d];
  };
  const double n_bad = static_cast<double>(bad.size()), n_good = static_cast<double>(good.size());
  struct Split {
    std::size_t d = 0;
    bool above = true;
    double threshold = 0.0;
    long long k = 0, p = 0;  // group runs and OK runs beyond the threshold
    double score = -1.0;
  };
  Split all, most;
  bool have_all = false;
  for (std::size_t d = 0; d < st.variations.size(); ++d) {
    std::vector<double> vb, vg;
    for (const auto* r : bad) vb.push_back(value(r, d));
    for (const auto* r : good) vg.push_back(value(r, d));
    std::sort(vb.begin(), vb.end());
    for (bool above : {true, false}) {
      auto beyond = [&](double x, double t) { return above ? x >= t : x <= t; };
      auto countGood = [&](double t) {
        return static_cast<long long>(
            std::count_if(vg.begin(), vg.end(), [&](double x) { return beyond(x, t); }));
      };
      const double t_all = above ? vb.front() : vb.back();
      const long long p_all = countGood(t_all);
      if (!have_all || p_all < all.p) {
        all = {d, above, t_all, static_cast<long long>(vb.size()), p_all, 0.0};
        have_all = true;
      }
      for (std::size_t i = 0; i < vb.size(); ++i) {
        const double t = vb[i];
        const auto k = static_cast<long long>(
            std::count_if(vb.begin(), vb.end(), [&](double x) { return beyond(x, t); }));
        const long long p = countGood(t);
        // Only a statement that may be made: not all, at least two thirds, few OK runs beyond.
        if (k == static_cast<long long>(vb.size()) ||
            3 * k < 2 * static_cast<long long>(vb.size()) || static_cast<double>(p) > 0.2 * n_good)
          continue;
        const double score = static_cast<double>(k) / n_bad - static_cast<double>(p) / n_good;
        if (score > most.score + 1e-12) most = {d, above, t, k, p, score};
      }
    }
  }
  const Split* s = nullptr;
  std::string lead;
  if (have_all && static_cast<double>(all.p) <= 0.2 * n_good) {
    s = &all;
    lead = bad.size() == 1 ? "with " : "all of them with ";
  } else if (most.score >= 0.0) {
    s = &most;
    lead =
        "most of them (" + std::to_string(most.k) + " of " + std::to_string(bad.size()) + ") with ";
  }
  if (!s) return "";
  const StudyVariation& v = st.variations[s->d];
  const std::string side = s->above ? " above " : " below ";
  // The shown threshold is rounded away from the runs (down for "above"), so it stays true.
  auto outward = [&](double x, int decimals) {
    const double scale = std::pow(10.0, decimals);
    double r = s->above ? std::floor(x * scale) / scale : std::ceil(x * scale) / scale;
    if (r == x) r += (s->above ? -1.0 : 1.0) / scale;
    return r;
  };
  if (v.relative && v.nominal != 0.0) {
    const double pct = (s->threshold / v.nominal - 1.0) * 100.0;
    const int dec = decimalsFor(2.0 * v.percent);
    const double shown = outward(pct, dec);
    return lead + fieldLabel(v.field) + side + (shown > 0 ? "+" : "") + fixed(shown, dec) + " %";
  }
  const int dec = decimalsFor(v.high - v.low);
  const FieldRef ref = findProfileField(st.base.profile, v.field);
  const std::string unit = ref.spec.unit.empty() ? "" : " " + std::string(ref.spec.unit);
  return lead + fieldLabel(v.field) + side + fixed(outward(s->threshold, dec), dec) + unit;
}

std::string countOf(long long n, long long total) {
  return n == total && total > 1 ? "all " + std::to_string(total) : std::to_string(n);
}

/// How many runs are fully OK, with cautions and not OK, so the words agree with the verdict chip
/// (the worst level): "0 of 200 likely variations of this patient are fully OK, 200 with
/// cautions, none not OK"; "all 10 ... are fully OK" when every run is.
std::string levelCountsWords(const std::vector<const MemberResult*>& runs, const std::string& noun,
                             const std::string& nouns) {
  long long n[3] = {0, 0, 0};
  for (const auto* r : runs) ++n[static_cast<int>(r->level)];
  const auto total = static_cast<long long>(runs.size());
  if (n[0] == total)
    return total == 1 ? "the one " + noun + " is fully OK"
                      : "all " + std::to_string(total) + " " + nouns + " are fully OK";
  auto count = [](long long k) { return k == 0 ? std::string("none") : std::to_string(k); };
  return std::to_string(n[0]) + " of " + std::to_string(total) + " " + (total == 1 ? noun : nouns) +
         (n[0] == 1 ? " is" : " are") + " fully OK, " + count(n[1]) + " with cautions, " +
         count(n[2]) + " not OK";
}

/// The words for one population (the whole study, or one grid point): "194 of 200 <nouns> are
/// fully OK, 6 with cautions, none not OK; in 6 (caution), the current chatters during the fast
/// flexion at t ≈ 3.3 s, all of them with body mass above +12 %".
std::string populationWords(const Study& st, const StudySamples& samples, const Phases& phases,
                            const std::vector<const MemberResult*>& runs, const std::string& noun,
                            const std::string& nouns) {
  std::vector<const MemberResult*> good;
  std::map<std::string, std::vector<const MemberResult*>> by_kind;
  for (const auto* r : runs) {
    if (r->level == VerdictLevel::Ok) {
      good.push_back(r);
    } else {
      by_kind[r->kind].push_back(r);
    }
  }
  const auto total = static_cast<long long>(runs.size());
  std::string s = levelCountsWords(runs, noun, nouns);
  // Largest group first; then the worse level; then by kind (a stable order).
  std::vector<std::pair<std::string, std::vector<const MemberResult*>>> groups(by_kind.begin(),
                                                                               by_kind.end());
  auto notOk = [](const std::vector<const MemberResult*>& g) {
    return std::count_if(g.begin(), g.end(),
                         [](const MemberResult* r) { return r->level == VerdictLevel::NotOk; });
  };
  std::stable_sort(groups.begin(), groups.end(), [&](const auto& a, const auto& b) {
    if (a.second.size() != b.second.size()) return a.second.size() > b.second.size();
    return notOk(a.second) * static_cast<long long>(b.second.size()) >
           notOk(b.second) * static_cast<long long>(a.second.size());
  });
  constexpr std::size_t kShown = 3;
  long long rest = 0;
  for (std::size_t i = 0; i < groups.size(); ++i) {
    const auto& [kind, g] = groups[i];
    const auto n = static_cast<long long>(g.size());
    if (i >= kShown) {
      rest += n;
      continue;
    }
    const long long bad = notOk(g);
    const std::string level =
        bad == n   ? "not OK"
        : bad == 0 ? "caution"
                   : std::to_string(bad) + " not OK, " + std::to_string(n - bad) + " caution";
    s += "; in " + countOf(n, total) + " (" + level + "), " + kindWords(kind);
    if (kind != kCannotRunReason) {
      std::vector<double> times;
      for (const auto* r : g) times.push_back(r->first_t_s);
      const double t = median(times);
      const double lo = *std::min_element(times.begin(), times.end());
      const double hi = *std::max_element(times.begin(), times.end());
      if (hi - lo <= std::max(1.0, 0.2 * t)) {
        const std::string phase = phases.at(t);
        s += (phase.empty() ? "" : " " + phase) + " at t " + kApprox + " " + approxSeconds(t);
      } else {
        s += " at t " + kApprox + " " + approxSeconds(t) + " (median; from " + approxSeconds(lo) +
             " to " + approxSeconds(hi) + ")";
      }
    }
    const std::string shared = sharedWords(st, samples, g, good);
    if (!shared.empty()) s += ", " + shared;
    // The nominal patient failing is worth saying, unless every run of the population fails.
    if (n < total && std::any_of(g.begin(), g.end(),
                                 [&](const MemberResult* r) { return r->run % st.members == 0; }))
      s += n == 1 ? " (the nominal patient)" : ", the nominal patient among them";
  }
  if (rest > 0) s += "; in " + std::to_string(rest) + " more, other reasons";
  return s;
}

std::string capitalised(std::string s) {
  if (!s.empty() && s[0] >= 'a' && s[0] <= 'z') s[0] = static_cast<char>(s[0] - 'a' + 'A');
  return s;
}

}  // namespace

std::string studyVerdictWords(const Study& st, const StudySamples& samples,
                              const std::vector<MemberResult>& results) {
  std::vector<const MemberResult*> ran;
  for (const auto& r : results) {
    if (r.ran()) ran.push_back(&r);
  }
  if (ran.empty()) return "No run was made.";
  const Phases phases(st);
  const bool varied = !st.variations.empty() || st.spasm_seeds;
  const std::string noun = varied ? "likely variation of this patient" : "run";
  const std::string nouns = varied ? "likely variations of this patient" : "runs";
  if (st.grid.empty())
    return capitalised(populationWords(st, samples, phases, ran, noun, nouns)) + ".";

  // A grid: one line per grid point, after a line that says where every run is safe.
  std::vector<std::vector<const MemberResult*>> at(static_cast<std::size_t>(st.gridPoints()));
  for (const auto* r : ran) at[static_cast<std::size_t>(r->run / st.members)].push_back(r);
  auto settingsText = [&](long long g) {
    std::string t;
    for (const auto& kv : gridSettings(st, g)) {
      const auto eq = kv.find('=');
      t += (t.empty() ? "" : ", ") + symbolOf(kv.substr(0, eq)) + " = " + kv.substr(eq + 1);
    }
    return t;
  };
  long long points = 0;
  std::string all_ok;
  long long n_all_ok = 0;
  for (long long g = 0; g < st.gridPoints(); ++g) {
    const auto& rows = at[static_cast<std::size_t>(g)];
    if (rows.empty()) continue;
    ++points;
    if (std::all_of(rows.begin(), rows.end(),
                    [](const MemberResult* r) { return r->level == VerdictLevel::Ok; })) {
      all_ok += (all_ok.empty() ? "" : "; ") + settingsText(g);
      ++n_all_ok;
    }
  }
  // "8 of 10 runs (2 grid points × 5 likely variations of this patient) are fully OK, ...".
  const std::string runs_of = "runs (" + std::to_string(points) + " grid points \xC3\x97 " +
                              std::to_string(st.members) + " " + (st.members == 1 ? noun : nouns) +
                              ")";
  std::string s = capitalised(levelCountsWords(ran, "run", runs_of)) + "; ";
  s += n_all_ok == 0 ? std::string("no grid point has every one fully OK.")
                     : "every one is fully OK at " + std::to_string(n_all_ok) + " grid point" +
                           (n_all_ok == 1 ? "" : "s") + ": " + all_ok + ".";
  for (long long g = 0; g < st.gridPoints(); ++g) {
    const auto& rows = at[static_cast<std::size_t>(g)];
    if (rows.empty()) continue;
    s += "\n" + settingsText(g) + ": " +
         populationWords(st, samples, phases, rows, "variation", "variations") + ".";
  }
  return s;
}

std::string studyVerdictWords(const Study& st, const std::vector<MemberResult>& results) {
  return studyVerdictWords(st, sampleStudy(st), results);
}

}  // namespace kjosim
