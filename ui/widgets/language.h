// The program's language: which translations there are, which one a start uses (the
// --language option, else the View > Language setting, else the system locale) and installing
// it: the program's translation, Qt's own (dialog buttons) when the system has it, and the
// locale numbers are shown and typed in. Files, the CLI, JSON and CSV do not use it: they stay
// in the "C" format whatever the language (engine/io writes them without Qt).
//
// Main (UI) thread only; installLanguage() before the first window is built, because the
// widgets take their words when they are made (a change applies at the next start).
#pragma once

#include <QLocale>
#include <QString>
#include <QStringList>
#include <vector>

namespace kjosim::ui {

struct LanguageInfo {
  QString code;                   // what --language and the setting take: "en", "de", "pseudo"
  QString native_name;            // the menu's word for it, in that language ("Deutsch")
  bool development_only = false;  // the pseudo locale: not in the menu, only --language
};

/// Every language there is, English (the source text) first.
const std::vector<LanguageInfo>& languages();
/// The entry of `code`, or nullptr when there is none.
const LanguageInfo* findLanguage(const QString& code);
/// The codes, joined by `separator` ("en, de, pseudo"): what a refusal names.
QString languageCodes(const QString& separator = QStringLiteral(", "));
/// The language of the system locale when there is a translation for it, else "en".
QString systemLanguage();
/// The language a start uses: `option` (--language) when given, else `setting` when it names
/// a language, else systemLanguage().
QString chooseLanguage(const QString& option, const QString& setting);
/// The setting's key in the settings file ("" or missing: follow the system).
inline constexpr const char* kLanguageSettingKey = "ui/language";

/// The locale numbers are shown and typed in for `code`: the system locale when it speaks that
/// language (de_AT keeps its own), else the language's main country; never group separators
/// (a German "1.500" would be read as fifteen hundred) and none accepted in typing.
QLocale numberLocale(const QString& code);
/// Installs the translations of `code` on the application and sets QLocale's default to
/// numberLocale(code). False (nothing changed) for an unknown code.
bool installLanguage(const QString& code);
/// The code installLanguage() last installed ("en" before any).
QString installedLanguage();

}  // namespace kjosim::ui
