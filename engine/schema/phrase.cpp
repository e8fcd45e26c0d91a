#include "engine/schema/phrase.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <utility>

#include "engine/schema/schema.h"

namespace kjosim {

namespace {
std::string fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

/// Trailing zeros (and a bare point) dropped: "6.40" -> "6.4", "5.00" -> "5", "-0" -> "0".
std::string trimmed(std::string s) {
  if (s.find('.') != std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  return s == "-0" ? "0" : s;
}

std::string argText(const PhraseArg& a) {
  switch (a.kind) {
    case PhraseArg::Kind::Text:
      return a.text;
    case PhraseArg::Kind::Number:
      return withUnit(numberDigits(a), a.unit);
    case PhraseArg::Kind::Count: {
      if (a.count == 1) return a.one;
      std::string s = a.text;
      if (const std::size_t n = s.find("%n"); n != std::string::npos)
        s.replace(n, 2, std::to_string(a.count));
      return s;
    }
    case PhraseArg::Kind::Nested:
      return a.nested ? a.nested->english() : std::string();
  }
  return {};
}
/// A template as its literal runs and its placeholders (arg > 0: %arg), as fillTemplate reads it.
struct Piece {
  std::string literal;
  std::size_t arg = 0;
};

std::vector<Piece> piecesOf(std::string_view t) {
  std::vector<Piece> out;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] == '%' && i + 1 < t.size() && t[i + 1] >= '1' && t[i + 1] <= '9') {
      std::size_t k = static_cast<std::size_t>(t[i + 1] - '0'), end = i + 2;
      if (end < t.size() && t[end] >= '0' && t[end] <= '9')
        k = k * 10 + static_cast<std::size_t>(t[end++] - '0');
      out.push_back({{}, k});
      i = end - 1;
      continue;
    }
    if (out.empty() || out.back().arg != 0) out.push_back({});
    out.back().literal += t[i];
  }
  return out;
}

/// Whether pieces[i...] match text[pos...], each placeholder taking the shortest text that lets
/// the rest match (a repeated one the same text).
bool matchFrom(const std::vector<Piece>& pieces, std::size_t i, std::string_view text,
               std::size_t pos, std::vector<std::string>& caps) {
  if (i == pieces.size()) return pos == text.size();
  const Piece& p = pieces[i];
  if (p.arg == 0) {
    if (text.substr(pos, p.literal.size()) != p.literal) return false;
    return matchFrom(pieces, i + 1, text, pos + p.literal.size(), caps);
  }
  std::string& cap = caps[p.arg - 1];
  if (!cap.empty()) {
    if (text.substr(pos, cap.size()) != cap) return false;
    return matchFrom(pieces, i + 1, text, pos + cap.size(), caps);
  }
  auto tryEnd = [&](std::size_t end) {
    cap = std::string(text.substr(pos, end - pos));
    if (matchFrom(pieces, i + 1, text, end, caps)) return true;
    cap.clear();
    return false;
  };
  if (i + 1 == pieces.size()) return pos < text.size() && tryEnd(text.size());
  if (pieces[i + 1].arg == 0) {
    const std::string& next = pieces[i + 1].literal;
    for (std::size_t at = text.find(next, pos + 1); at != std::string_view::npos;
         at = text.find(next, at + 1)) {
      if (tryEnd(at)) return true;
    }
    return false;
  }
  for (std::size_t end = pos + 1; end < text.size(); ++end) {
    if (tryEnd(end)) return true;
  }
  return false;
}

std::size_t literalSize(const std::vector<Piece>& pieces) {
  std::size_t n = 0;
  for (const Piece& p : pieces) n += p.literal.size();
  return n;
}

/// The best matching template's phrase with its arguments as plain texts, or nullopt.
std::optional<std::pair<std::string, std::vector<std::string>>> bestMatch(
    std::string_view text, const std::vector<std::string_view>& templates) {
  std::optional<std::pair<std::string, std::vector<std::string>>> best;
  std::size_t best_size = 0;
  for (std::string_view t : templates) {
    const std::vector<Piece> pieces = piecesOf(t);
    const std::size_t size = literalSize(pieces);
    if (size == 0 || (best && size <= best_size)) continue;  // "%1" alone would match anything
    std::size_t args = 0;
    for (const Piece& p : pieces) args = std::max(args, p.arg);
    std::vector<std::string> caps(args);
    if (!matchFrom(pieces, 0, text, 0, caps)) continue;
    best.emplace(std::string(t), std::move(caps));
    best_size = size;
  }
  return best;
}

std::optional<Phrase> matchedPhrase(std::string_view text,
                                    const std::vector<std::string_view>& templates, int depth);

/// "0.145 deg", "20", "-3.5°" as a number written as it was; nullopt for anything else.
std::optional<PhraseArg> numberOf(const std::string& text) {
  std::size_t i = text[0] == '-' ? 1 : 0;
  const std::size_t first_digit = i;
  while (i < text.size() && text[i] >= '0' && text[i] <= '9') ++i;
  if (i == first_digit) return std::nullopt;
  int decimals = 0;
  if (i < text.size() && text[i] == '.') {
    const std::size_t dot = ++i;
    while (i < text.size() && text[i] >= '0' && text[i] <= '9') ++i;
    decimals = static_cast<int>(i - dot);
    if (decimals == 0) return std::nullopt;
  }
  const std::string digits = text.substr(0, i);
  std::string unit;
  if (text.compare(i, std::string::npos, "\xC2\xB0") == 0) {
    unit = "\xC2\xB0";
  } else if (i < text.size()) {
    if (text[i] != ' ' || i + 1 == text.size() || text.find(' ', i + 1) != std::string::npos)
      return std::nullopt;
    unit = text.substr(i + 1);
  }
  PhraseArg a = numberArg(std::strtod(digits.c_str(), nullptr), NumberStyle::Fixed, decimals, unit);
  if (withUnit(numberDigits(a), unit) != text) return std::nullopt;
  return a;
}

