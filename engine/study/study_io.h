// Study files (`"kind": "study"`, docs/studies.md) and the files a study writes: members.csv,
// summary.json, envelope.csv, the worst run's session, and the state study-merge reads back
// (members.csv itself, envelope-state.csv, study.json). Problems are collected like io.h's
// ("file: path: rule (got value)"). Reentrant; no shared state; any thread.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "engine/io/io.h"
#include "engine/study/study.h"

namespace kjosim {

std::optional<Study> parseStudy(const std::string& text, const std::string& file,
                                const ProfileDirs& dirs, Problems& problems);
std::optional<Study> loadStudy(const std::string& path, const ProfileDirs& dirs,
                               Problems& problems);
/// The study as a self-contained study file (the base session inline): reads back to the
/// same Study, so a shard folder carries everything study-merge needs.
std::string studyToJson(const Study& study);

/// How a study file names its base scenario: {"base", the session's JSON}, or for a scenario
/// with a protocol {"protocol", the protocol's JSON with its exercises inline, so that it reads
/// back from any folder}.
std::pair<std::string, std::string> studyBaseJson(const Scenario& base);

/// One row per run; `results` indexed by run, rows only for runs that ran.
std::string membersCsv(const Study& study, const StudySamples& samples,
                       const std::vector<MemberResult>& results);
/// Reads members.csv back into `results` (sized study.runs()); exact (numbers round-trip).
bool parseMembersCsv(const std::string& text, const std::string& file, const Study& study,
                     std::vector<MemberResult>& results, Problems& problems);

/// The study's verdict, pass counts and rates per grid point, metric percentiles, worst run.
/// `shard`: "" for a complete study, else "K/N" (then marked incomplete).
std::string summaryJson(const Study& study, const StudySamples& samples,
                        const std::vector<MemberResult>& results, const std::string& shard);
/// t_s, count and min/p5/p50/p95/max of each signal per grid point and bin.
std::string envelopeCsv(const Study& study, const StudyEnvelope& envelope);
/// The envelope's exact state (non-empty cells only), for study-merge.
std::string envelopeStateCsv(const StudyEnvelope& envelope);
bool parseEnvelopeState(const std::string& text, const std::string& file, StudyEnvelope& envelope,
                        Problems& problems);

/// A session file that reruns run `run` alone (kjosim-cli run --session).
std::string memberSessionJson(const Study& study, const StudySamples& samples, long long run);

/// The study's verdict in plain words (summary.json `summary`, the CLI's stdout): "194 of 200
/// likely variations of this patient are fully OK, none with cautions, 6 not OK; in 6 (not OK),
/// the drive reaches its current limit during the fast flexion at t ≈ 3.3 s, all of them with
/// body mass above +12 %" (the counts per level first, so the words agree with the study's
/// worst level, the chip beside them; "All 200 ... are fully OK." when every run is). Runs that are
/// not OK or caution are grouped by MemberResult::kind (largest group first, at most three
/// shown), with the median first_t_s, the phase of the run's reference then (run time: "during
/// the approach" before the exercise starts with start = approach), and the varied value they
/// share against the OK runs when a threshold holds for all (or most, with the count) of them.
/// With a grid: a first line over all runs, then one line per grid point ("ρ = 3, M̄ = 1: 38 of
/// 40 variations are fully OK, 2 with cautions, none not OK; ..."). Lines are separated by '\n'.
std::string studyVerdictWords(const Study& study, const StudySamples& samples,
                              const std::vector<MemberResult>& results);
/// The same, sampling the study again (cheap: the samples are a few numbers per member).
std::string studyVerdictWords(const Study& study, const std::vector<MemberResult>& results);

}  // namespace kjosim
