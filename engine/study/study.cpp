// Study basics (study.h): the study's sizes, the dotted paths into visitFields() that a
// variation and a grid axis name, and the scenario of one run (member x grid point).
#include "engine/study/study.h"

#include <algorithm>

namespace kjosim {

namespace {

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
