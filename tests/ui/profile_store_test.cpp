// Profile saving: atomic (a failed write leaves the old file intact, no stray temporary file),
// bundled profiles and invalid profiles are refused, and what is saved reads back.
#include <catch2/catch.hpp>

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QStandardPaths>
#include <QTemporaryDir>

#include "ui/setup/profile_store.h"
#include "ui_test_support.h"

using namespace kjosim;
using namespace kjosim::ui;

namespace {
QByteArray readAll(const QString& path) {
  QFile f(path);
  return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}
}  // namespace

TEST_CASE("a saved profile reads back", "[profile_store]") {
  QTemporaryDir dir;
  ProfileDirs dirs = profileDirs();
  dirs.user = dir.path().toStdString();
  Profile p = test::defaultScenario().profile;
  p.name = "Round trip";
  p.patient.body_mass_kg = 81.5;
  const QString path = uniqueUserProfilePath(dirs, "Round trip");
  REQUIRE(path == dir.path() + "/round-trip.json");
  QString error;
  REQUIRE(saveProfile(path, p, dirs, &error));
  REQUIRE(error.isEmpty());
  Problems problems;
  const auto back = loadProfile(path.toStdString(), problems);
  REQUIRE(back);
  REQUIRE(back->name == "Round trip");
  REQUIRE(back->patient.body_mass_kg == 81.5);
  REQUIRE(uniqueUserProfilePath(dirs, "Round trip") == dir.path() + "/round-trip-2.json");
}

TEST_CASE("a failed write leaves the old profile intact", "[profile_store]") {
  QTemporaryDir dir;
  ProfileDirs dirs = profileDirs();
  dirs.user = dir.path().toStdString();
  const QString path = dir.path() + "/patient.json";
  Profile v1 = test::defaultScenario().profile;
  v1.patient.body_mass_kg = 70.0;
  QString error;
  REQUIRE(saveProfile(path, v1, dirs, &error));
  const QByteArray before = readAll(path);
  REQUIRE(before.contains("70"));

  Profile v2 = v1;
  v2.patient.body_mass_kg = 95.0;
  // The write stops after 100 bytes, as on a full disk.
  REQUIRE_FALSE(saveProfile(path, v2, dirs, &error, 100));
  REQUIRE(error.contains("write failed"));
  REQUIRE(readAll(path) == before);
  REQUIRE(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden) == QStringList{"patient.json"});

  // A target that cannot be created at all (its folder is a file): refused, nothing written.
  QFile blocker(dir.path() + "/not-a-folder");
  REQUIRE(blocker.open(QIODevice::WriteOnly));
  blocker.close();
  REQUIRE_FALSE(saveProfile(dir.path() + "/not-a-folder/p.json", v2, dirs, &error));
  REQUIRE_FALSE(error.isEmpty());
  REQUIRE(readAll(path) == before);
}

TEST_CASE("bundled and invalid profiles are not written", "[profile_store]") {
  QTemporaryDir dir;
  ProfileDirs dirs = profileDirs();
  dirs.user = dir.path().toStdString();
  const QString bundled = QString::fromStdString(dirs.bundled) + "/reference-adult.json";
  REQUIRE(QFile::exists(bundled));
  const QByteArray before = readAll(bundled);
  Profile p = test::defaultScenario().profile;
  QString error;
  REQUIRE_FALSE(saveProfile(bundled, p, dirs, &error));
  REQUIRE(error.contains("read-only"));
  REQUIRE(readAll(bundled) == before);

  p.patient.body_mass_kg = 500.0;  // outside 10..250 kg
  const QString path = dir.path() + "/heavy.json";
  REQUIRE_FALSE(saveProfile(path, p, dirs, &error));
  REQUIRE(error.contains("body_mass_kg"));
  REQUIRE_FALSE(QFile::exists(path));
}

namespace {
// Sets (or, with nullptr, unsets) an environment variable for one scope.
class EnvOverride {
 public:
  EnvOverride(const char* name, const QByteArray* value)
      : name_(name), had_(qEnvironmentVariableIsSet(name)), old_(qgetenv(name)) {
    if (value) {
      qputenv(name, *value);
    } else {
      qunsetenv(name);
    }
  }
  ~EnvOverride() {
    if (had_) {
      qputenv(name_, old_);
    } else {
      qunsetenv(name_);
    }
  }
  EnvOverride(const EnvOverride&) = delete;
  EnvOverride& operator=(const EnvOverride&) = delete;

 private:
  const char* name_;
  bool had_;
  QByteArray old_;
};
}  // namespace

TEST_CASE("the user folder is computed once, by the engine, and equals Qt's AppDataLocation",
          "[profile_store]") {
  // The GUI's folder is the engine's (the CLI's); this proves it is the one Qt gives the real
  // GUI (its names, test mode off) for each way the XDG rule can be met.
  QTemporaryDir home;
  const QByteArray home_path = home.path().toLocal8Bit();
  const QByteArray data_home = home_path + "/xdg-data";
  const EnvOverride no_user_dir("KJOSIM_USER_DIR", nullptr);
  const EnvOverride fake_home("HOME", &home_path);
  const QString app_name = QCoreApplication::applicationName();
  QCoreApplication::setApplicationName(kApplicationName);
  QCoreApplication::setOrganizationName(kOrganisationName);
  QStandardPaths::setTestModeEnabled(false);
  for (const QByteArray* xdg : {static_cast<const QByteArray*>(nullptr), &data_home}) {
    const EnvOverride xdg_data_home("XDG_DATA_HOME", xdg);
    const QString qt = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation);
    INFO("Qt: " << qt.toStdString() << ", XDG_DATA_HOME " << (xdg ? "set" : "unset"));
    CHECK(qt.startsWith(home.path()));
    CHECK(QString::fromStdString(defaultProfileDirs().user) == qt + "/profiles");
    CHECK(userProfileDir() == qt + "/profiles");
    CHECK(QString::fromStdString(profileDirs().user) == qt + "/profiles");
  }
  QStandardPaths::setTestModeEnabled(true);
  QCoreApplication::setApplicationName(app_name);
  // KJOSIM_USER_DIR overrides it, for the GUI and the CLI alike.
  const QByteArray mine = home_path + "/mine";
  const EnvOverride user_dir("KJOSIM_USER_DIR", &mine);
  CHECK(userProfileDir() == home.path() + "/mine");
  CHECK(defaultProfileDirs().user == mine.toStdString());
}
