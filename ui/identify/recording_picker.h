// The recording to identify from: a file path (typed, or chosen with Browse…) and, for a CSV
// that is not the project's run CSV, the columns that hold time, angle and current and the
// angle's unit, picked from the header's names. The project's run CSV (its header has t_s,
// theta_meas_rad or theta_rad, current_A) is read as soon as it is opened; another CSV is read
// when the columns are confirmed with Read. A file the reader refuses gives its message and
// leaves the recording shown before as it was.
//
// UI thread only.
#pragma once

#include <QString>
#include <QStringList>
#include <QWidget>
#include <memory>

#include "engine/identify/recording.h"

class QComboBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QWidget;

namespace kjosim::ui {

/// The header's column names of a CSV (its first line that is not blank or a # comment), or the
/// reason there is none.
struct CsvHeader {
  QStringList columns;
  bool run_csv = false;  // has the run CSV's columns: read without asking
  QString problem;       // set when the file cannot be read or has no header
};
CsvHeader readCsvHeader(const QString& path);

class RecordingPicker : public QWidget {
  Q_OBJECT

 public:
  explicit RecordingPicker(QWidget* parent = nullptr);

  /// Opens `path` (as the Open button does).
  void openFile(const QString& path);
  /// The recording read last (null before the first).
  std::shared_ptr<const Recording> recording() const { return recording_; }
  QString fileName() const;  // of the recording read, no folder

 signals:
  /// A new recording was read.
  void recordingRead(std::shared_ptr<const kjosim::Recording> recording);
  /// The file was refused: the reader's message (the recording shown before stays).
  void refused(const QString& message);

 private:
  void onOpen();
  void onRead();
  void showColumns(const CsvHeader& header);

  QLineEdit* path_ = nullptr;
  QPushButton* browse_ = nullptr;
  QPushButton* open_ = nullptr;
  QWidget* columns_box_ = nullptr;
  QComboBox* time_ = nullptr;
  QComboBox* theta_ = nullptr;
  QComboBox* unit_ = nullptr;
  QComboBox* current_ = nullptr;
  QPushButton* read_ = nullptr;
  QLabel* status_ = nullptr;
  QString pending_path_;  // opened, its columns not yet confirmed
  std::shared_ptr<const Recording> recording_;
};

}  // namespace kjosim::ui
