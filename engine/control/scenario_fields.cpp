#include "engine/control/scenario_fields.h"

namespace kjosim {

namespace {
constexpr std::string_view kControllerPrefix = "controller.";

ScenarioField controllerField(const FieldEntry* e) {
  return {true, e, std::string(kControllerPrefix) + e->path};
}
ScenarioField profileField(const FieldEntry* e) {
  return {false, e, e->path};
}
}  // namespace

std::vector<ScenarioField> resolveScenarioField(const std::string& name,
                                                const ScenarioFieldFilter& filter) {
  const auto& controller = FieldIndex<ControllerParams>::get();
  const auto& profile = FieldIndex<Profile>::get();
  auto takes = [](bool (*accept)(const FieldEntry&), const FieldEntry* e) {
    return e && accept && accept(*e);
  };
  if (name == kCurrentLimitName) {
    const FieldEntry* e = profile.find(kCurrentLimitPath);
    if (takes(filter.profile, e)) return {profileField(e)};
    return {};
  }
  if (name.rfind(kControllerPrefix, 0) == 0) {
    const FieldEntry* e = controller.find(name.substr(kControllerPrefix.size()));
    if (takes(filter.controller, e)) return {controllerField(e)};
    return {};
  }
  if (const FieldEntry* e = profile.find(name); takes(filter.profile, e)) return {profileField(e)};
  // A bare key: the one field of either object that has it.
  std::vector<ScenarioField> out;
  if (filter.controller) {
    const FieldMatch c = controller.match(name, filter.controller);
    if (c.entry && c.entry->key == name) out.push_back(controllerField(c.entry));
    for (const FieldEntry* e : c.candidates) out.push_back(controllerField(e));
  }
  if (filter.profile) {
    const FieldMatch p = profile.match(name, filter.profile);
    if (p.entry && p.entry->key == name) out.push_back(profileField(p.entry));
    for (const FieldEntry* e : p.candidates) out.push_back(profileField(e));
  }
  return out;
}

std::string ambiguousFieldMessage(const std::vector<ScenarioField>& candidates) {
  std::string list;
  for (const ScenarioField& f : candidates) list += (list.empty() ? "" : " or ") + f.name;
  return "is ambiguous: name " + list;
}

}  // namespace kjosim
