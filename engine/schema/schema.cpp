#include "engine/schema/schema.h"

#include <charconv>
#include <cmath>
#include <cstdio>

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

std::optional<char32_t> decodeCharacter(std::string_view s, std::size_t& i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char b0 = byte(i);
  const std::size_t len = b0 < 0x80           ? 1
                          : (b0 >> 5) == 0x6  ? 2
                          : (b0 >> 4) == 0xE  ? 3
                          : (b0 >> 3) == 0x1E ? 4
                                              : 0;
  if (len == 0 || i + len > s.size()) {
    ++i;
    return std::nullopt;
  }
  if (len == 1) {
    ++i;
    return b0;
  }
  char32_t cp = b0 & (0x7F >> len);
  for (std::size_t k = 1; k < len; ++k) {
    if ((byte(i + k) & 0xC0) != 0x80) {
      ++i;
      return std::nullopt;
    }
    cp = (cp << 6) | (byte(i + k) & 0x3F);
  }
  // Overlong forms (C0 AF would read as '/'), surrogates and values past U+10FFFF are not UTF-8.
  const char32_t min_of_len[] = {0, 0, 0x80, 0x800, 0x10000};
  if (cp < min_of_len[len] || (cp >= 0xD800 && cp <= 0xDFFF) || cp > 0x10FFFF) {
    ++i;
    return std::nullopt;
  }
  i += len;
  return cp;
}

bool isForbiddenCharacter(char32_t c) {
  const bool control = c < 0x20 || c == 0x7F || (c >= 0x80 && c <= 0x9F);
  const bool bidi = c == 0x061C || c == 0x200E || c == 0x200F || (c >= 0x202A && c <= 0x202E) ||
                    (c >= 0x2066 && c <= 0x2069);
  return control || bidi;
}

std::size_t characterCount(std::string_view utf8) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < utf8.size(); ++n) decodeCharacter(utf8, i);
  return n;
}

std::optional<ForbiddenCharacter> findForbiddenCharacter(std::string_view utf8) {
  std::size_t position = 0;
  for (std::size_t i = 0; i < utf8.size();) {
    ++position;
    const std::size_t start = i;
    const std::optional<char32_t> c = decodeCharacter(utf8, i);
    // A stray byte is refused too (as itself): files are UTF-8, but typed text is not a file.
    const char32_t code = c.value_or(static_cast<unsigned char>(utf8[start]));
    if (!c || isForbiddenCharacter(code)) return ForbiddenCharacter{code, position};
  }
  return std::nullopt;
}

std::string checkText(const TextSpec& spec, std::string_view value) {
  // Bytes bound the count from above: most texts are short ASCII and skip the decoding.
  if (value.size() > spec.max_length) {
    const std::size_t characters = characterCount(value);
    if (characters > spec.max_length) {
      return "must be at most " + std::to_string(spec.max_length) + " characters (got " +
             std::to_string(characters) + ")";
    }
  }
  if (const auto bad = findForbiddenCharacter(value)) {
    char code[16];
    std::snprintf(code, sizeof code, "U+%04X", static_cast<unsigned>(bad->code_point));
    return "must not contain control or bidi-override characters (" + std::string(code) +
           " at character " + std::to_string(bad->position) + ")";
  }
  return {};
}

std::string FieldPathVisitor::pathOf(std::string_view key) const {
  std::string p;
  for (const auto& s : stack_) p += s + ".";
  return p + std::string(key);
}

void RangeChecker::number(const NumberSpec& spec, double& value) {
  const std::string rule = checkNumber(spec, value);
  if (!rule.empty()) {
    problems.push_back({pathOf(spec.key), rule, formatNumber(value)});
  }
}

void RangeChecker::text(const TextSpec& spec, std::string& value) {
  const std::string rule = checkText(spec, value);
  if (!rule.empty()) problems.push_back({pathOf(spec.key), rule, ""});
}

void RangeChecker::integer(const IntegerSpec& spec, long long& value) {
  if (value < spec.min || value > spec.max) {
    problems.push_back({pathOf(spec.key),
                        "must be a whole number from " + std::to_string(spec.min) + " to " +
                            std::to_string(spec.max),
                        std::to_string(value)});
  }
}

}  // namespace kjosim
