// The tuner's candidate checks (tuner.h): the stages a candidate is run in (nominal, robust
// plants, preset members), fail fast; the long session and its switching fallbacks; and the
// constraints of the kept set.
#include <algorithm>
#include <cmath>

#include "engine/control/control_law.h"
#include "engine/schema/phrase.h"
#include "engine/study/study.h"
#include "engine/study/study_presets.h"
#include "engine/tune/tune_words.h"
#include "engine/tune/tuner.h"

namespace kjosim::tune_detail {

namespace {

constexpr double kStagePenalty = 100;  // per stage not passed (cost of a failing candidate)
constexpr double kMaxRmsCost_deg = 90.0;
constexpr int kMaxSearchFallbackTries = 12;  // during the search (a bound on its cost)
constexpr double kLongFailPenalty = 50;      // cost added to a set that fails the long session

std::string switchingName(SwitchingFunction f) {
  return std::string(kSwitchingNames[static_cast<std::size_t>(f)]);
}

}  // namespace

void Tuner::buildStages() {
  Stage nominal{"nominal", {base_}, {"nominal"}};
  stages_.push_back(nominal);
  Stage robust{"robust", {}, {}};
  if (opt_.dt_factor > 0.0 && opt_.dt_factor != 1.0) {
    Scenario sc = base_;
    sc.run.dt_s *= opt_.dt_factor;
    if (checkScenario(sc).empty()) {
      robust.scenarios.push_back(sc);
      robust.labels.push_back(fillTemplate(tune_words::kControlPeriod, {fmt(opt_.dt_factor)}));
    }
  }
  const double m = opt_.mass_percent / 100.0, f = opt_.friction_percent / 100.0;
  const std::pair<double, double> corners[] = {{1 - m, 1}, {1 + m, 1}, {1, 1 - f}, {1, 1 + f}};
  const char* names[] = {tune_words::kMassMinus, tune_words::kMassPlus, tune_words::kFrictionMinus,
                         tune_words::kFrictionPlus};
  for (std::size_t i = 0; i < 4; ++i) {
    if ((i < 2 && m <= 0.0) || (i >= 2 && f <= 0.0)) continue;
    robust.scenarios.push_back(scaledPlantScenario(base_, corners[i].first, corners[i].second));
    robust.labels.push_back(
        fillTemplate(names[i], {fmt(i < 2 ? opt_.mass_percent : opt_.friction_percent)}));
  }
  if (!robust.scenarios.empty()) stages_.push_back(robust);
  if (opt_.variations != "none" && opt_.variation_members > 0) {
    const StudyPreset* preset = findStudyPreset(opt_.variations);
    StudyRequest req;
    req.base = base_;
    req.variations = presetVariations(*preset, base_.profile);
    req.members = opt_.variation_members + 1;
    req.seed = opt_.seed;
    req.name = "Tuning variations";
    const PreparedStudy prepared = prepareStudy(req);
    for (const auto& v : prepared.used) res_.variation_fields.push_back(v.field);
    if (prepared.study && !prepared.used.empty()) {
      const StudySamples samples = sampleStudy(*prepared.study);
      Stage var{"variations", {}, {}};
      for (long long r = 1; r < prepared.study->members; ++r) {
        var.scenarios.push_back(memberScenario(*prepared.study, samples, r));
        var.labels.push_back(fillTemplate(tune_words::kMember, {std::to_string(r)}));
      }
      stages_.push_back(var);
    }
  }
  if (opt_.long_session_s > 0.0 && base_.protocol) {
    // A protocol runs as planned: the whole session is its own long check.
    res_.switching_note = tune_words::kNoLongProtocol;
  } else if (opt_.long_session_s > 0.0) {
    Scenario sc = base_;
    sc.run.duration_s = std::max(sc.run.duration_s, opt_.long_session_s);
    sc.run.continuous = false;
    const FieldProblems problems = checkScenario(sc);
    if (problems.empty()) {
      long_scenario_ = sc;
    } else {
      res_.switching_note = fillTemplate(tune_words::kNoLongCannotRun,
                                         {fmt(opt_.long_session_s) + " s", problems.front().str()});
    }
  }
}

void Tuner::evaluateShort(Evaluation& ev) {
  const int n_stages = static_cast<int>(stages_.size());
  ev.pass = false;
  ev.with_margin = true;
  for (int s = 0; s < n_stages; ++s) {
    const std::vector<TuneRunFigures> figs =
        runStage(stages_[static_cast<std::size_t>(s)], ev.params);
    if (cancelled(opt_.cancel)) {
      ev.failed_stage = s;
      ev.cost = std::numeric_limits<double>::infinity();
      return;
    }
    bool pass = true, margin = true;
    double violation = 0.0;
    for (const auto& f : figs) {
      const Judgement j = judge(f, limits_, opt_.margin);
      if (s == 0) ev.worst_rms_deg = 0.0;
      ev.worst_rms_deg = std::max(ev.worst_rms_deg, f.rms_error_deg);
      pass = pass && j.pass;
      margin = margin && j.with_margin;
      violation += j.violation;
    }
    if (!pass) {
      ev.broken.clear();
      for (const auto& f : figs) addBrokenChecks(f, limits_, ev.broken);
    }
    if (s == 0) {
      ev.nominal = figs.front();
      ev.rms_deg = figs.front().rms_error_deg;
      if (!figs.front().ran || figs.front().aborted || !std::isfinite(ev.rms_deg)) {
        if (ev.broken.empty()) ev.broken = {"aborted runs"};  // a NaN error aborts it too
        ev.failed_stage = 0;
        ev.with_margin = false;
        ev.cost = kAbortCost;
        return;
      }
    }
    const double rms = std::min(ev.rms_deg, kMaxRmsCost_deg);
    if (!pass) {
      ev.failed_stage = s;
      ev.with_margin = false;
      // Graded beyond 50 too (log), for the same reason as violationOf().
      const double graded = violation <= 50.0 ? violation : 50.0 + std::log(violation / 50.0);
      ev.cost = rms + kStagePenalty * (n_stages - s) + graded;
      return;
    }
    ev.with_margin = ev.with_margin && margin;
  }
  ev.failed_stage = -1;
  ev.pass = true;
  ev.cost = ev.rms_deg;
}

void Tuner::checkLong(Evaluation& ev, bool need_target, int* tries_left) {
  if (!longEnabled() || ev.long_check != LongCheck::NotRun || !ev.pass) return;
  const std::string saved_stage = stage_name_;
  stage_name_ = "long session";
  postProgress();
  ev.long_figures = runLong(ev.params);
  const std::string len = fmt(long_scenario_->run.duration_s) + " s";
  // A law without a switching function (PD) has nothing to switch.
  const bool switches = controlLaw(ev.params.type).uses("switching");
  using namespace tune_words;
  if (cancelled(opt_.cancel)) {
    stage_name_ = saved_stage;
    return;
  }
  if (longHolds(ev.long_figures)) {
    ev.long_check = LongCheck::Holds;
    const std::string chattering = fmt(ev.long_figures.chattering_A_per_s) + " A/s";
    ev.switching_note =
        switches ? fillTemplate(kHoldsWith, {len, switchingName(ev.params.switching), chattering})
                 : fillTemplate(kHolds, {len, chattering});
    stage_name_ = saved_stage;
    return;
  }
  const TuneRunFigures failed = ev.long_figures;
  const std::string gives = failed.aborted
                                ? std::string(kAnAbortedRun)
                                : fillTemplate(kGives, {fmt(failed.chattering_A_per_s) + " A/s",
                                                        fmt(failed.peak_current_A) + " A",
                                                        std::string(verdictWords(failed.verdict))});
  const std::string why =
      switches ? fillTemplate(kOverSessionWith, {len, switchingName(ev.params.switching), gives})
               : fillTemplate(kOverSessionSet, {len, gives});
  // The paper's pseudo-sign tends to sign as chi(t) -> 0: a boundary layer that does not decay
  // may hold where it chatters.
  const bool decaying = switches && (ev.params.switching == SwitchingFunction::PseudoSign ||
                                     ev.params.switching == SwitchingFunction::Sign);
  stage_name_ = "switching";
  for (const auto& [fn, phi] : kFallbacks) {
    if (!decaying || *tries_left <= 0 || cancelled(opt_.cancel)) break;
    --*tries_left;
    Evaluation alt = ev;
    alt.params.switching = fn;
    alt.params.phi = phi;
    alt.long_figures = runLong(alt.params);
    if (!longHolds(alt.long_figures)) continue;
    evaluateShort(alt);
    if (!alt.pass || (need_target && !meetsTarget(alt))) continue;
    alt.long_check = LongCheck::Holds;
    alt.switching_note =
        fillTemplate(kSwitched, {why, switchingName(fn), fmt(phi) + " rad/s",
                                 fmt(alt.long_figures.chattering_A_per_s) + " A/s"});
    ev = alt;
    stage_name_ = saved_stage;
    return;
  }
  stage_name_ = saved_stage;
  ev.long_figures = failed;
  ev.long_check = LongCheck::Fails;
  ev.switching_note = fillTemplate(decaying ? kFailsNoLayer : kFails, {why});
  ev.cost = ev.rms_deg + kLongFailPenalty;
}

Evaluation Tuner::evaluate(const std::vector<double>& values) {
  Evaluation ev;
  ev.values = values;
  ev.params = paramsOf(values);
  evaluateShort(ev);
  if (meetsTarget(ev) && !cancelled(opt_.cancel)) {
    int tries = kMaxSearchFallbackTries - fallback_tries_;
    const int before = tries;
    checkLong(ev, true, &tries);
    fallback_tries_ += before - tries;
  }
  if (!cancelled(opt_.cancel)) {
    ++res_.evaluated;
    if (!ev.pass && ev.failed_stage >= 0) {
      for (const std::string& check : ev.broken)
        ++failures_[{check, stages_[static_cast<std::size_t>(ev.failed_stage)].name}];
    } else if (ev.long_check == LongCheck::Fails) {
      ++failures_[{"long session", "long session"}];
    }
  }
  return ev;
}

std::vector<TuneConstraint> Tuner::constraintsOf(const std::string& stage,
                                                 const std::vector<std::string>& labels,
                                                 const std::vector<TuneRunFigures>& figs) const {
  // Per stage: the worst run of each limit (the run named in the constraint's name).
  std::vector<TuneConstraint> out;
  if (figs.empty()) return out;
  auto worst = [&](auto get) {
    std::size_t w = 0;
    for (std::size_t i = 1; i < figs.size(); ++i)
      if (get(figs[i]) > get(figs[w])) w = i;
    return w;
  };
  auto add = [&](const std::string& what, double value, double limit, const std::string& unit,
                 std::size_t run) {
    TuneConstraint c;
    c.stage = stage;
    c.name = figs.size() > 1
                 ? fillTemplate(tune_words::kConstraintWorst, {stage, what, labels[run]})
                 : fillTemplate(tune_words::kConstraint, {stage, what});
    c.value = value;
    c.limit = limit;
    c.margin = limit != 0.0 ? (limit - value) / limit : (value <= 0.0 ? 0.0 : -value);
    c.ok = value <= limit;
    c.unit = unit;
    out.push_back(c);
  };
  std::size_t aborted = 0, first_aborted = 0;
  for (std::size_t i = 0; i < figs.size(); ++i) {
    if (figs[i].aborted || !figs[i].ran) {
      if (aborted++ == 0) first_aborted = i;
    }
  }
  add("aborted runs", static_cast<double>(aborted), 0.0, "runs", first_aborted);
  std::size_t w = worst([](const TuneRunFigures& f) { return f.max_error_deg; });
  add("max error after start-up", figs[w].max_error_deg, limits_.max_error_deg, "deg", w);
  w = worst([](const TuneRunFigures& f) { return f.peak_current_A; });
  add(fillTemplate(tune_words::kPeakCurrentAfter, {fmt(opt_.current_after_s) + " s"}),
      figs[w].peak_current_A, limits_.max_current_A, "A", w);
  w = worst([](const TuneRunFigures& f) { return f.chattering_A_per_s; });
  add("chattering after start-up", figs[w].chattering_A_per_s, limits_.max_chattering_A_per_s,
      "A/s", w);
  w = worst([](const TuneRunFigures& f) { return static_cast<double>(f.verdict); });
  add("verdict", static_cast<double>(figs[w].verdict), 0.0, "level", w);
  return out;
}

std::vector<TuneConstraint> Tuner::fullCheck(const ControllerParams& p, bool* passes) {
  std::vector<TuneConstraint> all;
  for (const Stage& st : stages_) {
    const auto figs = runStage(st, p);
    auto c = constraintsOf(st.name, st.labels, figs);
    all.insert(all.end(), c.begin(), c.end());
  }
  *passes = std::all_of(all.begin(), all.end(), [](const TuneConstraint& c) { return c.ok; });
  return all;
}

}  // namespace kjosim::tune_detail
