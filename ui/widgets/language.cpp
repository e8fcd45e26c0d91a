#include "ui/widgets/language.h"

#include <QCoreApplication>
#include <QLibraryInfo>
#include <QTranslator>
#include <memory>

namespace kjosim::ui {

namespace {

QString& installed() {
  static QString code = QStringLiteral("en");
  return code;
}

/// The language's QLocale language ("pseudo" numbers as German: the decimal comma is the
/// layout's harder case).
QLocale::Language localeLanguage(const QString& code) {
  if (code == QLatin1String("de") || code == QLatin1String("pseudo")) return QLocale::German;
  return QLocale::English;
}

/// The program's translation, looked up by the context as Qt names it at run time and, failing
/// that, by its last part: tr() in kjosim::ui::ProfilePanel asks for the context
/// "kjosim::ui::ProfilePanel", while lupdate (Qt 6.4) files the class's texts under
/// "ProfilePanel" (it does not read C++17's `namespace kjosim::ui {`).
class ProgramTranslator final : public QTranslator {
 public:
  bool loadFile(const QString& file) { return inner_.load(file); }
  QString translate(const char* context, const char* source, const char* disambiguation,
                    int n) const override {
    QString text = inner_.translate(context, source, disambiguation, n);
    if (!text.isNull() || !context) return text;
    const char* last = context;
    for (const char* c = context; *c; ++c) {
      if (c[0] == ':' && c[1] == ':') last = c + 2;
    }
    return last == context ? text : inner_.translate(last, source, disambiguation, n);
  }
  bool isEmpty() const override { return inner_.isEmpty(); }

 private:
  QTranslator inner_;
};

}  // namespace

const std::vector<LanguageInfo>& languages() {
  // A new language: its i18n/kjosim_<code>.ts in KJOSIM_LANGUAGES (i18n/translations.cmake)
  // and its row here (docs/gui.md, "Languages").
  static const std::vector<LanguageInfo> list = {
      {QStringLiteral("en"), QStringLiteral("English"), false},
      {QStringLiteral("de"), QStringLiteral("Deutsch"), false},
      {QStringLiteral("pseudo"), QStringLiteral("Pseudo (development)"), true},
  };
  return list;
}

const LanguageInfo* findLanguage(const QString& code) {
  for (const LanguageInfo& l : languages()) {
    if (l.code == code) return &l;
  }
  return nullptr;
}

QString languageCodes(const QString& separator) {
  QStringList codes;
  for (const LanguageInfo& l : languages()) codes << l.code;
  return codes.join(separator);
}

QString systemLanguage() {
  const QString name = QLocale::system().name();  // "de_DE", "C"
  const QString code = name.section('_', 0, 0);
  const LanguageInfo* l = findLanguage(code);
  return l && !l->development_only ? code : QStringLiteral("en");
}

QString chooseLanguage(const QString& option, const QString& setting) {
  if (!option.isEmpty()) return option;
  if (const LanguageInfo* l = findLanguage(setting); l && !l->development_only) return setting;
  return systemLanguage();
}

QLocale numberLocale(const QString& code) {
  const QLocale::Language language = localeLanguage(code);
  const QLocale system = QLocale::system();
  // The system's own locale where it speaks the language; "C" (a script's, CI's) is English.
  if (system.language() == language ||
      (language == QLocale::English && system.language() == QLocale::C)) {
    if (system.language() == QLocale::C) return system;
    QLocale l = system;
    l.setNumberOptions(QLocale::OmitGroupSeparator | QLocale::RejectGroupSeparator);
    return l;
  }
  QLocale l(language, language == QLocale::German ? QLocale::Germany : QLocale::UnitedStates);
  l.setNumberOptions(QLocale::OmitGroupSeparator | QLocale::RejectGroupSeparator);
  return l;
}

bool installLanguage(const QString& code) {
  if (!findLanguage(code)) return false;
  // The translators live as long as the application; a second call replaces the first's.
  static std::unique_ptr<ProgramTranslator> own;
  static std::unique_ptr<QTranslator> qt;
  if (own) QCoreApplication::removeTranslator(own.get());
  if (qt) QCoreApplication::removeTranslator(qt.get());
  own.reset();
  qt.reset();
  // English too: its file holds the plural forms of the source ("1 candidate").
  own = std::make_unique<ProgramTranslator>();
  if (own->loadFile(QStringLiteral(":/i18n/kjosim_%1.qm").arg(code)))
    QCoreApplication::installTranslator(own.get());
  if (code != QLatin1String("en")) {
    // Qt's own words (dialog buttons, the file dialog), where the system ships them (Debian:
    // qt6-translations-l10n); without them those stay English.
    qt = std::make_unique<QTranslator>();
    if (qt->load(QStringLiteral("qtbase_%1").arg(code),
                 QLibraryInfo::path(QLibraryInfo::TranslationsPath)))
      QCoreApplication::installTranslator(qt.get());
  }
  QLocale::setDefault(numberLocale(code));
  installed() = code;
  return true;
}

QString installedLanguage() {
  return installed();
}

}  // namespace kjosim::ui
