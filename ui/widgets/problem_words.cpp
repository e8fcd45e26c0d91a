#include "ui/widgets/problem_words.h"

#include <QRegularExpression>
#include <QStringList>

#include "ui/widgets/labels.h"

namespace kjosim::ui {

namespace {

/// "5" + "kg" -> "5 kg"; "5" + "°" -> "5°".
QString withUnit(const QString& number, const QString& unit) {
  if (unit.isEmpty()) return number;
  return unit == QString::fromUtf8("°") ? number + unit : number + " " + unit;
}

QString bound(const QString& op, const QString& number, const QString& unit) {
  QString words;
  if (op == ">=") words = "at least ";
  if (op == ">") words = "more than ";
  if (op == "<=") words = "at most ";
  if (op == "<") words = "less than ";
  return words + withUnit(number, unit);
}

}  // namespace

QString ruleInWords(const QString& rule) {
  // The engine's checkNumber()/describeRange() forms, with or without the value.
  static const QRegularExpression two(
      R"(^must be (>=|>) (\S+) and (<=|<) (\S+?)(?: ([^()]+?))?(?: \(got (\S+)\))?$)");
  static const QRegularExpression one(
      R"(^must be (>=|>|<=|<) (\S+?)(?: ([^()]+?))?(?: \(got (\S+)\))?$)");
  QString out;
  QString got, unit;
  if (const auto m = two.match(rule); m.hasMatch()) {
    unit = prettyUnit(m.captured(5).toStdString());
    got = m.captured(6);
    if (m.captured(1) == ">=" && m.captured(3) == "<=") {
      out = "must be between " + m.captured(2) + " and " + withUnit(m.captured(4), unit);
    } else {
      out = "must be " + bound(m.captured(1), m.captured(2), QString()) + " and " +
            bound(m.captured(3), m.captured(4), unit);
    }
  } else if (const auto m1 = one.match(rule); m1.hasMatch()) {
    unit = prettyUnit(m1.captured(3).toStdString());
    got = m1.captured(4);
    out = "must be " + bound(m1.captured(1), m1.captured(2), unit);
  } else {
    return prettyMessage(rule);
  }
  if (!got.isEmpty()) out += " (got " + withUnit(got, unit) + ")";
  return out;
}

QString problemInWords(const QString& problem) {
  const int colon = problem.indexOf(": ");
  if (colon <= 0) return prettyMessage(problem);
  const QString key = problem.left(colon);
  if (key.contains(' ')) return prettyMessage(problem);  // a sentence, not a key
  const QString rest = problem.mid(colon + 2);
  static const QStringList sections = {"profile", "trajectory", "controller", "run"};
  const QString section = key.section('.', 0, 0);
  QString label;
  if (key == "trajectory") {
    label = "Exercise:";
  } else if (sections.contains(section) && key.contains('.')) {
    const QString path = key.section('.', 1);
    label = fieldLabel(path, section == "trajectory" ? "trajectory." : QString());
  } else {
    label = fieldLabel(key);
  }
  label = label.simplified();  // "ρ  linear reaching gain" -> one space
  return label + " " + ruleInWords(rest);
}

}  // namespace kjosim::ui
