#include "ui/protocol/protocol_files.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>

#include "engine/io/protocol_io.h"

namespace kjosim::ui {

namespace {
QStringList lines(const Problems& problems) {
  QStringList out;
  for (const Problem& p : problems) out << QString::fromStdString(p.str());
  return out;
}
}  // namespace

QList<BundledProtocol> bundledProtocols(const ProfileDirs& dirs) {
  QList<BundledProtocol> out;
  if (dirs.bundled.empty()) return out;
  const QDir dir(QString::fromStdString(dirs.bundled) + "/protocols");
  for (const QFileInfo& f : dir.entryInfoList({"*.json"}, QDir::Files, QDir::Name)) {
    Problems problems;
    const auto sc = loadProtocol(f.absoluteFilePath().toStdString(), dirs, problems);
    const QString name =
        sc && sc->protocol ? QString::fromStdString(sc->protocol->name) : f.completeBaseName();
    out.append({name, f.absoluteFilePath()});
  }
  return out;
}

std::optional<Scenario> openProtocolFile(const QString& path, const ProfileDirs& dirs,
                                         QStringList* problems) {
  Problems found;
  auto sc = loadProtocol(path.toStdString(), dirs, found);
  if (problems) *problems = lines(found);
  if (!sc || !found.empty()) return std::nullopt;
  return sc;
}

bool saveProtocolFile(const QString& path, const Scenario& scenario, QString* error) {
  std::string why;
  if (writeFileAtomically(path.toStdString(), protocolToJson(scenario), &why)) return true;
  if (error) *error = QString::fromStdString(why);
  return false;
}

QStringList motionFileKneeColumns(const QString& path, QString* error) {
  Problems problems;
  const auto text = readTextFile(path.toStdString(), problems);
  QStringList out;
  if (text) {
    for (const std::string& c : motionKneeColumns(*text)) out << QString::fromStdString(c);
  }
  if (error) {
    *error = !problems.empty() ? lines(problems).join("\n")
             : out.isEmpty()   ? QCoreApplication::translate(
                                     "ProtocolFiles", "no knee_angle column in the header of %1")
                                   .arg(path)
                             : QString();
  }
  return out;
}

std::optional<MotionImport> importMotionFile(const QString& path, const QString& column, bool clip,
                                             QStringList* problems) {
  MotionImportOptions options;
  options.column = column.toStdString();
  options.clip = clip;
  Problems found;
  auto imported = loadMotionFile(path.toStdString(), options, found);
  if (problems) *problems = lines(found);
  if (!found.empty()) return std::nullopt;
  return imported;
}

}  // namespace kjosim::ui
