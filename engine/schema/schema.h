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

/// What the rest of the program may do with a field, declared with its spec in visitFields() and
/// read through the field index (FieldIndex): nowhere else lists it.
struct FieldTraits {
  /// May change during a run, between two control steps (scheduled changes, Apply in the GUI).
  bool live = false;
  /// Why a field that is not live waits for the next run, as the user reads it; "" says "KEY can
  /// only change between runs" (betweenRunsMessage).
  std::string_view fixed_reason = {};
  /// `kjosim-cli run --set` reaches it (numbers only: every number unless it says otherwise).
  bool settable = true;
};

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
  FieldTraits traits = {};

  /// This spec with the field live during a run (FieldTraits::live).
  NumberSpec asLive() const {
    NumberSpec s = *this;
    s.traits.live = true;
    return s;
  }
  /// This spec with the field fixed during a run, and why (FieldTraits::fixed_reason).
  NumberSpec asFixed(std::string_view reason) const {
    NumberSpec s = *this;
    s.traits.live = false;
    s.traits.fixed_reason = reason;
    return s;
  }
};

struct IntegerSpec {
  std::string_view key;
  long long min;
  long long max;
  std::string_view help = {};
  std::string_view only_for = {};
  FieldTraits traits = {};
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
  FieldTraits traits = {};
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
                 const std::array<std::string_view, N>& names, Enum& value, std::string_view help,
                 FieldTraits traits = {}) {
  std::string token(names[static_cast<std::size_t>(value)]);
  v.choice(
      ChoiceSpec{key, std::vector<std::string_view>(names.begin(), names.end()), help, {}, traits},
      token);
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

/// Base of visitors that need each field's dotted path ("patient.body_mass_kg"): keeps the path
/// of the object being visited.
class FieldPathVisitor : public FieldVisitor {
 public:
  void require(std::initializer_list<std::string_view>) override {}
  bool beginObject(std::string_view key, std::string_view) override {
    stack_.emplace_back(key);
    return true;
  }
  void endObject() override { stack_.pop_back(); }

 protected:
  /// The dotted path of the field `key` of the object being visited.
  std::string pathOf(std::string_view key) const;
  /// How many objects deep the walk is (0: the root's own fields).
  std::size_t depth() const { return stack_.size(); }

 private:
  std::vector<std::string> stack_;
};

/// Checks every numeric and text field of an object against its rule: one FieldProblem {dotted
/// path, rule, value} per broken rule, in field order.
class RangeChecker final : public FieldPathVisitor {
 public:
  FieldProblems problems;
  void number(const NumberSpec& spec, double& value) override;
  void text(const TextSpec& spec, std::string& value) override;
  void optionalNumber(const NumberSpec& spec, std::optional<double>& value) override {
    if (value) number(spec, *value);
  }
  void integer(const IntegerSpec& spec, long long& value) override;
  void flag(const FlagSpec&, bool&) override {}
  void choice(const ChoiceSpec&, std::string&) override {}
  void table(const TableSpec&, std::vector<std::vector<double>>&) override {}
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

// --- the field index ----------------------------------------------------------------------
//
// Every field of a configuration type, found once from its visitFields(), with its dotted path,
// spec, traits (FieldTraits: live, settable) and get/set on an instance. A lookup of a field by
// path or key goes through it, not through a visitor of its own. An index
// is built on first use and immutable afterwards: any thread may use it.

enum class FieldKind { Number, OptionalNumber, Integer, Flag, Text, Choice, Table };

/// One field as visitFields() names it. The views point into the static specs of visitFields().
struct FieldEntry {
  std::string path;      // dotted from the type's root: "patient.body_mass_kg", "rho"
  std::string_view key;  // the last part of the path
  FieldKind kind = FieldKind::Number;
  NumberSpec number{};                    // Number and OptionalNumber: the rule and unit
  IntegerSpec integer{};                  // Integer
  std::vector<std::string_view> options;  // Choice: the tokens
  FieldTraits traits{};
  std::size_t ordinal = 0;  // its place in the walk: how get/set find it in an instance

  /// A number, an optional number or a whole number.
  bool numeric() const;
  /// Reachable by `kjosim-cli run --set`: numeric and FieldTraits::settable.
  bool settable() const { return numeric() && traits.settable; }
};

/// A field that is not live, said: its FieldTraits::fixed_reason, else "KEY can only change
/// between runs".
std::string betweenRunsMessage(const FieldEntry& e);

/// The entries' dotted paths joined by `separator`: "orthosis.coulomb_Nm or overrides.coulomb_Nm".
std::string joinedPaths(const std::vector<const FieldEntry*>& entries, std::string_view separator);

/// A field named by a dotted path or by a bare key.
struct FieldMatch {
  const FieldEntry* entry = nullptr;          // the field, or null
  std::vector<const FieldEntry*> candidates;  // a bare key that several fields have (entry null)
};

namespace field_index_detail {
/// Reads or writes the field at one ordinal during a walk of an instance.
class Access final : public FieldVisitor {
 public:
  enum class Op { ReadNumber, WriteNumber, ReadText, WriteText, ReadTable, WriteTable };
  Access(Op op, std::size_t ordinal, double number = 0.0, std::string text = {})
      : op_(op), target_(ordinal), number_in_(number), text_in_(std::move(text)) {}
  std::optional<double> number_out;
  std::string text_out;  // ReadText: the value; Write*: the broken rule, "" if written
  std::vector<std::vector<double>> rows;  // ReadTable: the rows; WriteTable: the rows to write

  void number(const NumberSpec& spec, double& value) override;
  void optionalNumber(const NumberSpec& spec, std::optional<double>& value) override;
  void integer(const IntegerSpec& spec, long long& value) override;
  void flag(const FlagSpec& spec, bool& value) override;
  void text(const TextSpec& spec, std::string& value) override;
  void choice(const ChoiceSpec& spec, std::string& token) override;
  void table(const TableSpec& spec, std::vector<std::vector<double>>& rows) override;
  void require(std::initializer_list<std::string_view>) override {}
  bool beginObject(std::string_view, std::string_view) override { return true; }
  void endObject() override {}

 private:
  bool at() { return next_++ == target_; }
  void writeNumber(const NumberSpec& spec, double value, double& field);
  Op op_;
  std::size_t target_, next_ = 0;
  double number_in_;
  std::string text_in_;
};

/// The entries of one walk (FieldPathVisitor gives the paths).
class Builder final : public FieldPathVisitor {
 public:
  std::vector<FieldEntry> entries;
  void number(const NumberSpec& spec, double&) override;
  void optionalNumber(const NumberSpec& spec, std::optional<double>&) override;
  void integer(const IntegerSpec& spec, long long&) override;
  void flag(const FlagSpec& spec, bool&) override;
  void text(const TextSpec& spec, std::string&) override;
  void choice(const ChoiceSpec& spec, std::string&) override;
  void table(const TableSpec& spec, std::vector<std::vector<double>>&) override;

 private:
  FieldEntry& add(std::string_view key, FieldKind kind);
};

FieldMatch match(const std::vector<FieldEntry>& entries, std::string_view name,
                 bool (*accept)(const FieldEntry&));
}  // namespace field_index_detail

/// The fields of a configuration type T (one with visitFields(FieldVisitor&, T&)), in walk order.
template <class T>
class FieldIndex {
 public:
  /// Built on first use from a default T (the fields visitFields names do not depend on values).
  static const FieldIndex& get() {
    static const FieldIndex index;
    return index;
  }

  const std::vector<FieldEntry>& entries() const { return entries_; }

  /// The field at a dotted path, or null.
  const FieldEntry* find(std::string_view path) const {
    for (const FieldEntry& e : entries_) {
      if (e.path == path) return &e;
    }
    return nullptr;
  }
  /// The field at a dotted path, else the one field with that key among those `accept` takes
  /// (null: every field); a key several of them have gives its candidates.
  FieldMatch match(std::string_view name, bool (*accept)(const FieldEntry&) = nullptr) const {
    return field_index_detail::match(entries_, name, accept);
  }

  // Typed access: one walk of visitFields() over the instance (a copy of it to read).

  /// A numeric field's value (a whole number as a double); none for an optional number that is
  /// unset or a field that is not numeric.
  std::optional<double> number(const T& object, const FieldEntry& e) const {
    return walk(object, {field_index_detail::Access::Op::ReadNumber, e.ordinal}).number_out;
  }
  /// Sets a numeric field if `value` keeps its rule; returns "" or the rule with the value, e.g.
  /// "must be > 0 and <= 1000 1/s (got -2)" (the object is then unchanged).
  std::string setNumber(T& object, const FieldEntry& e, double value) const {
    field_index_detail::Access a(field_index_detail::Access::Op::WriteNumber, e.ordinal, value);
    visitFields(a, object);
    return a.text_out;
  }
  /// Any field as text: the shortest number that reads back, "" for an unset optional number,
  /// "true"/"false", the text, the token; "" for a table.
  std::string text(const T& object, const FieldEntry& e) const {
    return walk(object, {field_index_detail::Access::Op::ReadText, e.ordinal}).text_out;
  }
  /// Sets any field but a table from text ("" unsets an optional number); returns "" or the
  /// rule it broke, e.g. "must be true or false (got \"yes\")" (the object is then unchanged).
  std::string setText(T& object, const FieldEntry& e, const std::string& text) const {
    field_index_detail::Access a(field_index_detail::Access::Op::WriteText, e.ordinal, 0.0, text);
    visitFields(a, object);
    return a.text_out;
  }
  /// A table's rows (none for a field that is not a table).
  std::optional<std::vector<std::vector<double>>> tableRows(const T& object,
                                                            const FieldEntry& e) const {
    if (e.kind != FieldKind::Table) return std::nullopt;
    return walk(object, {field_index_detail::Access::Op::ReadTable, e.ordinal}).rows;
  }
  /// Sets a table's rows as they are (the table's rules are the caller's check, e.g.
  /// checkScenario); returns "" or why not ("not a table").
  std::string setTableRows(T& object, const FieldEntry& e,
                           std::vector<std::vector<double>> rows) const {
    if (e.kind != FieldKind::Table) return "not a table";
    field_index_detail::Access a(field_index_detail::Access::Op::WriteTable, e.ordinal);
    a.rows = std::move(rows);
    visitFields(a, object);
    return a.text_out;
  }
  /// Whether two instances hold the same value in field `e` (numbers compared as numbers).
  bool same(const T& a, const T& b, const FieldEntry& e) const {
    return e.numeric() ? number(a, e) == number(b, e) : text(a, e) == text(b, e);
  }

 private:
  FieldIndex() {
    field_index_detail::Builder b;
    T object{};
    visitFields(b, object);
    entries_ = std::move(b.entries);
  }
  static field_index_detail::Access walk(const T& object, field_index_detail::Access a) {
    T copy = object;  // visitFields() takes a mutable object; reading writes nothing back
    visitFields(a, copy);
    return a;
  }
  std::vector<FieldEntry> entries_;
};

/// The fields of T that differ between `a` and `b`, in field order.
template <class T>
std::vector<const FieldEntry*> differingFields(const T& a, const T& b) {
  const FieldIndex<T>& index = FieldIndex<T>::get();
  std::vector<const FieldEntry*> out;
  for (const FieldEntry& e : index.entries()) {
    if (!index.same(a, b, e)) out.push_back(&e);
  }
  return out;
}

/// Why a change from `now` to `next` waits for the next run: the message of each field that is
/// not live (FieldTraits::live) and differs, in field order. Empty: it may be made during a run.
template <class T>
std::vector<std::string> betweenRunsReasons(const T& now, const T& next) {
  std::vector<std::string> out;
  for (const FieldEntry* e : differingFields(now, next)) {
    if (!e->traits.live) out.push_back(betweenRunsMessage(*e));
  }
  return out;
}

/// Sets the numeric field `name` (a dotted path, or a key only one numeric field has) of `object`
/// to `value`; returns "" or the problem ("unknown field", "ambiguous: ...", the broken rule).
template <class T>
std::string setNumberField(T& object, std::string_view name, double value) {
  const FieldIndex<T>& index = FieldIndex<T>::get();
  const FieldMatch m = index.match(name, [](const FieldEntry& e) { return e.numeric(); });
  if (m.entry) return index.setNumber(object, *m.entry, value);
  if (m.candidates.empty()) return "unknown field";
  return "ambiguous: " + joinedPaths(m.candidates, " or ");
}

}  // namespace kjosim
