// Private to FieldForm (field_form.cpp, field_form_builder.cpp): the row and section records
// of the form, and the path bookkeeping its visitors share. GUI thread only.
#pragma once

#include <QCheckBox>
#include <QComboBox>
#include <QGridLayout>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QString>
#include <QToolButton>
#include <string>
#include <string_view>
#include <vector>

#include "ui/setup/field_form.h"
#include "ui/widgets/qt_text.h"

namespace kjosim::ui {

namespace field_form_detail {

/// A number as the locale writes it (QLocale's default: the language's, docs/gui.md): the
/// engine's shortest exact text, its decimal point the locale's ("1,5" in German).
inline QString num(double v) {
  QString text = qs(formatNumber(v));
  const QString point = QLocale().decimalPoint();
  if (point != QLatin1String(".")) text.replace('.', point);
  return text;
}

/// What separates a list's numbers: ", ", or "; " where the comma is the decimal point.
inline QString listSeparator() {
  return QLocale().decimalPoint() == QLatin1String(",") ? QStringLiteral("; ")
                                                        : QStringLiteral(", ");
}

}  // namespace field_form_detail

using namespace field_form_detail;

enum class Kind { Number, OptionalNumber, Integer, Flag, Text, Choice, List };

struct FieldForm::Row {
  QString path;
  Kind kind;
  NumberSpec number{};
  IntegerSpec integer{};
  QString help;
  QString only_for;  // the spec's variant token, "" = every variant (showOnlyMode)
  QLabel* label = nullptr;
  QWidget* editor = nullptr;
  QLabel* unit = nullptr;
  QToolButton* reset = nullptr;
  QLabel* message = nullptr;
  QString reset_text;
  QString own_problem;
  QString external_problem;
  bool visible = true;

  QString text() const {
    if (auto* e = qobject_cast<QLineEdit*>(editor)) return e->text();
    if (auto* c = qobject_cast<QComboBox*>(editor)) return c->currentData().toString();
    if (auto* b = qobject_cast<QCheckBox*>(editor)) return b->isChecked() ? "1" : "0";
    return {};
  }
  void setText(const QString& t) {
    if (auto* e = qobject_cast<QLineEdit*>(editor)) {
      e->setText(t);
      e->setCursorPosition(0);  // a long value (a sampled 67.58666282443797) shows its start
    } else if (auto* c = qobject_cast<QComboBox*>(editor)) {
      const int i = c->findData(t);
      if (i >= 0) c->setCurrentIndex(i);
    } else if (auto* b = qobject_cast<QCheckBox*>(editor)) {
      b->setChecked(t == "1" || t == "true");
    }
  }
};

struct FieldForm::Section {
  QString key;
  QToolButton* header = nullptr;
  QWidget* body = nullptr;
  QGridLayout* grid = nullptr;
  int next_row = 0;
};

/// Shared path bookkeeping of the visitors: the dotted paths of the field index (schema.h).
class PathVisitor : public FieldPathVisitor {
 protected:
  QString path(std::string_view key) const { return qs(pathOf(key)); }
};

}  // namespace kjosim::ui
