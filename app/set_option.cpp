#include "set_option.h"

#include <map>
#include <optional>
#include <vector>

#include "cli_common.h"
#include "engine/control/scenario_fields.h"
#include "engine/run/suggestions.h"

namespace kjosim::cli {

namespace {

constexpr std::string_view kControllerPrefix = "controller.";
constexpr std::size_t kLineWidth = 100;

bool settable(const FieldEntry& e) {
  return e.settable();
}

}  // namespace

std::vector<std::string> settableNameLines() {
  // Groups in field order: the controller first, then each object of the profile.
  std::vector<std::pair<std::string, std::vector<std::string>>> groups;
  auto add = [&](const std::string& group, std::string_view key) {
    if (groups.empty() || groups.back().first != group) groups.push_back({group, {}});
    groups.back().second.emplace_back(key);
  };
  for (const FieldEntry& e : FieldIndex<ControllerParams>::get().entries()) {
    if (e.settable()) add(std::string(kControllerPrefix), e.path);
  }
  for (const FieldEntry& e : FieldIndex<Profile>::get().entries()) {
    if (!e.settable()) continue;
    const std::size_t dot = e.path.rfind('.');
    add(dot == std::string::npos ? std::string() : e.path.substr(0, dot + 1), e.key);
  }
  std::size_t width = 0;
  for (const auto& g : groups) width = std::max(width, g.first.size());
  std::vector<std::string> out;
  for (const auto& [group, keys] : groups) {
    std::string line = "  " + group + std::string(width - group.size(), ' ');
    const std::size_t indent = line.size();
    for (const std::string& k : keys) {
      if (line.size() > indent && line.size() + 1 + k.size() > kLineWidth) {
        out.push_back(line);
        line = std::string(indent, ' ');
      }
      line += " " + k;
    }
    out.push_back(line);
  }
  out.emplace_back("  and i_max for drive.i_max_A");
  return out;
}

std::string setOptionHelp() {
  return "NAME=VALUE: a number of the controller (controller.k, or k) or of the profile "
         "(orthosis.coulomb_Nm, sensing.angle_noise_deg, i_max); a key alone names the one field "
         "that has it. Any field by its path from the scenario's root too "
         "(trajectory.frequency_Hz, "
         "controller.switching=tanh, protocol.blocks[0].speed_first_percent, a table as JSON "
         "rows): "
         "what verdict_suggestions write. An unknown name lists them all.";
}

void applySetOption(const std::string& argument, Scenario& sc, Problems& problems) {
  const auto eq = argument.find('=');
  const std::string name = argument.substr(0, eq);
  if (eq == std::string::npos || name.empty()) {
    problems.push_back({"", "--set " + argument, "must be NAME=VALUE"});
    return;
  }
  const std::vector<ScenarioField> targets = resolveScenarioField(name, {settable, settable});
  if (targets.empty()) {
    // Any field by its path from the scenario's root ("trajectory.frequency_Hz",
    // "controller.switching", "protocol.blocks[1].speed_first_percent"): the edits of a verdict
    // suggestion (engine/run/suggestions.h) are written so.
    const std::string why = setScenarioField(sc, name, argument.substr(eq + 1));
    if (why.empty()) return;
    if (why != "unknown field") {
      problems.push_back({"", "--set " + name, why});
      return;
    }
    // One line a problem: a message never carries a line break (Problem::str escapes it).
    problems.push_back({"", "--set " + name,
                        "unknown parameter. NAME is a path below, or its last part where no "
                        "other field has it:"});
    for (std::string& line : settableNameLines()) problems.push_back({"", "", std::move(line)});
    return;
  }
  if (targets.size() > 1) {
    problems.push_back({"", "--set " + name, ambiguousFieldMessage(targets)});
    return;
  }
  const std::string text = argument.substr(eq + 1);
  const std::optional<double> number = parseWholeNumber(text);
  if (!number) {
    problems.push_back({"", "--set " + name, "value must be a number (got \"" + text + "\")"});
    return;
  }
  const ScenarioField& t = targets.front();
  const std::string err =
      t.controller ? FieldIndex<ControllerParams>::get().setNumber(sc.controller, *t.entry, *number)
                   : FieldIndex<Profile>::get().setNumber(sc.profile, *t.entry, *number);
  if (!err.empty()) problems.push_back({"", "--set " + name, err});
}

}  // namespace kjosim::cli
