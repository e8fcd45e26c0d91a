// Imports the knee angle of an OpenSim motion file (.mot / .sto) as a protocol block's exercise.
// The dialog says the sign convention before anything is imported (OpenSim's gait models count
// knee flexion negative; this project counts 0° = extended and flexion positive, so the angle is
// negated), offers the file's knee columns (motionKneeColumns), and whether samples outside
// 0–120° are clipped or refused. Problems stay in the dialog, under its fields.
//
// UI thread only.
#pragma once

#include <QDialog>
#include <optional>

#include "engine/io/motion_io.h"

class QCheckBox;
class QComboBox;
class QLabel;

namespace kjosim::ui {

class MotionImportDialog : public QDialog {
  Q_OBJECT

 public:
  MotionImportDialog(const QString& path, QWidget* parent = nullptr);
  /// The file had at least one knee column (else the dialog only shows why not).
  bool hasColumns() const;
  QComboBox* columnBox() const { return column_; }
  QCheckBox* clipBox() const { return clip_; }
  QString problemText() const;
  /// After accept(): the imported exercise.
  const std::optional<MotionImport>& imported() const { return imported_; }
  /// The sign convention in words (also in docs/gui.md).
  static QString conventionText();

 private:
  void tryImport();

  QString path_;
  QComboBox* column_ = nullptr;
  QCheckBox* clip_ = nullptr;
  QLabel* problems_ = nullptr;
  std::optional<MotionImport> imported_;
};

}  // namespace kjosim::ui
