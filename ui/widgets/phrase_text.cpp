#include "ui/widgets/phrase_text.h"

#include <QCoreApplication>
#include <QLocale>
#include <optional>
#include <string>

#include "ui/widgets/qt_text.h"

namespace kjosim::ui {

namespace {

/// The engine's digits ("-2.410") in the locale's symbols: its decimal point, minus sign and
/// digits. The decimals stay the engine's, so English reads exactly as the CLI writes.
QString localDigits(const std::string& digits) {
  const QLocale locale;
  const QString zero = locale.zeroDigit();
  QString out;
  for (const char c : digits) {
    if (c == '.') {
      out += locale.decimalPoint();
    } else if (c == '-') {
      out += locale.negativeSign();
    } else if (c >= '0' && c <= '9' && zero != QLatin1String("0")) {
      out += QString(QChar(zero.at(0).unicode() + (c - '0')));
    } else {
      out += QLatin1Char(c);
    }
  }
  return out;
}

}  // namespace

QString localArg(const PhraseArg& a) {
  switch (a.kind) {
    case PhraseArg::Kind::Text:
      return qs(a.text);
    case PhraseArg::Kind::Number:
      return qs(withUnit(localDigits(numberDigits(a)).toStdString(), a.unit));
    case PhraseArg::Kind::Count:
      return QCoreApplication::translate(kPhraseContext, a.text.c_str(), nullptr,
                                         static_cast<int>(a.count));
    case PhraseArg::Kind::Nested:
      return a.nested ? localText(*a.nested, a.nested->english()) : QString();
  }
  return {};
}

QString engineText(const std::string& english, const std::vector<std::string_view>& templates) {
  const std::optional<Phrase> p = phraseFromText(english, templates);
  return p ? localText(*p, english) : qs(english);
}

QString localVerdictWords(VerdictLevel level) {
  return QCoreApplication::translate(kPhraseContext, std::string(verdictWords(level)).c_str());
}

QString localText(const Phrase& phrase, const std::string& english) {
  if (phrase.empty()) return qs(english);
  std::vector<std::string> args;
  args.reserve(phrase.args.size());
  for (const PhraseArg& a : phrase.args) args.push_back(localArg(a).toStdString());
  // The engine's one filling of a template, on the translation's UTF-8.
  const QString translated = QCoreApplication::translate(kPhraseContext, phrase.id.c_str());
  return qs(fillTemplate(translated.toStdString(), args));
}

}  // namespace kjosim::ui
