// Words and units the GUI shows for the engine's field keys (schema.h): a therapist reads
// "Body mass  kg", not "patient.body_mass_kg". Unknown keys fall back to a readable form of the
// key, so a new engine field still shows up correctly labelled by its unit and help text.
#pragma once

#include <QFontMetrics>
#include <QString>
#include <QStringList>
#include <string_view>

namespace kjosim::ui {

/// A text of the engine's schema or law table (a field's help, a law's label) in the installed
/// language: the "kjosim::field" context, whose texts lupdate finds in field_texts.cpp (a test
/// keeps that list complete); the text itself where there is no translation.
QString fieldText(std::string_view text);
/// Row label for a dotted field path such as "patient.body_mass_kg" or "rho". context (e.g.
/// "trajectory.") picks a label where the same key means different things in different files.
QString fieldLabel(const QString& path, const QString& context = {});
/// Section title for a nested object key ("patient" -> "Patient").
QString groupTitle(const QString& key);
/// A number for a label or a table in the language's format (QLocale's default: "1,5" in German),
/// without group separators (a German "1.500" would read as one and a half); `format` and
/// `precision` as QString::number's. Not for files: they stay "C".
QString localNumber(double value, char format = 'g', int precision = 6);
/// Display form of a schema unit: "kg m^2" -> "kg·m²", "deg/s" -> "°/s".
QString prettyUnit(std::string_view unit);
/// An engine message with degree units written as a therapist reads them ("deg/s^2" -> "°/s²",
/// "2.38 deg -> 0.145 deg" -> "2.38° → 0.145°").
QString prettyMessage(const QString& message);
/// `text` word-wrapped into at most two lines of `width_px` pixels, the second elided ("…") if
/// the text needs more: a label of two lines' height that never cuts words off unmarked.
QStringList twoLines(const QString& text, const QFontMetrics& fm, int width_px);
/// Display text of a choice token ("ffoasmc" -> "FFOASMC (fractional, paper)").
QString choiceLabel(const QString& key, const QString& token);

}  // namespace kjosim::ui
