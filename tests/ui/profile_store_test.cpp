// Profile saving: atomic (a failed write leaves the old file intact, no stray temporary file),
// bundled profiles and invalid profiles are refused, and what is saved reads back.
#include <catch2/catch.hpp>

#include <QDir>
#include <QFile>
#include <QTemporaryDir>

#include "kjosim/ui/profile_store.h"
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
