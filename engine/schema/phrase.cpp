#include "engine/schema/phrase.h"

#include <cmath>
#include <cstdio>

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
}  // namespace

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
