// A form generated from a configuration struct's visitFields() (schema.h): one row per field
// with its label, editor, unit, a reset button and, when the value breaks its rule, the reason
// inline under the field. The same rule text as the engine's (checkNumber), so GUI, files and
// CLI agree.
//
// Numbers are typed in QLineEdits (not spin boxes) so an out-of-range value can be shown and
// explained instead of silently clamped. Optional numbers left empty mean "derived" (nullopt).
// Single-column tables (spasm onsets) are edited as a comma-separated list; wider tables
// (waypoints, CSV samples) are left to dedicated editors and pass through unchanged.
//
// UI thread only.
#pragma once

#include <QHash>
#include <QString>
#include <QStringList>
#include <QWidget>
#include <memory>
#include <vector>

#include "engine/schema/schema.h"

class QGridLayout;
class QLabel;
class QToolButton;
class QVBoxLayout;

namespace kjosim::ui {

class FieldForm : public QWidget {
  Q_OBJECT

 public:
  struct Options {
    QStringList hidden;     // dotted paths (or bare keys) left out of the form
    QStringList collapsed;  // object keys whose section starts folded
    QString context;        // label context, e.g. "trajectory." (see fieldLabel)
  };

  explicit FieldForm(QWidget* parent = nullptr);
  ~FieldForm() override;

  /// Builds the rows for T's fields, showing the values of `object`.
  template <class T>
  void build(T object, const Options& options = {}) {
    beginBuild(options);
    auto v = makeBuilder();
    visitFields(*v, object);
    endBuild();
  }
  /// Shows the values of `object` (emits nothing).
  template <class T>
  void setValues(T object) {
    auto v = makeWriter();
    visitFields(*v, object);
    revalidate();
  }
  /// The values reset buttons restore (and the "default" in tooltips).
  template <class T>
  void setResetValues(T object) {
    auto v = makeResetCapture();
    visitFields(*v, object);
  }
  /// Writes the edited values into `object`. Fields that do not parse keep their old value;
  /// each such field and each broken range rule is returned as "path: rule".
  template <class T>
  QStringList read(T& object) const {
    QStringList problems;
    auto v = makeReader(&problems);
    visitFields(*v, object);
    return problems;
  }

  /// Cross-field problems (e.g. checkConsistency's), each shown on the row of its path (relative
  /// to this form's object, see problemsUnder); the first one of a row wins.
  void setExternalProblems(const FieldProblems& problems);
  /// Under `path_prefix`, rows whose spec names a variant (only_for, schema.h) are shown only
  /// when it is `current` (the object's type or mode token); rows for every variant are left as
  /// they are.
  void showOnlyMode(const QString& path_prefix, const QString& current);
  void setRowVisible(const QString& path, bool visible);
  bool hasRow(const QString& path) const;
  /// Current text of a row's editor (the token for a choice, "1"/"0" for a flag).
  QString text(const QString& path) const;
  /// Types text into a row as a user would and confirms it (for choices: the token); emits
  /// edited() and committed().
  bool setText(const QString& path, const QString& text);
  /// The inline message shown under a row ("" when valid).
  QString message(const QString& path) const;
  QWidget* editor(const QString& path) const;
  /// Placeholder shown in an empty optional field, e.g. "auto: 4.27".
  void setPlaceholder(const QString& path, const QString& text);
  void setEditable(bool editable);

 signals:
  /// Every change of an editor, keystroke by keystroke (validation, previews).
  void edited(const QString& path);
  /// A deliberate act: Enter or focus-out in a text field (QLineEdit::editingFinished), a choice
  /// picked, a box ticked, a reset clicked. Live changes to a running session wait for this.
  void committed(const QString& path);

 private:
  class Builder;
  class Writer;
  class Reader;
  struct Row;
  struct Section;

  void beginBuild(const Options& options);
  void endBuild();
  std::unique_ptr<FieldVisitor> makeBuilder();
  std::unique_ptr<FieldVisitor> makeWriter();
  std::unique_ptr<FieldVisitor> makeResetCapture();
  std::unique_ptr<FieldVisitor> makeReader(QStringList* problems) const;
  void revalidate();
  void validateRow(Row& row);
  void showMessage(Row& row);
  void onEdited(const QString& path);
  Row* row(const QString& path);
  const Row* row(const QString& path) const;

  Options options_;
  QVBoxLayout* layout_ = nullptr;
  std::vector<std::unique_ptr<Section>> sections_;
  std::vector<std::unique_ptr<Row>> rows_;
  QHash<QString, Row*> by_path_;
  bool writing_ = false;
};

}  // namespace kjosim::ui
