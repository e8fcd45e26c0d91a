// Study files (`"kind": "study"`, docs/studies.md) and the files a study writes: members.csv,
// summary.json, envelope.csv, the worst run's session, and the state study-merge reads back
// (members.csv itself, envelope-state.csv, study.json). Problems are collected like io.h's
// ("file: path: rule (got value)"). Reentrant; no shared state; any thread.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "kjosim/io.h"
#include "kjosim/study.h"

namespace kjosim {

std::optional<Study> parseStudy(const std::string& text, const std::string& file,
                                const ProfileDirs& dirs, Problems& problems);
std::optional<Study> loadStudy(const std::string& path, const ProfileDirs& dirs,
                               Problems& problems);
/// The study as a self-contained study file (the base session inline): reads back to the
/// same Study, so a shard folder carries everything study-merge needs.
std::string studyToJson(const Study& study);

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

/// Plain words for the summary: "OK in 194 of 200 runs; not OK in 6: ...".
std::string studyVerdictWords(const Study& study, const std::vector<MemberResult>& results);

}  // namespace kjosim
