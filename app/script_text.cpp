#include "script_text.h"

#include <cstdio>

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

bool unsafeCodePoint(char32_t c) {
  return c < 0x20 || (c >= 0x7F && c <= 0x9F) || c == 0x2028 || c == 0x2029 || c == 0x061C ||
         c == 0x200E || c == 0x200F || (c >= 0x202A && c <= 0x202E) || (c >= 0x2066 && c <= 0x2069);
}

}  // namespace

std::string scriptTextProblem(std::string_view s, std::string_view refused) {
  const auto* p = reinterpret_cast<const unsigned char*>(s.data());
  const std::size_t n = s.size();
  std::size_t character = 0;
  for (std::size_t i = 0; i < n; ++character) {
    const unsigned char b = p[i];
    const std::size_t len = b < 0x80           ? 1
                            : (b >> 5) == 0x6  ? 2
                            : (b >> 4) == 0xE  ? 3
                            : (b >> 3) == 0x1E ? 4
                                               : 0;
    if (len == 0 || i + len > n || (len == 2 && b < 0xC2))
      return "is not UTF-8 text (at character " + std::to_string(character + 1) + ")";
    char32_t c = len == 1 ? b : len == 2 ? (b & 0x1F) : len == 3 ? (b & 0x0F) : (b & 0x07);
    for (std::size_t k = 1; k < len; ++k) {
      if ((p[i + k] & 0xC0) != 0x80)
        return "is not UTF-8 text (at character " + std::to_string(character + 1) + ")";
      c = (c << 6) | (p[i + k] & 0x3F);
    }
    const bool overlong = (len == 3 && c < 0x800) || (len == 4 && (c < 0x10000 || c > 0x10FFFF));
    if (overlong || (c >= 0xD800 && c <= 0xDFFF))
      return "is not UTF-8 text (at character " + std::to_string(character + 1) + ")";
    if (unsafeCodePoint(c))
      return "holds " + codePointName(c) + " at character " + std::to_string(character + 1);
    if (len == 1 && refused.find(static_cast<char>(b)) != std::string_view::npos)
      return std::string("holds '") + static_cast<char>(b) + "' at character " +
             std::to_string(character + 1);
    i += len;
  }
  return {};
}

}  // namespace kjosim::cli
