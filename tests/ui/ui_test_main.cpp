// Catch2 main for the GUI tests: one QApplication (offscreen unless told otherwise), test-mode
// standard paths and a temporary user profile folder (the GUI takes it from the engine's
// defaultProfileDirs(), not from Qt's test mode) so nothing touches the user's real settings or
// profiles. KJOSIM_TEST_LANGUAGE=de (or pseudo) runs the tests in that language, as
// `kjosim --language` would (the layout tests' German and pseudo runs).
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>

#include <QApplication>
#include <QStandardPaths>
#include <QTemporaryDir>

#include "ui/widgets/language.h"
#include "ui/window/main_window.h"

int main(int argc, char** argv) {
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
  QStandardPaths::setTestModeEnabled(true);
  QTemporaryDir user_profiles;
  if (qEnvironmentVariableIsEmpty("KJOSIM_USER_DIR"))
    qputenv("KJOSIM_USER_DIR", user_profiles.path().toLocal8Bit());
  int qt_argc = 1;  // Catch parses the real arguments
  char* qt_argv[] = {argv[0], nullptr};
  QApplication app(qt_argc, qt_argv);
  QCoreApplication::setOrganizationName("KJOSim");
  QCoreApplication::setApplicationName("kjosim-tests");
  kjosim::ui::installStyle();
  QString language = qEnvironmentVariable("KJOSIM_TEST_LANGUAGE");
  if (language.isEmpty()) language = "en";  // as kjosim starts: English with its plural forms
  if (!kjosim::ui::installLanguage(language)) return 2;
  return Catch::Session().run(argc, argv);
}
