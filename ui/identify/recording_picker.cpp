#include "ui/identify/recording_picker.h"

#include <QComboBox>
#include <QCoreApplication>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QVBoxLayout>

#include "engine/io/recorder.h"
#include "ui/widgets/qt_text.h"

namespace kjosim::ui {

namespace {

QString problemsText(const Problems& problems) {
  QStringList lines;
  for (const Problem& p : problems) lines << qs(p.str());
  return lines.isEmpty()
             ? QCoreApplication::translate("RecordingPicker", "The file could not be read.")
             : lines.join('\n');
}

/// The first column whose name contains one of `hints` (lower case), or -1.
int guessColumn(const QStringList& columns, const QStringList& hints) {
  for (const QString& hint : hints) {
    for (int c = 0; c < columns.size(); ++c) {
      if (columns[c].toLower().contains(hint)) return c;
    }
  }
  return -1;
}

}  // namespace

CsvHeader readCsvHeader(const QString& path) {
  CsvHeader h;
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly)) {
    h.problem = QCoreApplication::translate("RecordingPicker", "%1: cannot be opened (%2)")
                    .arg(path, file.errorString());
    return h;
  }
  // The header is among the first lines; a file of a single enormous line has none worth reading.
  for (int n = 0; n < 1000 && !file.atEnd(); ++n) {
    QByteArray line = file.readLine(64 * 1024);
    while (line.endsWith('\n') || line.endsWith('\r')) line.chop(1);
    const QString text = QString::fromUtf8(line);
    if (text.trimmed().isEmpty() || text.trimmed().startsWith('#')) continue;
    for (QString c : text.split(',')) {
      c = c.trimmed();
      if (c.startsWith('"') && c.endsWith('"') && c.size() >= 2) c = c.mid(1, c.size() - 2);
      h.columns << c;
    }
    const bool has_angle = h.columns.contains("theta_meas_rad") || h.columns.contains("theta_rad");
    h.run_csv = isRunCsvHeader(line.toStdString() + "\n") ||
                (h.columns.contains("t_s") && has_angle && h.columns.contains("current_A"));
    return h;
  }
  h.problem = QCoreApplication::translate(
                  "RecordingPicker",
                  "%1: has no header line (expected column names, e.g. t_s,theta_rad,current_A)")
                  .arg(path);
  return h;
}

RecordingPicker::RecordingPicker(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  auto* file_row = new QHBoxLayout();
  auto* file_label = new QLabel(tr("Recording"), this);
  path_ = new QLineEdit(this);
  path_->setObjectName("recordingPath");
  path_->setPlaceholderText(tr("a CSV file: the run CSV of KJO Sim or any CSV with a header"));
  file_label->setBuddy(path_);
  browse_ = new QPushButton(tr("Browse…"), this);
  browse_->setObjectName("recordingBrowse");
  open_ = new QPushButton(tr("Open"), this);
  open_->setObjectName("recordingOpen");
  file_row->addWidget(file_label);
  file_row->addWidget(path_, 1);
  file_row->addWidget(browse_);
  file_row->addWidget(open_);
  layout->addLayout(file_row);

  // The columns of a CSV that is not the run CSV, named from its header.
  columns_box_ = new QWidget(this);
  auto* columns = new QHBoxLayout(columns_box_);
  columns->setContentsMargins(0, 0, 0, 0);
  auto addCombo = [this, columns](const QString& label, const QString& name) {
    auto* l = new QLabel(label, columns_box_);
    auto* combo = new QComboBox(columns_box_);
    combo->setObjectName(name);
    combo->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    combo->setMinimumContentsLength(8);
    l->setBuddy(combo);
    columns->addWidget(l);
    columns->addWidget(combo, 1);
    return combo;
  };
  time_ = addCombo(tr("Time (s)"), "columnTime");
  theta_ = addCombo(tr("Angle"), "columnTheta");
  unit_ = new QComboBox(columns_box_);
  unit_->setObjectName("columnThetaUnit");
  unit_->addItem("rad", static_cast<int>(AngleUnit::Radian));
  unit_->addItem(QString::fromUtf8("°"), static_cast<int>(AngleUnit::Degree));
  unit_->setToolTip(tr("The unit of the angle column"));
  columns->addWidget(unit_);
  current_ = addCombo(tr("Current (A)"), "columnCurrent");
  read_ = new QPushButton(tr("Read"), columns_box_);
  read_->setObjectName("recordingRead");
  read_->setToolTip(tr("Read the recording with these columns"));
  columns->addWidget(read_);
  layout->addWidget(columns_box_);
  columns_box_->hide();

  status_ = new QLabel(this);
  status_->setObjectName("recordingStatus");
  status_->setWordWrap(true);
  status_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  layout->addWidget(status_);

  connect(open_, &QPushButton::clicked, this, &RecordingPicker::onOpen);
  connect(path_, &QLineEdit::returnPressed, this, &RecordingPicker::onOpen);
  connect(read_, &QPushButton::clicked, this, &RecordingPicker::onRead);
  connect(browse_, &QPushButton::clicked, this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, tr("Open a recording"), path_->text(),
                                                      tr("CSV files (*.csv);;All files (*)"));
    if (path.isEmpty()) return;
    path_->setText(path);
    onOpen();
  });
}

