// The language (docs/gui.md, "Languages"): the choice between --language, the setting and the
// system locale; numbers typed and shown in the language's format while the session file stays
// "C" (a German user types "1,5" into a gain: 1.5 in the scenario and in the file); every field
// label and help text of the forms has its entry for translation.
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLineEdit>
#include <QTest>

#include "ui/setup/controller_panel.h"
#include "ui/setup/field_form.h"
#include "ui/widgets/language.h"
#include "ui_test_support.h"

using namespace kjosim;
using namespace kjosim::ui;
using namespace kjosim::ui::test;

namespace {

/// Installs `code` for the scope, then the language the tests run in again.
struct LanguageScope {
  explicit LanguageScope(const QString& code) : before(installedLanguage()) {
    REQUIRE(installLanguage(code));
  }
  ~LanguageScope() { installLanguage(before); }
  QString before;
};

}  // namespace

TEST_CASE("--language, then the setting, then the system locale choose the language",
          "[language]") {
  CHECK(chooseLanguage("de", "en") == "de");
  CHECK(chooseLanguage("", "de") == "de");
  CHECK(chooseLanguage("", "") == systemLanguage());
  CHECK(chooseLanguage("", "xx") == systemLanguage());      // a setting no longer there
  CHECK(chooseLanguage("", "pseudo") == systemLanguage());  // development only: --language
  CHECK(chooseLanguage("xx", "de") == "xx");  // refused by installLanguage, named by main()
  CHECK_FALSE(installLanguage("xx"));
  CHECK(languageCodes() == "en, de, pseudo");
  for (const LanguageInfo& l : languages()) {
    INFO(l.code.toStdString());
    CHECK((l.code == "en" || QFile::exists(":/i18n/kjosim_" + l.code + ".qm")));
  }
}

TEST_CASE("in German a gain typed as 1,5 is 1.5, shown as 1,5 and saved as 1.5", "[language]") {
  const LanguageScope german("de");
  CHECK(QLocale().decimalPoint() == ",");
  ShownWindow shown(QSize(1280, 800));
  MainWindow& w = shown.window;
  REQUIRE(QTest::qWaitForWindowExposed(&w));
  w.activateWindow();
  w.showTab("controller");
  auto* rho = qobject_cast<QLineEdit*>(w.controllerPanel()->controllerForm()->editor("rho"));
  REQUIRE(rho);
  REQUIRE(w.scenario().controller.rho != 1.5);
  rho->setFocus(Qt::MouseFocusReason);
  QTest::keyClick(rho, Qt::Key_A, Qt::ControlModifier);
  QTest::keyClicks(rho, "1,5");
  QTest::keyClick(rho, Qt::Key_Return);
  QCoreApplication::processEvents();
  CHECK(w.scenario().controller.rho == 1.5);

  const QString file = shown.dir.path() + "/german.json";
  QString error;
  REQUIRE(w.saveSessionFile(file, &error));
  QFile f(file);
  REQUIRE(f.open(QIODevice::ReadOnly));
  const QByteArray bytes = f.readAll();
  const QJsonObject controller = QJsonDocument::fromJson(bytes).object()["controller"].toObject();
  CHECK(controller["rho"].toDouble() == 1.5);
  CHECK(bytes.contains("\"rho\": 1.5"));

  // Read back, the form writes the number in German again.
  ShownWindow again(QSize(1280, 800));
  REQUIRE(again.window.loadSessionFile(file, &error));
  auto* shown_rho =
      qobject_cast<QLineEdit*>(again.window.controllerPanel()->controllerForm()->editor("rho"));
  REQUIRE(shown_rho);
  CHECK(shown_rho->text() == "1,5");
}

TEST_CASE("a class's texts are found by its name with or without the namespace", "[language]") {
  // lupdate files tr() of kjosim::ui::X under "X"; Qt asks for "kjosim::ui::X".
  const LanguageScope german("de");
  CHECK(QCoreApplication::translate("kjosim::ui::ReportPainter", "page %1 of %2") ==
        "Seite %1 von %2");
  CHECK(QCoreApplication::translate("kjosim::ui::WindowChrome", "&View") == "&Ansicht");
}
