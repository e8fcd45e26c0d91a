#include "kjosim/schema.h"

#include <charconv>
#include <cmath>

namespace kjosim {

std::string formatNumber(double value) {
  if (std::isnan(value)) return "NaN";
  if (std::isinf(value)) return value > 0 ? "Inf" : "-Inf";
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, value);
  return std::string(buf, res.ptr);
}

std::string describeRange(const NumberSpec& spec) {
  const std::string unit = spec.unit.empty() ? "" : " " + std::string(spec.unit);
  const bool has_min = std::isfinite(spec.min), has_max = std::isfinite(spec.max);
  std::string lo = std::string(spec.min_open ? "> " : ">= ") + formatNumber(spec.min);
  std::string hi = std::string(spec.max_open ? "< " : "<= ") + formatNumber(spec.max);
  if (has_min && has_max) return lo + " and " + hi + unit;
  if (has_min) return lo + unit;
  if (has_max) return hi + unit;
  return "finite";
}

std::string checkNumber(const NumberSpec& spec, double value) {
  if (!std::isfinite(value)) return "must be a finite number";
  const bool below = spec.min_open ? !(value > spec.min) : !(value >= spec.min);
  const bool above = spec.max_open ? !(value < spec.max) : !(value <= spec.max);
  if (below || above) return "must be " + describeRange(spec);
  return {};
}

std::string RangeChecker::prefix() const {
  std::string p;
  for (const auto& s : path_) p += s + ".";
  return p;
}

bool RangeChecker::beginObject(std::string_view key, std::string_view) {
  path_.emplace_back(key);
  return true;
}

void RangeChecker::number(const NumberSpec& spec, double& value) {
  const std::string rule = checkNumber(spec, value);
  if (!rule.empty()) {
    problems.push_back({prefix() + std::string(spec.key), rule, formatNumber(value)});
  }
}

void RangeChecker::integer(const IntegerSpec& spec, long long& value) {
  if (value < spec.min || value > spec.max) {
    problems.push_back({prefix() + std::string(spec.key),
                        "must be a whole number from " + std::to_string(spec.min) + " to " +
                            std::to_string(spec.max),
                        std::to_string(value)});
  }
}

bool NumberSetter::matches(std::string_view key) {
  keys_.emplace_back(key);
  return !found_ && key == key_;
}

void NumberSetter::number(const NumberSpec& spec, double& value) {
  if (!matches(spec.key)) return;
  found_ = true;
  error_ = checkNumber(spec, value_);
  if (error_.empty()) {
    value = value_;
  } else {
    error_ += " (got " + formatNumber(value_) + ")";
  }
}

void NumberSetter::optionalNumber(const NumberSpec& spec, std::optional<double>& value) {
  double v = value.value_or(0.0);
  const bool was_found = found_;
  number(spec, v);
  if (!was_found && found_ && error_.empty()) value = v;
}

void NumberSetter::integer(const IntegerSpec& spec, long long& value) {
  if (!matches(spec.key)) return;
  found_ = true;
  if (!(value_ == std::floor(value_)) || value_ < static_cast<double>(spec.min) ||
      value_ > static_cast<double>(spec.max)) {
    error_ = "must be a whole number from " + std::to_string(spec.min) + " to " +
             std::to_string(spec.max) + " (got " + formatNumber(value_) + ")";
    return;
  }
  value = static_cast<long long>(value_);
}

}  // namespace kjosim
