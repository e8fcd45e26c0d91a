#include "ui/widgets/problem_words.h"

#include <QCoreApplication>
#include <QLocale>
#include <QRegularExpression>
#include <QStringList>
#include <cmath>

#include "engine/model/protocol.h"
#include "ui/widgets/labels.h"
#include "ui/widgets/phrase_text.h"

namespace kjosim::ui {

namespace {

/// "5" + "kg" -> "5 kg"; "5" + "°" -> "5°".
QString withUnit(const QString& number, const QString& unit) {
  if (unit.isEmpty()) return number;
  return unit == QString::fromUtf8("°") ? number + unit : number + " " + unit;
}

/// The engine's number ("0.5", C format) in the locale's digits ("0,5"); a non-number as it is.
QString localDigits(const QString& number) {
  bool ok = false;
  const double v = number.toDouble(&ok);  // QString::toDouble reads the C format
  return ok ? QLocale().toString(v, 'g', 12) : number;
}

QString bound(const QString& op, const QString& number, const QString& unit) {
  const QString value = withUnit(number, unit);
  if (op == ">=") return QCoreApplication::translate("ProblemWords", "at least %1").arg(value);
  if (op == ">") return QCoreApplication::translate("ProblemWords", "more than %1").arg(value);
  if (op == "<=") return QCoreApplication::translate("ProblemWords", "at most %1").arg(value);
  if (op == "<") return QCoreApplication::translate("ProblemWords", "less than %1").arg(value);
  return value;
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
      out = QCoreApplication::translate("ProblemWords", "must be between %1 and %2")
                .arg(localDigits(m.captured(2)), withUnit(localDigits(m.captured(4)), unit));
    } else {
      out = QCoreApplication::translate("ProblemWords", "must be %1 and %2")
                .arg(bound(m.captured(1), localDigits(m.captured(2)), QString()),
                     bound(m.captured(3), localDigits(m.captured(4)), unit));
    }
  } else if (const auto m1 = one.match(rule); m1.hasMatch()) {
    unit = prettyUnit(m1.captured(3).toStdString());
    got = m1.captured(4);
    out = QCoreApplication::translate("ProblemWords", "must be %1")
              .arg(bound(m1.captured(1), localDigits(m1.captured(2)), unit));
  } else {
    // A rule the engine filled from a template ("at most %1 blocks"), in the window's language;
    // an unknown one as it is.
    static const QRegularExpression with_value(R"(^(.+) \(got ([^()]*)\)$)");
    const auto m2 = with_value.match(rule);
    if (!m2.hasMatch())
      return prettyMessage(engineText(rule.toStdString(), protocolProblemTemplates()));
    out = prettyMessage(engineText(m2.captured(1).toStdString(), protocolProblemTemplates()));
    got = m2.captured(2);
  }
  if (!got.isEmpty())
    out = QCoreApplication::translate("ProblemWords", "%1 (got %2)")
              .arg(out, withUnit(localDigits(got), unit));
  return out;
}

QString rangeInWords(const NumberSpec& spec) {
  const QString unit = prettyUnit(spec.unit);
  const auto number = [](double v) { return QLocale().toString(v, 'g', 12); };
  const QString lo_op = spec.min_open ? ">" : ">=", hi_op = spec.max_open ? "<" : "<=";
  const bool has_min = std::isfinite(spec.min), has_max = std::isfinite(spec.max);
  if (has_min && has_max) {
    if (!spec.min_open && !spec.max_open) {
      return QCoreApplication::translate("ProblemWords", "%1 to %2")
          .arg(number(spec.min), withUnit(number(spec.max), unit));
    }
    return QCoreApplication::translate("ProblemWords", "%1 and %2")
        .arg(bound(lo_op, number(spec.min), QString()), bound(hi_op, number(spec.max), unit));
  }
  if (has_min) return bound(lo_op, number(spec.min), unit);
  if (has_max) return bound(hi_op, number(spec.max), unit);
  return QCoreApplication::translate("ProblemWords", "any finite number");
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
    label = QCoreApplication::translate("ProblemWords", "Exercise:");
  } else if (sections.contains(section) && key.contains('.')) {
    const QString path = key.section('.', 1);
    label = fieldLabel(path, section == "trajectory" ? "trajectory." : QString());
  } else {
    label = fieldLabel(key);
  }
  label = label.simplified();  // "ρ  linear reaching gain" -> one space
  return QCoreApplication::translate("ProblemWords", "%1 %2", "field label, then its rule")
      .arg(label, ruleInWords(rest));
}

}  // namespace kjosim::ui
