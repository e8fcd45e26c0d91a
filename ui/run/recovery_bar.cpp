#include "ui/run/recovery_bar.h"

#include <QDesktopServices>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QRegularExpression>
#include <QUrl>

#include "ui/run/run_controller.h"

namespace kjosim::ui {

RecoveryBar::RecoveryBar(RunController* run, const ProfileDirs& dirs, QWidget* parent)
    : QFrame(parent), run_(run), dirs_(dirs) {
  setObjectName("recoveryBanner");
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(10, 4, 6, 4);
  label_ = new QLabel(this);
  label_->setWordWrap(true);
  keep_ = new QPushButton(tr("Keep as CSV"), this);
  keep_->setObjectName("recoveryKeep");
  auto* discard = new QPushButton(tr("Discard"), this);
  discard->setObjectName("recoveryDiscard");
  auto* save_as = new QPushButton(tr("Save as…"), this);
  save_as->setObjectName("recoverySaveAs");
  auto* show = new QPushButton(tr("Show in folder"), this);
  show->setObjectName("recoveryShow");
  restore_ = new QPushButton(tr("Restore setup"), this);
  restore_->setObjectName("recoveryRestore");
  restore_->setToolTip(tr("Load the patient, exercise and controller of the crashed run"));
  layout->addWidget(label_, 1);
  for (QPushButton* b : {save_as, keep_, show, restore_}) layout->addWidget(b);
  layout->addWidget(discard);

  connect(save_as, &QPushButton::clicked, this, [this] {
    if (run_->interrupted().isEmpty()) return;
    const PartialRecording& r = run_->interrupted().front();
    QString name = QStringList{r.patient, r.exercise, r.modified.toString("yyyy-MM-dd HHmm")}
                       .filter(QRegularExpression("\\S"))
                       .join(" - ");
    name.replace(QRegularExpression("[^\\w ().,-]"), "_");
    const QString path = QFileDialog::getSaveFileName(this, tr("Save the recovered recording"),
                                                      name + ".csv", tr("CSV (*.csv)"));
    QString error;
    if (path.isEmpty()) return;
    if (!run_->saveInterruptedAs(path, &error)) {
      QMessageBox::warning(this, tr("Not saved"), error);
      return;
    }
    emit message(tr("Recovered recording saved as %1").arg(path), 15000);
  });
  connect(show, &QPushButton::clicked, this, [this] {
    if (!run_->interrupted().isEmpty())
      QDesktopServices::openUrl(
          QUrl::fromLocalFile(QFileInfo(run_->interrupted().front().path).absolutePath()));
  });
  connect(restore_, &QPushButton::clicked, this, [this] {
    if (run_->interrupted().isEmpty() || run_->active()) return;
    QString error;
    const auto sc = run_->interruptedScenario(dirs_, &error);
    if (!sc) {
      QMessageBox::warning(this, tr("Setup not restored"), error);
      return;
    }
    emit restoreRequested(*sc);
  });
  connect(keep_, &QPushButton::clicked, this, [this] {
    QString kept, error;
    if (run_->keepInterrupted(&kept, &error)) {
      emit message(tr("Recovered recording kept as %1").arg(kept), 15000);
    } else {
      emit message(tr("Not kept: %1").arg(error), 15000);
    }
  });
  connect(discard, &QPushButton::clicked, this, [this] {
    QString error;
    if (!run_->discardInterrupted(&error)) emit message(tr("Not deleted: %1").arg(error), 0);
  });
  connect(run_, &RunController::interruptedChanged, this, &RecoveryBar::refresh);
  hide();
}

QString RecoveryBar::text() const {
  return run_->interrupted().isEmpty() ? QString() : label_->text();
}

void RecoveryBar::refresh() {
  if (run_->interrupted().isEmpty()) {
    hide();
    return;
  }
  const PartialRecording& r = run_->interrupted().front();
  QString text = tr("A recording from an interrupted session was found (%1, %2 rows): %3")
                     .arg(r.modified.toString("yyyy-MM-dd HH:mm"))
                     .arg(r.rows)
                     .arg(QFileInfo(r.path).fileName());
  if (!r.patient.isEmpty() || !r.exercise.isEmpty())
    text += tr(" — patient “%1”, exercise “%2”").arg(r.patient, r.exercise);
  restore_->setVisible(!r.session_path.isEmpty());
  if (!r.has_header) text += tr(" — not a readable recording (no CSV header)");
  label_->setText(text);
  keep_->setEnabled(r.has_header);
  show();
}

}  // namespace kjosim::ui
