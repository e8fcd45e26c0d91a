#include "ui/protocol/motion_import_dialog.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QFileInfo>
#include <QFormLayout>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>

#include "ui/protocol/protocol_files.h"

namespace kjosim::ui {

QString MotionImportDialog::conventionText() {
  return tr(
      "OpenSim's gait models count knee flexion negative (knee_angle_r runs from about −120° "
      "to 10°). KJO Sim counts 0° = knee extended and flexion positive, so the imported angle "
      "is negated: −60° in the file is 60° of flexion here.");
}

MotionImportDialog::MotionImportDialog(const QString& path, QWidget* parent)
    : QDialog(parent), path_(path) {
  setWindowTitle(tr("Import an OpenSim motion"));
  setObjectName("motionImportDialog");
  auto* layout = new QVBoxLayout(this);
  auto* file = new QLabel("<b>" + QFileInfo(path).fileName().toHtmlEscaped() + "</b>", this);
  layout->addWidget(file);
  auto* convention = new QLabel(conventionText(), this);
  convention->setObjectName("motionConvention");
  convention->setWordWrap(true);
  layout->addWidget(convention);
  auto* form = new QFormLayout();
  column_ = new QComboBox(this);
  column_->setObjectName("motionColumn");
  QString error;
  column_->addItems(motionFileKneeColumns(path, &error));
  form->addRow(tr("Knee column"), column_);
  clip_ = new QCheckBox(tr("Clip samples outside 0–120° (else refuse the file)"), this);
  form->addRow(QString(), clip_);
  layout->addLayout(form);
  problems_ = new QLabel(error, this);
  problems_->setObjectName("motionProblems");
  problems_->setWordWrap(true);
  problems_->setStyleSheet("color: #B03A00;");
  problems_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  layout->addWidget(problems_);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  buttons->button(QDialogButtonBox::Ok)->setText(tr("Import"));
  buttons->button(QDialogButtonBox::Ok)->setEnabled(hasColumns());
  connect(buttons, &QDialogButtonBox::accepted, this, &MotionImportDialog::tryImport);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  layout->addWidget(buttons);
  setMinimumWidth(420);
}

bool MotionImportDialog::hasColumns() const {
  return column_->count() > 0;
}

QString MotionImportDialog::problemText() const {
  return problems_->text();
}

void MotionImportDialog::tryImport() {
  QStringList problems;
  imported_ = importMotionFile(path_, column_->currentText(), clip_->isChecked(), &problems);
  if (!imported_) {
    problems_->setText(problems.join("\n"));
    return;
  }
  accept();
}

}  // namespace kjosim::ui
