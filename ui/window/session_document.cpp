#include "ui/window/session_document.h"

#include <QAction>
#include <QFileInfo>
#include <QMainWindow>
#include <QMenu>
#include <QMessageBox>
#include <QPushButton>
#include <QSettings>

#include "ui/window/window_chrome.h"

namespace kjosim::ui {

namespace {

const char* const kKeys[] = {"recent/sessions", "recent/profiles", "recent/exercises"};
const char* const kTitles[] = {QT_TRANSLATE_NOOP("SessionDocument", "Sessions"),
                               QT_TRANSLATE_NOOP("SessionDocument", "Profiles"),
                               QT_TRANSLATE_NOOP("SessionDocument", "Exercises")};

int index(SessionDocument::Kind kind) {
  return static_cast<int>(kind);
}

}  // namespace

SessionDocument::SessionDocument(QMainWindow* window, bool remember, QObject* parent)
    : QObject(parent), window_(window), remember_(remember) {
  menu_ = new QMenu(tr("Open re&cent"), window);
  menu_->setObjectName("recentMenu");
  if (remember_) {
    const auto s = openSettings();
    for (int k = 0; k < 3; ++k) recent_[k] = s->value(kKeys[k]).toStringList();
  }
  connect(menu_, &QMenu::aboutToShow, this, &SessionDocument::rebuildMenu);
  rebuildMenu();
  updateTitle();
}

void SessionDocument::setFile(const QString& path) {
  file_ = path.isEmpty() ? QString() : QFileInfo(path).absoluteFilePath();
  updateTitle();
}

void SessionDocument::setModified(bool modified) {
  modified_ = modified;
  window_->setWindowModified(modified);
}

void SessionDocument::updateTitle() {
  // "[*]" is where Qt shows the modified mark ("*") while windowModified is set.
  window_->setWindowFilePath(file_);
  window_->setWindowTitle(file_.isEmpty() ? tr("Untitled session[*] — KJO Sim")
                                          : tr("%1[*] — KJO Sim").arg(QFileInfo(file_).fileName()));
  window_->setWindowModified(modified_);
}

void SessionDocument::addRecent(Kind kind, const QString& path) {
  if (path.isEmpty()) return;
  const QString abs = QFileInfo(path).absoluteFilePath();
  QStringList& list = recent_[index(kind)];
  list.removeAll(abs);
  list.prepend(abs);
  while (list.size() > kMaxRecent) list.removeLast();
  store(kind);
  rebuildMenu();
}

QStringList SessionDocument::recent(Kind kind) const {
  return recent_[index(kind)];
}

void SessionDocument::store(Kind kind) {
  if (!remember_ || read_only_) return;
  openSettings()->setValue(kKeys[index(kind)], recent_[index(kind)]);
}

void SessionDocument::rebuildMenu() {
  menu_->clear();
  bool any = false;
  for (int k = 0; k < 3; ++k) {
    QStringList& list = recent_[k];
    const qsizetype before = list.size();
    list.erase(std::remove_if(list.begin(), list.end(),
                              [](const QString& p) { return !QFileInfo::exists(p); }),
               list.end());
    if (list.size() != before) store(static_cast<Kind>(k));
    if (list.isEmpty()) continue;
    menu_->addSection(tr(kTitles[k]));
    for (int i = 0; i < list.size(); ++i) {
      const QString path = list[i];
      // &1 … &8: the first sessions get keyboard accelerators.
      QString text = QFileInfo(path).fileName();
      if (k == 0 && i < 9) text = QString("&%1  %2").arg(i + 1).arg(text);
      QAction* a = menu_->addAction(text);
      a->setToolTip(path);
      a->setStatusTip(path);
      a->setData(path);
      connect(a, &QAction::triggered, this,
              [this, k, path] { emit openRecent(static_cast<Kind>(k), path); });
    }
    any = true;
  }
  if (!any) menu_->addAction(tr("No recent files"))->setEnabled(false);
  menu_->setToolTipsVisible(true);
}

QString SessionDocument::unsavedWords() const {
  return file_.isEmpty() ? tr("The setup has changes that are not saved in a session.")
                         : tr("%1 has unsaved changes.").arg(QFileInfo(file_).fileName());
}

SessionDocument::CloseAnswer SessionDocument::askBeforeReplace(const QString& what) {
  if (!modified_) return CloseAnswer::Close;
  QMessageBox box(window_);
  box.setObjectName("askBeforeReplace");
  box.setIcon(QMessageBox::Warning);
  box.setWindowTitle(tr("Open %1?").arg(what));
  box.setText(unsavedWords());
  // Said because it is so: opening resets the edit history (Ctrl+Z cannot bring the edits back).
  box.setInformativeText(tr("Opening %1 replaces the setup, and Edit > Undo cannot bring "
                            "these changes back. Save the session first?")
                             .arg(what));
  box.setStandardButtons(QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
  box.setDefaultButton(QMessageBox::Save);
  box.button(QMessageBox::Discard)->setText(tr("Open without saving"));
  return answerOf(box.exec());
}

SessionDocument::CloseAnswer SessionDocument::answerOf(int button) {
  switch (button) {
    case QMessageBox::Save:
      return CloseAnswer::Save;
    case QMessageBox::Discard:
      return CloseAnswer::Close;
    default:
      return CloseAnswer::Cancel;
  }
}

SessionDocument::CloseAnswer SessionDocument::askBeforeClose(bool paused, double paused_at_s) {
  if (!modified_ && !paused) return CloseAnswer::Close;
  QMessageBox box(window_);
  box.setObjectName("askBeforeClose");
  box.setIcon(QMessageBox::Warning);
  box.setWindowTitle(tr("Quit KJO Sim?"));
  QStringList why;
  if (modified_) why << unsavedWords();
  if (paused) {
    why << tr("A run is paused at t = %L1 s; quitting ends it (its recording is deleted "
              "unless exported).")
               .arg(paused_at_s, 0, 'f', 3);
  }
  box.setText(why.join("\n"));
  if (modified_) {
    box.setInformativeText(tr("Save the session before quitting?"));
    box.setStandardButtons(QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
    box.setDefaultButton(QMessageBox::Save);
    box.button(QMessageBox::Discard)->setText(tr("Quit without saving"));
  } else {
    box.setStandardButtons(QMessageBox::Discard | QMessageBox::Cancel);
    box.button(QMessageBox::Discard)->setText(tr("End the run and quit"));
    box.setDefaultButton(QMessageBox::Cancel);
  }
  return answerOf(box.exec());
}

}  // namespace kjosim::ui