PhraseArg argOf(const std::string& text, const std::vector<std::string_view>& templates,
                int depth) {
  if (depth < 8) {
    // A list of listed texts first: "%1: %2" would also take "robust: verdict, nominal: verdict"
    // as one text with a list after its colon.
    for (const char* separator : {"; ", ", "}) {
      const std::string sep = separator;
      Phrase list;
      std::size_t from = 0;
      for (std::size_t at = text.find(sep); from <= text.size(); at = text.find(sep, from)) {
        const std::string part = text.substr(from, at == std::string::npos ? at : at - from);
        auto item = matchedPhrase(part, templates, depth + 1);
        if (!item) {
          list.args.clear();
          break;
        }
        list.id += (list.args.empty() ? "" : sep) + "%" + std::to_string(list.args.size() + 1);
        list.args.push_back(phraseArg(*item));
        if (at == std::string::npos) break;
        from = at + sep.size();
      }
      if (list.args.size() > 1) return phraseArg(list);
    }
    if (auto nested = matchedPhrase(text, templates, depth + 1)) return phraseArg(*nested);
  }
  if (auto number = numberOf(text)) return *number;
  return textArg(text);
}

std::optional<Phrase> matchedPhrase(std::string_view text,
                                    const std::vector<std::string_view>& templates, int depth) {
  if (text.empty()) return std::nullopt;
  auto m = bestMatch(text, templates);
  if (!m) return std::nullopt;
  Phrase p;
  p.id = m->first;
  for (const std::string& cap : m->second) p.args.push_back(argOf(cap, templates, depth));
  return p;
}

}  // namespace

std::optional<Phrase> phraseFromText(std::string_view text,
                                     const std::vector<std::string_view>& templates) {
  return matchedPhrase(text, templates, 0);
}

std::string Phrase::english() const {
  std::vector<std::string> texts;
  texts.reserve(args.size());
  for (const PhraseArg& a : args) texts.push_back(argText(a));
  return fillTemplate(id, texts);
}

PhraseArg textArg(std::string text) {
  PhraseArg a;
  a.text = std::move(text);
  return a;
}

PhraseArg numberArg(double value, NumberStyle style, int decimals, std::string unit) {
  PhraseArg a;
  a.kind = PhraseArg::Kind::Number;
  a.value = value;
  a.style = style;
  a.decimals = decimals;
  a.unit = std::move(unit);
  return a;
}

PhraseArg secondsArg(double t_s) {
  return numberArg(t_s, NumberStyle::Seconds, 0, "s");
}

PhraseArg countArg(long long n, std::string id, std::string one) {
  PhraseArg a;
  a.kind = PhraseArg::Kind::Count;
  a.count = n;
  a.text = std::move(id);
  a.one = std::move(one);
  return a;
}

PhraseArg phraseArg(Phrase nested) {
  PhraseArg a;
  a.kind = PhraseArg::Kind::Nested;
  a.nested = std::make_shared<const Phrase>(std::move(nested));
  return a;
}

int numberDecimals(const PhraseArg& a) {
  switch (a.style) {
    case NumberStyle::Fixed:
      return a.decimals;
    case NumberStyle::Brief: {
      const std::string s = numberDigits(a);
      const std::size_t dot = s.find('.');
      return dot == std::string::npos ? 0 : static_cast<int>(s.size() - dot - 1);
    }
    case NumberStyle::Seconds:
      return std::fabs(a.value) < 10.0 ? 3 : 2;
    case NumberStyle::Shortest:
      return -1;
    case NumberStyle::Significant: {
      const std::string s = numberDigits(a);
      const std::size_t dot = s.find('.');
      if (dot == std::string::npos || s.find('e') != std::string::npos) return -1;
      return static_cast<int>(s.size() - dot - 1);
    }
  }
  return -1;
}

std::string numberDigits(const PhraseArg& a) {
  switch (a.style) {
    case NumberStyle::Fixed:
    case NumberStyle::Seconds:
      return fixed(a.value, numberDecimals(a));
    case NumberStyle::Brief:
      return trimmed(fixed(a.value, a.decimals));
    case NumberStyle::Shortest:
      return formatNumber(a.value);
    case NumberStyle::Significant: {
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.*g", a.decimals, a.value);
      return buf;
    }
  }
  return {};
}

std::string withUnit(std::string digits, const std::string& unit) {
  if (unit.empty()) return digits;
  return digits + (unit == "\xC2\xB0" ? "" : " ") + unit;
}

std::string fillTemplate(std::string_view text, const std::vector<std::string>& args) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '%' && i + 1 < text.size() && text[i + 1] >= '1' && text[i + 1] <= '9') {
      std::size_t k = static_cast<std::size_t>(text[i + 1] - '0'), end = i + 2;
      if (end < text.size() && text[end] >= '0' && text[end] <= '9')
        k = k * 10 + static_cast<std::size_t>(text[end++] - '0');
      if (k <= args.size()) {
        out += args[k - 1];
        i = end - 1;
        continue;
      }
    }
    out += text[i];
  }
  return out;
}

}  // namespace kjosim
