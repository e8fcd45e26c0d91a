#include "engine/control/controller_changes.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <utility>

#include "engine/control/control_law.h"
#include "engine/control/scenario_fields.h"
#include "engine/schema/schema.h"

namespace kjosim {

namespace {
const FieldIndex<ControllerParams>& controllerFields() {
  return FieldIndex<ControllerParams>::get();
}

/// A number that may change between two control steps (FieldTraits::live).
bool isLiveNumber(const FieldEntry& e) {
  return e.kind == FieldKind::Number && e.traits.live;
}
bool isLiveChoice(const FieldEntry& e) {
  return e.kind == FieldKind::Choice && e.traits.live;
}

/// What a change may name: a number or a choice of the controller (a field that is not live is
/// found, to be told why it waits), and the drive's current limit.
bool changeableController(const FieldEntry& e) {
  return e.kind == FieldKind::Number || e.kind == FieldKind::Choice;
}
bool changeableProfile(const FieldEntry& e) {
  return e.path == kCurrentLimitPath;
}

std::vector<ScenarioField> resolveChangeName(const std::string& name) {
  return resolveScenarioField(name, {changeableController, changeableProfile});
}

std::string knownList() {
  std::string list;
  for (const auto& n : controllerChangeNames()) list += (list.empty() ? "" : " ") + n;
  return list;
}
}  // namespace

std::string canonicalChangeName(const std::string& name) {
  const std::vector<ScenarioField> found = resolveChangeName(name);
  if (found.size() != 1) return name;
  return found.front().controller ? found.front().entry->path : std::string(kCurrentLimitName);
}

std::string ControllerChange::valueText() const {
  return canonicalChangeName(name) == "switching" ? token : formatNumber(value);
}

std::string controllerChangeCountProblem(std::size_t count) {
  if (count <= kMaxControllerChanges) return {};
  return std::to_string(count) + " changes; a session holds at most " +
         std::to_string(kMaxControllerChanges);
}

const std::vector<std::string>& controllerChangeNames() {
  // The laws' gains (as --set lists them), the drive's limit, the other live numbers, the token.
  static const std::vector<std::string> names = [] {
    const std::vector<std::string>& gains = controllerGainNames();
    auto isGain = [&](const std::string& n) {
      return std::find(gains.begin(), gains.end(), n) != gains.end();
    };
    std::vector<std::string> n;
    for (const FieldEntry& e : controllerFields().entries()) {
      if (isLiveNumber(e) && isGain(e.path)) n.push_back(e.path);
    }
    n.emplace_back("i_max");
    for (const FieldEntry& e : controllerFields().entries()) {
      if (isLiveNumber(e) && !isGain(e.path)) n.push_back(e.path);
    }
    for (const FieldEntry& e : controllerFields().entries()) {
      if (isLiveChoice(e)) n.push_back(e.path);
    }
    return n;
  }();
  return names;
}

std::string applyControllerChange(const ControllerChange& c, ControllerParams& params,
                                  Profile& profile) {
  const std::vector<ScenarioField> targets = resolveChangeName(c.name);
  const ScenarioField* target = targets.size() == 1 ? &targets.front() : nullptr;
  const FieldEntry* field = target && target->controller ? target->entry : nullptr;
  if (field && field->kind == FieldKind::Number && !field->traits.live)
    return betweenRunsMessage(*field);
  if (field && isLiveChoice(*field)) {
    const std::string err = controllerFields().setText(params, *field, c.token);
    return err.empty() ? err : c.name + " " + err;
  }
  if (!std::isfinite(c.value)) return c.name + " must be a finite number";
  if (target && !target->controller) {
    const std::string err = FieldIndex<Profile>::get().setNumber(profile, *target->entry, c.value);
    return err.empty() ? err : c.name + " " + err;
  }
  if (targets.size() > 1) return c.name + " " + ambiguousFieldMessage(targets);
  if (!field || !isLiveNumber(*field))
    return "unknown parameter \"" + c.name + "\" (known: " + knownList() + ")";
  const std::string err = controllerFields().setNumber(params, *field, c.value);
  return err.empty() ? err : c.name + " " + err;
}

std::vector<ControllerChange> diffControllerParams(const ControllerParams& from,
                                                   const ControllerParams& to, double t_s) {
  // The live numbers in field order, then the live choices (the order files and the GUI keep).
  std::vector<ControllerChange> out;
  const FieldIndex<ControllerParams>& index = controllerFields();
  for (const FieldEntry& e : index.entries()) {
    if (isLiveNumber(e) && !index.same(from, to, e))
      out.push_back({t_s, e.path, *index.number(to, e), {}});
  }
  for (const FieldEntry& e : index.entries()) {
    if (isLiveChoice(e) && !index.same(from, to, e))
      out.push_back({t_s, e.path, 0.0, index.text(to, e)});
  }
  return out;
}

bool sameControllerSettings(const ControllerParams& a, const ControllerParams& b) {
  return differingFields(a, b).empty();
}

FieldProblems checkControllerChanges(const std::vector<ControllerChange>& changes,
                                     const ControllerParams& initial, const Profile& profile,
                                     double duration_s, bool continuous) {
  FieldProblems out;
  if (std::string too_many = controllerChangeCountProblem(changes.size()); !too_many.empty()) {
    out.push_back({"controller_changes", std::move(too_many), ""});
    return out;  // each change costs a check; refused whole, no need to look at them
  }
  ControllerParams params = initial;
  Profile prof = profile;
  std::set<std::string> names_at_t;
  for (std::size_t i = 0; i < changes.size(); ++i) {
    const ControllerChange& c = changes[i];
    const std::string where = "controller_changes[" + std::to_string(i) + "]";
    if (!checkRunTime(out, where, c.t_s, duration_s, continuous)) continue;
    if (i > 0) {
      const double before = changes[i - 1].t_s;
      if (c.t_s < before) {
        out.push_back({where, "t_s must not decrease",
                       formatNumber(c.t_s) + " s after " + formatNumber(before) + " s"});
        continue;
      }
      if (c.t_s > before) names_at_t.clear();
    }
    if (!names_at_t.insert(canonicalChangeName(c.name)).second) {
      out.push_back({where, c.name + " is changed twice at t = " + formatNumber(c.t_s) + " s", ""});
      continue;
    }
    if (const std::string err = applyControllerChange(c, params, prof); !err.empty())
      out.push_back({where, err, ""});
  }
  return out;
}

}  // namespace kjosim
