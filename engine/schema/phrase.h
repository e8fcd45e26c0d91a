// A sentence for people with its values kept apart: a template that is the English sentence
// with %1 ... %n, and its arguments (plain text, a number with how it is written and its unit,
// a count with its plural, or a nested phrase). english() writes the engine's English (the CLI,
// the files, the tests); the GUI writes the same phrase in the window's language by looking the
// template up (ui/widgets/phrase_text.h), so the engine needs no Qt to make a translatable text.
//
// Plain values; any thread.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace kjosim {

/// How a number is written (in English: "C" digits, a point for the decimals).
enum class NumberStyle {
  Fixed,        // exactly `decimals` decimals: "2.41"
  Brief,        // up to `decimals` decimals, trailing zeros dropped: "6.4", "5"
  Seconds,      // 3 decimals below 10 (in magnitude), else 2: "2.410", "12.50"
  Shortest,     // the shortest form that reads back exactly (formatNumber): "0.01", "1e+20"
  Significant,  // `decimals` significant digits, printf's %g: "0.00523", "112", "1.5e+03"
};

struct Phrase;

struct PhraseArg {
  enum class Kind { Text, Number, Count, Nested };
  Kind kind = Kind::Text;
  std::string text;  // Text: shown as it is (a name); Count: its template with %n ("%n times")
  std::string one;   // Count: the English for n = 1 ("once")
  double value = 0.0;
  NumberStyle style = NumberStyle::Fixed;
  int decimals = 0;
  std::string unit;  // after the number with a space ("s", "A", "%"); "°" without one
  long long count = 0;
  std::shared_ptr<const Phrase> nested;
};

struct Phrase {
  std::string id;  // the template: the English sentence with %1 ... %n
  std::vector<PhraseArg> args;

  bool empty() const { return id.empty(); }
  /// The English text: each %k replaced by args[k-1] written in English.
  std::string english() const;
};

PhraseArg textArg(std::string text);
PhraseArg numberArg(double value, NumberStyle style, int decimals, std::string unit = {});
/// A time: Seconds with the unit "s" ("2.410 s").
PhraseArg secondsArg(double t_s);
/// A count: `id` holds %n ("%n times"), `one` is the English for 1 ("once").
PhraseArg countArg(long long n, std::string id, std::string one);
PhraseArg phraseArg(Phrase nested);

/// The number's digits in English, without its unit ("2.410").
std::string numberDigits(const PhraseArg& number);
/// How many decimals numberDigits() writes (Shortest: -1, as many as it needs).
int numberDecimals(const PhraseArg& number);
/// The number with its unit, from digits written by the caller (the GUI's locale).
std::string withUnit(std::string digits, const std::string& unit);

/// Replaces each %1 ... %99 of `text` by its argument (a missing one stays as it is); one pass,
/// so an argument that holds "%2" is not replaced again.
std::string fillTemplate(std::string_view text, const std::vector<std::string>& args);

/// The phrase an English text was written from, for a text kept without its phrase (a file read
/// back, a message the engine builds as a string): the template of `templates` that matches
/// `text` with the most words of its own (a template without a %k matches only itself), its
/// arguments recovered: one that is itself a listed text becomes a nested phrase, a list of such
/// texts joined by ", " or "; " a nested list, a number with its unit ("0.145 deg") a number
/// written as it was, anything else text. english() of the result is `text` byte for byte.
/// nullopt when no template matches.
std::optional<Phrase> phraseFromText(std::string_view text,
                                     const std::vector<std::string_view>& templates);

/// Calls f(template) for the phrase and every phrase nested in it, and for each count's id.
template <class F>
void forEachTemplate(const Phrase& p, F&& f) {
  f(p.id);
  for (const PhraseArg& a : p.args) {
    if (a.kind == PhraseArg::Kind::Count) f(a.text);
    if (a.kind == PhraseArg::Kind::Nested && a.nested) forEachTemplate(*a.nested, f);
  }
}

}  // namespace kjosim
