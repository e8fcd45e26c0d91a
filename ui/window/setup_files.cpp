#include "ui/window/setup_files.h"

#include <QAction>
#include <QFileDialog>
#include <QFileInfo>
#include <QKeySequence>
#include <QMessageBox>

#include "ui/run/run_controller.h"
#include "ui/setup/edit_history.h"
#include "ui/setup/profile_panel.h"
#include "ui/setup/profile_store.h"
#include "ui/setup/scenario_model.h"
#include "ui/setup/scenario_views.h"
#include "ui/setup/trajectory_panel.h"
#include "ui/window/session_document.h"

namespace kjosim::ui {

SetupFiles::SetupFiles(const Parts& parts, const ProfileDirs& dirs, QObject* parent)
    : QObject(parent), p_(parts), dirs_(dirs) {
  open_ = new QAction(tr("&Open session…"), p_.window);
  open_->setShortcut(QKeySequence::Open);
  save_ = new QAction(tr("&Save session…"), p_.window);
  save_->setShortcut(QKeySequence::Save);
  connect(open_, &QAction::triggered, this, [this] {
    if (!confirmReplace()) return;
    const QString path = QFileDialog::getOpenFileName(p_.window, tr("Open session"), QString(),
                                                      tr("Session (*.json)"));
    QString error;
    if (!path.isEmpty() && !loadSessionFile(path, &error))
      QMessageBox::warning(p_.window, tr("Session not loaded"), error);
  });
  // Save writes the session's own file when there is one; Save as always asks for a name.
  save_as_ = new QAction(tr("Save session &as…"), p_.window);
  save_as_->setShortcut(QKeySequence::SaveAs);
  for (QAction* a : {save_, save_as_}) {
    connect(a, &QAction::triggered, this, [this, as = a == save_as_] {
      if (p_.model->scenario().protocol) {  // refused before a file is picked (saveSessionFile)
        QString why;
        saveSessionFile(QString(), &why);
        QMessageBox::warning(p_.window, tr("Session not saved"), why);
        return;
      }
      const QString path =
          !as && !p_.document->file().isEmpty()
              ? p_.document->file()
              : QFileDialog::getSaveFileName(p_.window, tr("Save session"), "session.json",
                                             tr("Session (*.json)"));
      QString error;
      if (!path.isEmpty() && !saveSessionFile(path, &error))
        QMessageBox::warning(p_.window, tr("Session not saved"), error);
    });
  }
  save_run_ = new QAction(tr("Save run as sessio&n…"), p_.window);
  connect(save_run_, &QAction::triggered, this, [this] {
    const QString path = QFileDialog::getSaveFileName(p_.window, tr("Save run as session"),
                                                      "run.json", tr("Session (*.json)"));
    QString error;
    if (!path.isEmpty() && !p_.run->saveRunAsSession(path, &error))
      QMessageBox::warning(p_.window, tr("Session not saved"), error);
  });
  export_csv_ = new QAction(tr("&Export run as CSV…"), p_.window);
  export_csv_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_E));
  connect(export_csv_, &QAction::triggered, this, [this] {
    const QString path = QFileDialog::getSaveFileName(  // the GUI shows degrees, the CSV is SI
        p_.window, tr("Export run (SI units: angles in rad, velocities in rad/s)"), "run.csv",
        tr("CSV, SI units: angles in rad (*.csv)"));
    QString error;
    if (!path.isEmpty() && !exportCsv(path, &error))
      QMessageBox::warning(p_.window, tr("Not exported"), error);
  });
  connect(p_.document, &SessionDocument::openRecent, this,
          [this](SessionDocument::Kind k, const QString& path) {
            openRecent(static_cast<int>(k), path);
          });
  connect(p_.profile, &ProfilePanel::profileChosen, this, [this](const QString& path) {
    p_.document->addRecent(SessionDocument::Kind::Profile, path);
  });
  connect(p_.trajectory, &TrajectoryPanel::fileLoaded, this, [this](const QString& path) {
    p_.document->addRecent(SessionDocument::Kind::Exercise, path);
  });
}

void SetupFiles::openRecent(int kind, const QString& path) {
  QString error;
  bool ok = false;
  if (static_cast<SessionDocument::Kind>(kind) == SessionDocument::Kind::Session) {
    if (!confirmReplace()) return;
    ok = loadSessionFile(path, &error);
  } else if (p_.run->active()) {
    error = tr("A run is active: stop it to change the patient or the exercise.");
  } else if (static_cast<SessionDocument::Kind>(kind) == SessionDocument::Kind::Profile) {
    ok = selectProfile(path, &error);
  } else {
    ok = loadTrajectoryFile(path, &error);
  }
  if (!ok) QMessageBox::warning(p_.window, tr("Not opened"), error);
}

