// One description of every configuration field: key, unit, range, meaning.
//
// Each configuration struct has a `visitFields(FieldVisitor&, T&)` function that names its
// fields in order. The same function drives the JSON reader (validation with messages that name
// the field), the JSON writer, the generated documentation table (`kjosim-cli schema`) and the
// GUI's forms, so a rule is written once.
#pragma once

#include <array>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/schema/problem.h"

namespace kjosim {

// Every spec ends with `only_for`: the variant of its object the field belongs to, the token of
// the object's type or mode choice ("sinusoid", "waypoints", "ramp_hold", "csv" for a
// trajectory; "constant", "sinusoid", "spasm", "spasticity" for a human torque), or "" when the
// field applies to every variant. It is data, not words: the GUI shows a field only for its
// variant (FieldForm::showOnlyMode); the help text stays what the user reads.

/// A numeric field. Bounds are inclusive unless the *_open flag is set.
struct NumberSpec {
  std::string_view key;
  std::string_view unit;  // "" for dimensionless
  double min;
  double max;
  bool min_open = false;
  bool max_open = false;
  std::string_view help = {};
  std::string_view only_for = {};  // variant token, "" = every variant
};

struct IntegerSpec {
  std::string_view key;
  long long min;
  long long max;
  std::string_view help = {};
  std::string_view only_for = {};
};

/// A yes/no field.
struct FlagSpec {
  std::string_view key;
  std::string_view help = {};
  std::string_view only_for = {};
};

struct TextSpec {
  std::string_view key;
  std::size_t max_length;
  std::string_view help = {};
  std::string_view only_for = {};
};

/// A string chosen from a fixed list.
struct ChoiceSpec {
  std::string_view key;
  std::vector<std::string_view> options;
  std::string_view help = {};
  std::string_view only_for = {};
};

/// Rows of numbers, e.g. waypoints [[t_s, angle_deg], ...].
struct TableSpec {
  std::string_view key;
  std::vector<NumberSpec> columns;
  std::size_t min_rows;
  std::size_t max_rows;
  std::string_view help = {};
  std::string_view only_for = {};  // of the whole table (its columns' only_for is unused)
};

class FieldVisitor {
 public:
  virtual ~FieldVisitor() = default;
  virtual void number(const NumberSpec& spec, double& value) = 0;
  virtual void optionalNumber(const NumberSpec& spec, std::optional<double>& value) = 0;
  virtual void integer(const IntegerSpec& spec, long long& value) = 0;
  virtual void flag(const FlagSpec& spec, bool& value) = 0;
  virtual void text(const TextSpec& spec, std::string& value) = 0;
  virtual void choice(const ChoiceSpec& spec, std::string& token) = 0;
  virtual void table(const TableSpec& spec, std::vector<std::vector<double>>& rows) = 0;
  /// Keys of the current object that a file must give (the rest have defaults).
  virtual void require(std::initializer_list<std::string_view> keys) = 0;
  /// Nested object; returns false if the visitor wants to skip its fields (e.g. absent).
  virtual bool beginObject(std::string_view key, std::string_view help) = 0;
  virtual void endObject() = 0;
};

/// Maps an enum to its token and back through `names` (index = enum value).
template <class Enum, std::size_t N>
void visitChoice(FieldVisitor& v, std::string_view key,
                 const std::array<std::string_view, N>& names, Enum& value, std::string_view help) {
  std::string token(names[static_cast<std::size_t>(value)]);
  v.choice(ChoiceSpec{key, std::vector<std::string_view>(names.begin(), names.end()), help}, token);
  for (std::size_t i = 0; i < N; ++i) {
    if (names[i] == token) value = static_cast<Enum>(i);
  }
}

/// Base for visitors that only look at numbers: every other kind of field is skipped.
class NumericFieldVisitor : public FieldVisitor {
 public:
  void flag(const FlagSpec&, bool&) override {}
  void text(const TextSpec&, std::string&) override {}
  void choice(const ChoiceSpec&, std::string&) override {}
  void table(const TableSpec&, std::vector<std::vector<double>>&) override {}
  void require(std::initializer_list<std::string_view>) override {}
  bool beginObject(std::string_view, std::string_view) override { return true; }
  void endObject() override {}
};

/// Sets one numeric (or whole-number) field found by its key, checking its rule. Nested objects
/// are searched too; the first field with that key wins.
class NumberSetter final : public NumericFieldVisitor {
 public:
  NumberSetter(std::string_view key, double value) : key_(key), value_(value) {}
  bool found() const { return found_; }
  const std::string& error() const { return error_; }  // "" if set
  /// Every numeric key seen, for "did you mean" messages.
  const std::vector<std::string>& keys() const { return keys_; }

