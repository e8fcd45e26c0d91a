// What may go into a shell script that kjosim-cli writes (`study --emit`, docs/cluster.md), and
// the one function through which outside text enters one. The threat (docs/robustness.md): a
// study file is shared between collaborators and its scripts run under the user's account on a
// cluster, so no text from a file may become a shell line, and a path or value typed on the
// command line must stay one word. Pure functions; any thread.
#pragma once

#include <string>
#include <string_view>

namespace kjosim::cli {

/// One bash word that stands for exactly `s`, whatever its bytes: '…' with every ' written as
/// '\''. Inside single quotes bash takes newline, CR, U+2028, ", $( ), backticks, { } and
/// backslash literally, so the word can never end early or run anything.
std::string shellQuote(std::string_view s);

/// Why `s` may not appear in an emitted script at all, or "" when it may: it is not UTF-8, or
/// it holds a character no text field may hold (isForbiddenCharacter in engine/schema/schema.h: C0
/// incl. newline and tab, DEL, C1, the bidi controls), which would make the script read
/// differently from what runs, or a line or paragraph separator (U+2028, U+2029); or one of the
/// ASCII characters in `refused` (what the context gives a meaning: "{}" for GNU Parallel's
/// replacement strings, "%" for Slurm's file name patterns). The reason names the character and
/// its position in characters, e.g. "holds a line feed (U+000A) at character 3".
std::string scriptTextProblem(std::string_view s, std::string_view refused = {});

}  // namespace kjosim::cli