bool SetupFiles::selectProfile(const QString& name_or_path, QString* error) {
  if (p_.profile->selectProfile(name_or_path)) {
    p_.document->addRecent(SessionDocument::Kind::Profile, p_.profile->currentPath());
    return true;
  }
  Problems problems;
  std::string resolved;
  const auto p = resolveProfile(name_or_path.toStdString(), dirs_, problems, &resolved);
  if (!p) {
    if (error)
      *error = problems.empty() ? tr("unknown profile %1").arg(name_or_path)
                                : QString::fromStdString(problems.front().str());
    return false;
  }
  p_.profile->setProfile(*p, QString::fromStdString(resolved),
                         tr("Profile file: %1").arg(QString::fromStdString(resolved)));
  p_.document->addRecent(SessionDocument::Kind::Profile, QString::fromStdString(resolved));
  return true;
}

bool SetupFiles::loadTrajectoryFile(const QString& path, QString* error) {
  const QString err = p_.trajectory->loadFile(path);
  if (error) *error = err;
  return err.isEmpty();
}

bool SetupFiles::loadSessionFile(const QString& path, QString* error) {
  Problems problems;
  const auto sc = loadSession(path.toStdString(), dirs_, problems);
  if (!sc) {
    QStringList lines;
    for (const auto& p : problems) lines << QString::fromStdString(p.str());
    if (error) *error = lines.join("\n");
    return false;
  }
  p_.views->show(*sc, tr("From session %1 (use Save as to keep the profile)").arg(path));
  p_.history->reset();
  p_.document->setFile(path);
  p_.document->addRecent(SessionDocument::Kind::Session, path);
  // A session is a setup: what was computed from one is not in it, and the user should not
  // look for it (docs/gui.md "Sessions keep the setup, not its results").
  emit message(tr("Setup restored from %1. Verdict, rehearsal and tuning are not stored in a "
                  "session: press Start (or Rehearse, Tune) to get them.")
                   .arg(QFileInfo(path).fileName()),
               20000);
  return true;
}

bool SetupFiles::saveSessionFile(const QString& path, QString* error) {
  // A session file holds one exercise: written from a protocol's setup it would keep the first
  // block's exercise for the whole session's length and lose the blocks, silently.
  if (p_.model->scenario().protocol) {
    if (error)
      *error =
          tr("Not saved as a session: this setup runs a protocol, and a session file keeps one "
             "exercise. File > Save protocol as… keeps the blocks with the profile, controller "
             "and run (or untick Run this protocol to save the exercise alone).");
    return false;
  }
  if (!p_.model->valid()) {
    if (error)
      *error = tr("Not saved: the scenario is not valid (%1)").arg(p_.model->problems().front());
    return false;
  }
  if (!writeFileMakingDirs(path, QByteArray::fromStdString(sessionToJson(p_.model->scenario())),
                           error))
    return false;
  p_.history->markSaved();
  p_.document->setFile(path);
  p_.document->addRecent(SessionDocument::Kind::Session, path);
  emit message(tr("Session saved: %1  (kjosim-cli run --session accepts it)").arg(path), 8000);
  return true;
}

bool SetupFiles::confirmClose() {
  p_.history->flush();
  const bool paused = p_.run->state() == EngineBridge::State::Paused;
  return followAnswer(p_.document->askBeforeClose(paused, p_.run->bridge().simTime_s()));
}

bool SetupFiles::confirmReplace() {
  if (p_.run->active()) {
    QMessageBox::warning(p_.window, tr("Not opened"),
                         tr("A run is active: stop it to open another session."));
    return false;
  }
  if (!confirm_) return true;
  p_.history->flush();
  return followAnswer(p_.document->askBeforeReplace(tr("another session")));
}

bool SetupFiles::followAnswer(SessionDocument::CloseAnswer answer) {
  switch (answer) {
    case SessionDocument::CloseAnswer::Cancel:
      return false;
    case SessionDocument::CloseAnswer::Close:
      return true;
    case SessionDocument::CloseAnswer::Save:
      break;
  }
  // Save: the session's own file, else a name asked for; not leaving unless it was written.
  QString path = p_.document->file();
  if (path.isEmpty())
    path = QFileDialog::getSaveFileName(p_.window, tr("Save session"), "session.json",
                                        tr("Session (*.json)"));
  QString error;
  if (path.isEmpty()) return false;
  if (saveSessionFile(path, &error)) return true;
  QMessageBox::warning(p_.window, tr("Session not saved"), error);
  return false;
}

bool SetupFiles::exportCsv(const QString& path, QString* error) {
  if (!p_.run->exportCsv(path, error)) return false;
  emit message(tr("Exported the full-rate run (SI units, rad) to %1").arg(path), 8000);
  return true;
}

}  // namespace kjosim::ui