  void number(const NumberSpec& spec, double& value) override;
  void optionalNumber(const NumberSpec& spec, std::optional<double>& value) override;
  void integer(const IntegerSpec& spec, long long& value) override;

 private:
  bool matches(std::string_view key);
  std::string key_;
  double value_;
  bool found_ = false;
  std::string error_;
  std::vector<std::string> keys_;
};

/// Sets `key` of `object` to `value`; returns "" or the problem ("unknown field", the rule).
template <class T>
std::string setNumberField(T& object, std::string_view key, double value) {
  NumberSetter setter(key, value);
  visitFields(setter, object);
  if (!setter.found()) return "unknown field";
  return setter.error();
}

/// Checks every numeric and text field of an object against its rule: one FieldProblem {dotted
/// path, rule, value} per broken rule, in field order.
class RangeChecker final : public NumericFieldVisitor {
 public:
  FieldProblems problems;
  void number(const NumberSpec& spec, double& value) override;
  void text(const TextSpec& spec, std::string& value) override;
  void optionalNumber(const NumberSpec& spec, std::optional<double>& value) override {
    if (value) number(spec, *value);
  }
  void integer(const IntegerSpec& spec, long long& value) override;
  bool beginObject(std::string_view key, std::string_view) override;
  void endObject() override { path_.pop_back(); }

 private:
  std::string prefix() const;
  std::vector<std::string> path_;
};

/// The range problems of an object's fields, e.g. {"patient.body_mass_kg", "must be >= 10 and <=
/// 250 kg", "5"}; str() is "patient.body_mass_kg: must be >= 10 and <= 250 kg (got 5)".
template <class T>
FieldProblems checkFields(T object) {
  RangeChecker checker;
  visitFields(checker, object);
  return checker.problems;
}

/// Checks a value against a spec; returns the broken rule as text, or "" if it holds.
std::string checkNumber(const NumberSpec& spec, double value);

/// The character (code point) of UTF-8 text at byte `i`, moving `i` past it; none, moving one
/// byte, when no valid sequence starts there (overlong forms and surrogates are not valid).
std::optional<char32_t> decodeCharacter(std::string_view utf8, std::size_t& i);
/// A control character (C0 including tab and newline, DEL, C1 U+0080-U+009F) or a bidi control
/// (U+061C, U+200E, U+200F, U+202A-U+202E, U+2066-U+2069).
bool isForbiddenCharacter(char32_t c);
/// The characters of `utf8` (code points; a byte that starts no valid sequence counts as one).
std::size_t characterCount(std::string_view utf8);

/// A character no text field may hold, and where it is.
struct ForbiddenCharacter {
  char32_t code_point;
  std::size_t position;  // 1-based, in characters
};
/// The first forbidden character (isForbiddenCharacter, or a byte that is not UTF-8) in `utf8`,
/// or none. These can drive a terminal or make a name read differently from what it holds
/// ("\u202Eevil" shows "live"), so names, ids and descriptions refuse them.
std::optional<ForbiddenCharacter> findForbiddenCharacter(std::string_view utf8);

/// Checks a text against a spec: at most max_length characters (not bytes), no forbidden
/// character. Returns the broken rule with what was found, e.g. "must not contain control or
/// bidi-override characters (U+202E at character 1)", or "" if it holds.
std::string checkText(const TextSpec& spec, std::string_view value);

/// Human-readable range, e.g. "> 0 and <= 300 kg".
std::string describeRange(const NumberSpec& spec);

/// Formats a double for messages: shortest form that reads back exactly.
std::string formatNumber(double value);

}  // namespace kjosim
