// Test helpers that walk an object's fields through its visitFields() (the same description the
// reader and writer use), so a round-trip test compares every field by name and value and a
// field added later is covered without editing the test.
//  - collectFields(obj): every field as ("dotted.key", exact text of the value), in order.
//  - perturbFields(obj, skip): every number, optional number, whole number, flag, text and
//    choice moved to another value within its rule (tables and skipped keys are left alone).
// Header-only, no state; used by the engine tests and the fuzz targets.
#pragma once

#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "engine/schema/schema.h"

namespace kjosim::test {

using FieldList = std::vector<std::pair<std::string, std::string>>;

class FieldCollector final : public FieldVisitor {
 public:
  FieldList fields;
  void number(const NumberSpec& s, double& v) override { put(s.key, exact(v)); }
  void optionalNumber(const NumberSpec& s, std::optional<double>& v) override {
    put(s.key, v ? exact(*v) : std::string("(absent)"));
  }
  void integer(const IntegerSpec& s, long long& v) override { put(s.key, std::to_string(v)); }
  void flag(const FlagSpec& s, bool& v) override { put(s.key, v ? "true" : "false"); }
  void text(const TextSpec& s, std::string& v) override { put(s.key, "\"" + v + "\""); }
  void choice(const ChoiceSpec& s, std::string& token) override { put(s.key, token); }
  void table(const TableSpec& s, std::vector<std::vector<double>>& rows) override {
    std::string out = "[";
    for (const auto& r : rows) {
      out += "[";
      for (double x : r) out += exact(x) + " ";
      out += "]";
    }
    put(s.key, out + "]");
  }
  void require(std::initializer_list<std::string_view>) override {}
  bool beginObject(std::string_view key, std::string_view) override {
    path_.emplace_back(key);
    return true;
  }
  void endObject() override { path_.pop_back(); }

  static std::string exact(double v) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
  }

 private:
  void put(std::string_view key, std::string value) {
    std::string name;
    for (const auto& p : path_) name += p + ".";
    fields.emplace_back(name + std::string(key), std::move(value));
  }
  std::vector<std::string> path_;
};

template <class T>
FieldList collectFields(T object) {
  FieldCollector c;
  visitFields(c, object);
  return c.fields;
}

/// Moves every visited value to another valid one. Numbers go to 1.1x (0.9x if that leaves
/// the range; a 0 goes 1 % into the range); absent optionals get the value at 30 % of the range.
class FieldPerturber final : public FieldVisitor {
 public:
  explicit FieldPerturber(std::vector<std::string> skip) : skip_(std::move(skip)) {}
  void number(const NumberSpec& s, double& v) override {
    if (skipped(s.key)) return;
    v = moved(s, v);
  }
  void optionalNumber(const NumberSpec& s, std::optional<double>& v) override {
    if (skipped(s.key)) return;
    v = v ? moved(s, *v) : s.min + 0.3 * (s.max - s.min);
  }
  void integer(const IntegerSpec& s, long long& v) override {
    if (skipped(s.key)) return;
    v = v + 1 <= s.max ? v + 1 : v - 1;
  }
  void flag(const FlagSpec& s, bool& v) override {
    if (!skipped(s.key)) v = !v;
  }
  void text(const TextSpec& s, std::string& v) override {
    if (!skipped(s.key)) v = v.empty() ? "changed" : v + " (changed)";
  }
  void choice(const ChoiceSpec& s, std::string& token) override {
    if (skipped(s.key)) return;
    for (std::size_t i = 0; i < s.options.size(); ++i) {
      if (s.options[i] == token) {
        token = std::string(s.options[(i + 1) % s.options.size()]);
        return;
      }
    }
  }
  void table(const TableSpec&, std::vector<std::vector<double>>&) override {}
  void require(std::initializer_list<std::string_view>) override {}
  bool beginObject(std::string_view key, std::string_view) override {
    path_.emplace_back(key);
    return true;
  }
  void endObject() override { path_.pop_back(); }

 private:
  bool skipped(std::string_view key) const {
    std::string name;
    for (const auto& p : path_) name += p + ".";
    name += std::string(key);
    for (const auto& s : skip_) {
      if (s == name) return true;
    }
    return false;
  }
  static bool inRange(const NumberSpec& s, double x) {
    return (s.min_open ? x > s.min : x >= s.min) && (s.max_open ? x < s.max : x <= s.max);
  }
  static double moved(const NumberSpec& s, double v) {
    if (v == 0.0) return s.min + 0.01 * (s.max - s.min);
    if (inRange(s, v * 1.1)) return v * 1.1;
    return v * 0.9;
  }
  std::vector<std::string> skip_;
  std::vector<std::string> path_;
};

/// The trajectory fields that belong to one type (index = TrajectoryType): a saved trajectory
/// keeps only its own type's (and csv_file never: a saved CSV trajectory is self-contained).
inline const std::vector<std::string>& trajectoryFieldsOfType(int type) {
  static const std::vector<std::string> by_type[5] = {
      {"offset_deg", "amplitude_deg", "frequency_Hz", "phase_deg"},
      {"waypoints", "repeat"},
      {"start_deg", "target_deg", "ramp_s", "hold_s", "rest_s", "repetitions"},
      {"samples"},
      {"motion_file", "column", "clip"}};
  return by_type[type];
}

/// Keys a saved trajectory of `type` does not keep.
inline std::vector<std::string> trajectoryFieldsNotKept(int type) {
  std::vector<std::string> out = {"csv_file"};
  for (int k = 0; k < 5; ++k) {
    if (k == type) continue;
    const auto& list = trajectoryFieldsOfType(k);
    out.insert(out.end(), list.begin(), list.end());
  }
  return out;
}

template <class T>
void perturbFields(T& object, std::vector<std::string> skip = {}) {
  FieldPerturber p(std::move(skip));
  visitFields(p, object);
}

}  // namespace kjosim::test