QString RecordingPicker::fileName() const {
  return recording_ ? QFileInfo(qs(recording_->file)).fileName() : QString();
}

void RecordingPicker::openFile(const QString& path) {
  path_->setText(path);
  onOpen();
}

void RecordingPicker::onOpen() {
  const QString path = path_->text().trimmed();
  if (path.isEmpty()) return;
  const CsvHeader header = readCsvHeader(path);
  if (!header.problem.isEmpty()) {
    status_->setText(header.problem);
    emit refused(header.problem);
    return;
  }
  pending_path_ = path;
  if (header.run_csv) {
    columns_box_->hide();
    onRead();
    return;
  }
  showColumns(header);
  status_->setText(
      tr("Not a run CSV of KJO Sim: name the columns that hold time, angle and "
         "current, then press Read."));
}

void RecordingPicker::showColumns(const CsvHeader& header) {
  for (QComboBox* c : {time_, theta_, current_}) {
    c->clear();
    c->addItems(header.columns);
  }
  auto pick = [&header](QComboBox* combo, const QStringList& hints, int fallback) {
    const int c = guessColumn(header.columns, hints);
    combo->setCurrentIndex(c >= 0 ? c : std::min<int>(fallback, combo->count() - 1));
  };
  pick(time_, {"time", "t_s", "t"}, 0);
  pick(theta_, {"theta", "angle", "knee"}, 1);
  pick(current_, {"current", "curr", "i_"}, 2);
  unit_->setCurrentIndex(theta_->currentText().toLower().contains("deg") ? 1 : 0);
  columns_box_->show();
}

void RecordingPicker::onRead() {
  if (pending_path_.isEmpty()) return;
  RecordingColumns columns;
  if (columns_box_->isVisibleTo(this)) {
    columns.time = time_->currentText().toStdString();
    columns.theta = theta_->currentText().toStdString();
    columns.current = current_->currentText().toStdString();
    columns.theta_unit = static_cast<AngleUnit>(unit_->currentData().toInt());
  }
  Problems problems;
  auto rec = loadRecording(pending_path_.toStdString(), columns, problems);
  if (!rec) {
    const QString message = problemsText(problems);
    status_->setText(message);
    emit refused(message);
    return;
  }
  recording_ = std::make_shared<const Recording>(std::move(*rec));
  status_->setText(tr("%1: %2 rows, %L3 s (angle %4, current %5)")
                       .arg(QFileInfo(pending_path_).fileName())
                       .arg(recording_->t_s.size())
                       .arg(recording_->t_s.back() - recording_->t_s.front(), 0, 'f', 1)
                       .arg(qs(recording_->theta_column), qs(recording_->current_column)));
  emit recordingRead(recording_);
}

}  // namespace kjosim::ui
