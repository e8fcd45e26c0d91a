// Problems as data. A check (checkFields, checkConsistency, checkScenario,
// checkControllerChanges) returns FieldProblems {path, rule, value}; every consumer uses the
// fields (the GUI puts a problem on the form row named by its path, the file readers prefix the
// file name, the CLI prints str()), and nobody re-parses a message. The texts are formatted in
// one place, here: "path: rule (got value)".
//
// A file-level Problem {file, where, what} is what the readers collect (io.h); inFile() turns a
// FieldProblem found in a file into one. Plain values; any thread.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace kjosim {

/// One broken rule of a configuration struct or a scenario.
struct FieldProblem {
  /// Dotted field path from the checked object's root, e.g. "patient.body_mass_kg",
  /// "profile.patient.body_mass_kg" (from a scenario), "controller_changes[2]"; a section alone
  /// ("trajectory") when the problem is about that part as a whole; "" for the whole object.
  std::string path;
  /// The broken rule, e.g. "must be >= 10 and <= 250 kg".
  std::string rule;
  /// The offending value as text with its unit, e.g. "5", "12 kg of 70 kg"; "" if the rule
  /// alone says it.
  std::string value;
  /// What the value is, written before it: "got" (the field's own value) or e.g.
  /// "duration / dt_s =" (a quantity computed from the field).
  std::string value_label = "got";

  /// "rule (got value)", or the rule alone without a value: what a form row shows.
  std::string message() const;
  /// "path: rule (got value)", or message() when the path is empty: what the CLI shows
  /// (through printableText()).
  std::string str() const;
  /// The first component of the path ("profile" of "profile.patient.body_mass_kg").
  std::string section() const;
  bool operator==(const FieldProblem& o) const {
    return path == o.path && rule == o.rule && value == o.value && value_label == o.value_label;
  }
};

using FieldProblems = std::vector<FieldProblem>;

/// The problems under a top-level section (path "section" or "section.x"), with "section." taken
/// off the path (path "" for the section itself); e.g. the "profile" ones for the profile form.
FieldProblems problemsUnder(const FieldProblems& problems, std::string_view section);

/// Appends `problems` to `out` with "section." put before each path (section "" adds nothing).
void appendUnder(FieldProblems& out, const FieldProblems& problems, std::string_view section);

/// str() of each, joined with `separator`.
std::string joinProblems(const FieldProblems& problems, std::string_view separator);

/// `text` safe to print on a terminal or in a list: each control character (C0 including tab
/// and newline, DEL, C1), bidi control (U+061C, U+200E/F, U+202A-E, U+2066-9) and byte that is
/// not UTF-8 written as "\u{1B}" ("\x{FF}" for a stray byte); printable text, "é" included, is
/// kept. Messages quote file text (a key, a name, a token), and a file must not be able to drive
/// the terminal or reorder a line. Idempotent: its output holds nothing it would escape.
std::string printableText(std::string_view text);

/// The rule of a scheduled row's time (controller_changes, external_torque): within the run,
/// 0 <= t_s <= duration_s, any t_s >= 0 when continuous. True when t_s keeps it; else false, with
/// the problem at `path` added to `out`.
bool checkRunTime(FieldProblems& out, const std::string& path, double t_s, double duration_s,
                  bool continuous);

/// One validation problem of a file; str() is "file: where: what", through printableText().
struct Problem {
  std::string file;
  std::string where;  // dotted field path, "line 12", or "" for the whole file
  std::string what;
  std::string str() const;
};

using Problems = std::vector<Problem>;

/// A field problem found in `file` in the object at `prefix` (e.g. a session's "profile"):
/// where = prefix.path, what = message().
Problem inFile(const FieldProblem& problem, const std::string& file, std::string_view prefix);

}  // namespace kjosim
