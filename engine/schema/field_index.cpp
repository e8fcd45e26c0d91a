#include "engine/schema/schema.h"

#include <cmath>
#include <cstdlib>

namespace kjosim {

bool FieldEntry::numeric() const {
  return kind == FieldKind::Number || kind == FieldKind::OptionalNumber ||
         kind == FieldKind::Integer;
}

std::string betweenRunsMessage(const FieldEntry& e) {
  if (!e.traits.fixed_reason.empty()) return std::string(e.traits.fixed_reason);
  return std::string(e.key) + " can only change between runs";
}

std::string joinedPaths(const std::vector<const FieldEntry*>& entries, std::string_view separator) {
  std::string out;
  for (const FieldEntry* e : entries) out += (out.empty() ? "" : std::string(separator)) + e->path;
  return out;
}

namespace field_index_detail {

namespace {
/// The whole text as a finite number, or none.
std::optional<double> parseNumber(const std::string& s) {
  if (s.empty()) return std::nullopt;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::string wholeNumberRule(const IntegerSpec& spec) {
  return "must be a whole number from " + std::to_string(spec.min) + " to " +
         std::to_string(spec.max);
}
}  // namespace

// --- building -------------------------------------------------------------------------------

FieldEntry& Builder::add(std::string_view key, FieldKind kind) {
  FieldEntry& e = entries.emplace_back();
  e.path = pathOf(key);
  e.key = key;
  e.kind = kind;
  e.ordinal = entries.size() - 1;
  return e;
}

void Builder::number(const NumberSpec& spec, double&) {
  FieldEntry& e = add(spec.key, FieldKind::Number);
  e.number = spec;
  e.traits = spec.traits;
}

void Builder::optionalNumber(const NumberSpec& spec, std::optional<double>&) {
  FieldEntry& e = add(spec.key, FieldKind::OptionalNumber);
  e.number = spec;
  e.traits = spec.traits;
}

void Builder::integer(const IntegerSpec& spec, long long&) {
  FieldEntry& e = add(spec.key, FieldKind::Integer);
  e.integer = spec;
  e.traits = spec.traits;
}

void Builder::flag(const FlagSpec& spec, bool&) {
  add(spec.key, FieldKind::Flag);
}

void Builder::text(const TextSpec& spec, std::string&) {
  add(spec.key, FieldKind::Text);
}

void Builder::choice(const ChoiceSpec& spec, std::string&) {
  FieldEntry& e = add(spec.key, FieldKind::Choice);
  e.options = spec.options;
  e.traits = spec.traits;
}

void Builder::table(const TableSpec& spec, std::vector<std::vector<double>>&) {
  add(spec.key, FieldKind::Table);
}

FieldMatch match(const std::vector<FieldEntry>& entries, std::string_view name,
                 bool (*accept)(const FieldEntry&)) {
  FieldMatch m;
  for (const FieldEntry& e : entries) {
    if (accept && !accept(e)) continue;
    if (e.path == name) {
      m.entry = &e;
      m.candidates.clear();
      return m;
    }
    if (e.key == name) m.candidates.push_back(&e);
  }
  if (m.candidates.size() == 1) {
    m.entry = m.candidates.front();
    m.candidates.clear();
  }
  return m;
}

// --- access ---------------------------------------------------------------------------------

void Access::writeNumber(const NumberSpec& spec, double value, double& field) {
  text_out = checkNumber(spec, value);
  if (text_out.empty()) {
    field = value;
  } else {
    text_out += " (got " + formatNumber(value) + ")";
  }
}

void Access::number(const NumberSpec& spec, double& value) {
  if (!at()) return;
  switch (op_) {
    case Op::ReadNumber:
      number_out = value;
      break;
    case Op::WriteNumber:
      writeNumber(spec, number_in_, value);
      break;
    case Op::ReadText:
      text_out = formatNumber(value);
      break;
    case Op::WriteText:
      if (const auto parsed = parseNumber(text_in_)) {
        text_out = checkNumber(spec, *parsed);
        if (text_out.empty()) {
          value = *parsed;
        } else {
          text_out += " (got " + text_in_ + ")";
        }
      } else {
        text_out = "must be a number (got \"" + text_in_ + "\")";
      }
      break;
    case Op::ReadTable:
    case Op::WriteTable:
      break;  // a number is not a table (the index asks a table only of a table)
  }
}

void Access::optionalNumber(const NumberSpec& spec, std::optional<double>& value) {
  if (next_ != target_) {
    ++next_;
    return;
  }
  const bool read = op_ == Op::ReadNumber || op_ == Op::ReadText;
  if ((read && !value) || (op_ == Op::WriteText && text_in_.empty())) {
    ++next_;
    if (!read) value.reset();  // "" unsets it; reading an unset one gives none or ""
    return;
  }
  double v = value.value_or(0.0);
  number(spec, v);
  if (!read && text_out.empty()) value = v;
}

void Access::integer(const IntegerSpec& spec, long long& value) {
  if (!at()) return;
  switch (op_) {
    case Op::ReadNumber:
      number_out = static_cast<double>(value);
      break;
    case Op::ReadText:
      text_out = std::to_string(value);
      break;
    case Op::WriteNumber:
    case Op::WriteText: {
      const std::optional<double> v =
          op_ == Op::WriteNumber ? std::optional<double>(number_in_) : parseNumber(text_in_);
      if (!v || *v != std::floor(*v) || *v < static_cast<double>(spec.min) ||
          *v > static_cast<double>(spec.max)) {
        text_out = wholeNumberRule(spec) + (op_ == Op::WriteNumber
                                                ? " (got " + formatNumber(number_in_) + ")"
                                                : " (got \"" + text_in_ + "\")");
      } else {
        value = static_cast<long long>(*v);
      }
      break;
    }
    case Op::ReadTable:
    case Op::WriteTable:
      break;
  }
}

void Access::flag(const FlagSpec&, bool& value) {
  if (!at()) return;
  if (op_ == Op::ReadText) text_out = value ? "true" : "false";
  if (op_ != Op::WriteText) return;
  if (text_in_ == "true" || text_in_ == "false") {
    value = text_in_ == "true";
  } else {
    text_out = "must be true or false (got \"" + text_in_ + "\")";
  }
}

void Access::text(const TextSpec&, std::string& value) {
  if (!at()) return;
  if (op_ == Op::ReadText) text_out = value;
  if (op_ == Op::WriteText) value = text_in_;
}

void Access::choice(const ChoiceSpec& spec, std::string& token) {
  if (!at()) return;
  if (op_ == Op::ReadText) text_out = token;
  if (op_ != Op::WriteText) return;
  for (std::string_view o : spec.options) {
    if (o == text_in_) {
      token = text_in_;
      return;
    }
  }
  std::string list;
  for (std::string_view o : spec.options) list += (list.empty() ? "" : "|") + std::string(o);
  text_out = "must be " + list + " (got \"" + text_in_ + "\")";
}

void Access::table(const TableSpec&, std::vector<std::vector<double>>& value) {
  if (!at()) return;
  if (op_ == Op::ReadTable) rows = value;
  if (op_ == Op::WriteTable) value = rows;
}

}  // namespace field_index_detail

}  // namespace kjosim
