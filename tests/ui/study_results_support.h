// Small real studies for the study results view tests (tests/ui/study_results_*_test.cpp):
// built in code from the default scenario, run with the engine's runStudy (2 workers).
#pragma once

#include <string>
#include <vector>

#include "engine/study/study.h"
#include "ui_test_support.h"

namespace kjosim::ui::test {

inline StudyVariation percentVariation(const Profile& profile, const std::string& field,
                                       double percent) {
  StudyVariation v;
  v.field = field;
  v.relative = true;
  v.percent = percent;
  v.nominal = findProfileField(profile, field).value;
  v.low = v.nominal * (1.0 - percent / 100.0);
  v.high = v.nominal * (1.0 + percent / 100.0);
  return v;
}

/// The paper's exercise over `seconds` s at 1 ms, `members` members:
/// orthosis Coulomb friction +-1 % (first: nearly no effect) and body mass +-40 % (second: it
/// scales the gravity torque and inertia the controller must cover, so it dominates).
inline Study smallStudy(long long members, double seconds) {
  Study st;
  st.name = "Test rehearsal";
  st.base = defaultScenario();
  st.base.run.duration_s = seconds;
  // Start on the reference and judge the current strictly (11 % of i_max after 1 s): heavier
  // patients need more current, so the population mixes OK (3), caution (13) and not OK (4).
  st.base.run.theta0_deg = 45.0;
  st.base.profile.clinical.startup_s = 1.0;
  st.base.profile.clinical.max_current_percent = 11.0;
  st.members = members;
  st.seed = 7;
  st.variations.push_back(percentVariation(st.base.profile, "orthosis.coulomb_Nm", 1.0));
  st.variations.push_back(percentVariation(st.base.profile, "patient.body_mass_kg", 40.0));
  st.envelope_bin_s = 0.05;
  return st;
}

inline StudyGridAxis gridAxis(const std::string& name, std::vector<double> values) {
  StudyGridAxis a;
  a.name = name;
  a.values = std::move(values);
  return a;
}

inline StudyGridAxis choiceAxis(const std::string& name, std::vector<std::string> tokens) {
  StudyGridAxis a;
  a.name = name;
  a.choice = true;
  a.tokens = std::move(tokens);
  return a;
}

struct RanStudy {
  Study study;
  StudySamples samples;
  StudyRunResult result;
};

inline RanStudy runSmallStudy(Study st) {
  RanStudy r;
  r.samples = sampleStudy(st);
  StudyRunOptions options;
  options.jobs = 2;
  r.result = runStudy(st, options);
  r.study = std::move(st);
  return r;
}

}  // namespace kjosim::ui::test
