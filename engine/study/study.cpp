// Study basics (study.h): the study's sizes, the profile and controller fields that a variation
// and a grid axis name (looked up in the field index), and the scenario of one run (member x grid
// point).
#include "engine/study/study.h"

#include <algorithm>

namespace kjosim {

namespace {

/// A number or an optional number: what a variation may vary (a whole number, the spasm seed,
/// is not; see spasm_seeds).
bool isVariable(const FieldEntry& e) {
  return e.kind == FieldKind::Number || e.kind == FieldKind::OptionalNumber;
}

/// The variable profile field at a dotted path, or null.
const FieldEntry* profileEntry(const std::string& path) {
  const FieldEntry* e = FieldIndex<Profile>::get().find(path);
  return e && isVariable(*e) ? e : nullptr;
}

/// The number or choice controller field a grid axis names (a key, or a dotted path), or null.
const FieldEntry* controllerEntry(const std::string& name) {
  return FieldIndex<ControllerParams>::get()
      .match(name,
             [](const FieldEntry& e) {
               return e.kind == FieldKind::Number || e.kind == FieldKind::Choice;
             })
      .entry;
}

}  // namespace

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
  FieldRef ref;
  const FieldEntry* e = profileEntry(path);
  if (!e) return ref;
  const std::optional<double> value = FieldIndex<Profile>::get().number(profile, *e);
  ref.found = true;
  ref.optional = e->kind == FieldKind::OptionalNumber;
  ref.has_value = value.has_value();
  ref.value = value.value_or(0.0);
  ref.spec = e->number;
  return ref;
}

bool setProfileField(Profile& profile, const std::string& path, double value) {
  const FieldEntry* e = profileEntry(path);
  return e && FieldIndex<Profile>::get().setNumber(profile, *e, value).empty();
}

std::vector<std::string> profileFieldPaths() {
  std::vector<std::string> paths;
  for (const FieldEntry& e : FieldIndex<Profile>::get().entries()) {
    if (isVariable(e)) paths.push_back(e.path);
  }
  return paths;
}

ControllerFieldRef findControllerField(const std::string& key) {
  ControllerFieldRef ref;
  const FieldEntry* e = controllerEntry(key);
  if (!e) return ref;
  ref.found = true;
  ref.choice = e->kind == FieldKind::Choice;
  ref.spec = e->number;
  ref.options.assign(e->options.begin(), e->options.end());
  return ref;
}

bool setControllerChoice(ControllerParams& params, const std::string& key,
                         const std::string& token) {
  const FieldIndex<ControllerParams>& index = FieldIndex<ControllerParams>::get();
  const FieldEntry* e = controllerEntry(key);
  return e && e->kind == FieldKind::Choice && index.setText(params, *e, token).empty();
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

}  // namespace kjosim
