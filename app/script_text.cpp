#include "script_text.h"

#include <cstdio>
#include <optional>

#include "engine/schema/schema.h"

namespace kjosim::cli {

std::string shellQuote(std::string_view s) {
  std::string out = "'";
  for (char c : s) {
    if (c == '\'')
      out += "'\\''";
    else
      out += c;
  }
  return out + "'";
}

namespace {

std::string codePointName(char32_t c) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "U+%04X", static_cast<unsigned>(c));
  const char* what = c == U'\n'                             ? "a line feed"
                     : c == U'\r'                           ? "a carriage return"
                     : c == U'\t'                           ? "a tab"
                     : c == 0                               ? "a NUL"
                     : c == 0x2028 || c == 0x2029           ? "a line separator"
                     : c < 0x20 || (c >= 0x7F && c <= 0x9F) ? "a control character"
                                                            : "a bidi control";
  return std::string(what) + " (" + buf + ")";
}

}  // namespace

std::string scriptTextProblem(std::string_view s, std::string_view refused) {
  std::size_t character = 0;
  for (std::size_t i = 0; i < s.size();) {
    ++character;
    const std::optional<char32_t> c = decodeCharacter(s, i);
    const std::string at = " at character " + std::to_string(character);
    if (!c) return "is not UTF-8 text (" + at.substr(1) + ")";
    // What no text field may hold, and the line and paragraph separators, which some editors
    // and viewers break lines at.
    if (isForbiddenCharacter(*c) || *c == 0x2028 || *c == 0x2029)
      return "holds " + codePointName(*c) + at;
    if (*c < 0x80 && refused.find(static_cast<char>(*c)) != std::string_view::npos)
      return std::string("holds '") + static_cast<char>(*c) + "'" + at;
  }
  return {};
}

}  // namespace kjosim::cli
