#include "study_command.h"

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "cli_common.h"
#include "device_option.h"
#include "engine/io/io.h"
#include "engine/study/study.h"
#include "engine/study/study_folder.h"
#include "engine/study/study_io.h"
#include "engine/study/study_presets.h"
#include "study_shards_check.h"

namespace kjosim::cli {
namespace {

namespace fs = std::filesystem;

/// The folder of --export-member: made if missing (its parent must exist).
bool prepareOutDir(const std::string& dir, Problems& problems) {
  if (dir.empty()) {
    problems.push_back({"", "--out", "is required: the folder for the member's session"});
    return false;
  }
  std::error_code ec;
  if (fs::is_directory(dir, ec)) return true;
  if (fs::exists(dir, ec)) {
    problems.push_back({dir, "", "is a file, not a folder"});
    return false;
  }
  if (!fs::create_directory(dir, ec)) {
    problems.push_back({dir, "", "cannot be made: " + ec.message()});
    return false;
  }
  return true;
}

/// --out of study and study-merge: refused before any run when the folder could not be
/// replaced by a study folder at the end (a file, a link, a folder of other files).
bool checkOutDir(const std::string& dir, Problems& problems) {
  if (dir.empty()) {
    problems.push_back({"", "--out", "is required: the folder for the study's files"});
    return false;
  }
  if (const std::string why = studyFolderRefusal(dir); !why.empty()) {
    problems.push_back({dir, "", why});
    return false;
  }
  return true;
}

bool writeFile(const fs::path& path, const std::string& content, Problems& problems) {
  std::string err;
  if (writeFileAtomically(path.string(), content, &err)) return true;
  problems.push_back({"", "", err});
  return false;
}

/// For tests only: KJOSIM_TEST_FAIL_WRITE=NAME:BYTES makes the write of the study file NAME
/// stop after BYTES bytes as if the disk were full (tests/cli/study_integrity_test.cpp).
std::optional<StudyWriteFault> testWriteFault() {
  const char* env = std::getenv("KJOSIM_TEST_FAIL_WRITE");
  if (env == nullptr) return std::nullopt;
  const std::string text(env);
  const auto colon = text.rfind(':');
  if (colon == std::string::npos) return std::nullopt;
  return StudyWriteFault{text.substr(0, colon), std::atoll(text.c_str() + colon + 1)};
}

/// Every file of a study folder, written whole or not at all (engine/study/study_folder.h): a
/// failure part-way leaves DIR as it was.
bool writeOutputs(const std::string& dir, const Study& st, const StudySamples& samples,
                  const std::vector<MemberResult>& results, const StudyEnvelope& envelope,
                  const std::string& shard, Problems& problems) {
  std::vector<StudyFile> files = {{"study.json", studyToJson(st)},
                                  {"members.csv", membersCsv(st, samples, results)},
                                  {"envelope.csv", envelopeCsv(st, envelope)},
                                  {"envelope-state.csv", envelopeStateCsv(envelope)}};
  const long long worst = worstRun(results);
  if (worst >= 0) files.push_back({"worst-session.json", memberSessionJson(st, samples, worst)});
  files.push_back({"summary.json", summaryJson(st, samples, results, shard)});
  const auto fault = testWriteFault();
  return writeStudyFolder(dir, files, problems, fault ? &*fault : nullptr);
}

/// True when `inner` is `outer` or lies inside it (canonical paths, whole components).
bool within(const fs::path& inner, const fs::path& outer) {
  auto i = inner.begin();
  for (auto o = outer.begin(); o != outer.end(); ++o, ++i) {
    if (o->empty()) continue;  // a trailing separator
    if (i == inner.end() || *i != *o) return false;
  }
  return true;
}

/// study-merge's --out must not be, be inside or hold an input folder: the merged folder
/// replaces --out whole, which would remove (or grow into) a shard being read.
bool checkMergeOut(const std::string& out, const std::vector<std::string>& inputs,
                   Problems& problems) {
  const std::size_t before = problems.size();
  std::error_code ec;
  const fs::path o = fs::weakly_canonical(out, ec);
  if (ec) return true;  // the folder write names the problem
  for (const std::string& in : inputs) {
    const fs::path i = fs::weakly_canonical(in, ec);
    if (ec) continue;
    const char* what = i == o         ? "is the input folder "
                       : within(i, o) ? "holds the input folder "
                       : within(o, i) ? "is inside the input folder "
                                      : nullptr;
    if (what != nullptr) {
      problems.push_back({"", "--out",
                          out + " " + what + in +
                              ": the merged study replaces --out whole; give a new folder "
                              "outside the shards"});
    }
  }
  return problems.size() == before;
}

std::optional<StudyShard> parseShard(const std::string& text, Problems& problems) {
  StudyShard s;
  if (text.empty()) return s;
  const auto slash = text.find('/');
  try {
    std::size_t a = 0, b = 0;
    if (slash == std::string::npos) throw std::invalid_argument("no slash");
    s.index = std::stoll(text.substr(0, slash), &a);
    s.count = std::stoll(text.substr(slash + 1), &b);
    if (a != slash || b != text.size() - slash - 1) throw std::invalid_argument("trailing");
  } catch (const std::exception&) {
    problems.push_back({"", "--shard", "must be K/N, e.g. 1/4 (got \"" + text + "\")"});
    return std::nullopt;
  }
  if (s.count < 1 || s.count > 10000 || s.index < 1 || s.index > s.count) {
    problems.push_back(
        {"", "--shard", "must be K/N with 1 <= K <= N <= 10000 (got \"" + text + "\")"});
    return std::nullopt;
  }
  return s;
}

/// The study of `study --preset`: the scenario as `run` builds it, over the preset's variations
/// for its profile, read back by the study reader as the Rehearse tab's is (prepareStudy). What
/// the preset cannot vary for this profile is said on stdout.
std::optional<Study> presetStudy(const StudyOptions& o, Problems& problems) {
  if (!o.file.empty()) {
    problems.push_back({"", "--preset",
                        "cannot be combined with a study FILE (" + o.file +
                            "): the file says what varies; give one or the other"});
    return std::nullopt;
  }
  const StudyPreset* preset = findStudyPreset(o.preset);
  if (!preset || preset->token == "custom") {
    std::string tokens;
    for (const StudyPreset& p : studyPresets())
      if (p.token != "custom") tokens += (tokens.empty() ? "" : ", ") + std::string(p.token);
    problems.push_back(
        {"", "--preset", "must be one of " + tokens + " (got \"" + o.preset + "\")"});
    return std::nullopt;
  }
  ScenarioSource source;
  source.session = o.session, source.profile = o.profile, source.trajectory = o.trajectory;
  source.protocol = o.protocol;
  auto base = baseScenario(source, problems);
  if (!base) return std::nullopt;
  if (const std::string why = presetRefusal(*preset, base->profile); !why.empty()) {
    problems.push_back({"", "--preset", why});
    return std::nullopt;
  }
  StudyRequest request;
  request.base = std::move(*base);
  request.variations = presetVariations(*preset, request.base.profile);
  request.spasm_seeds = preset->spasm_seeds;
  if (o.members) request.members = *o.members;
  if (o.seed) {
    if (*o.seed < 0) {
      problems.push_back({"", "--seed", "must be >= 0 (got " + std::to_string(*o.seed) + ")"});
      return std::nullopt;
    }
    request.seed = static_cast<std::uint64_t>(*o.seed);
  }
  request.name = "Rehearsal: " + std::string(preset->label);
  PreparedStudy prepared = prepareStudy(request);
  if (!prepared.study) {
    for (Problem& p : prepared.problems) problems.push_back(std::move(p));
    return std::nullopt;
  }
  for (const SkippedVariation& k : prepared.skipped)
    std::cout << printableText("not varied: " + k.variation.field + ": " + k.why) << "\n";
  if (!prepared.spasm_seeds_skipped.empty())
    std::cout << printableText("spasm onsets not varied: " + prepared.spasm_seeds_skipped) << "\n";
  return std::move(prepared.study);
}

}  // namespace

StudyCommands addStudyCommands(CLI::App& app, StudyOptions& o) {
  StudyCommands c;
  c.study = app.add_subcommand(
      "study",
      "Run a population study: members.csv, summary.json, envelope.csv, worst-session.json");
  c.study->add_option("FILE", o.file, "Study FILE.json (\"kind\": \"study\"); or --preset");
  c.study->add_option("--preset", o.preset,
                      "Rehearse a scenario over a preset instead of a FILE: table-uncertainty | "
                      "day-to-day | identified-uncertainty (an identified profile's intervals)");
  c.study->add_option("--session", o.session, "With --preset: the session to rehearse");
  c.study->add_option("--profile", o.profile,
                      "With --preset: profile NAME (bundled or user) or FILE.json");
  c.study->add_option("--trajectory", o.trajectory,
                      "With --preset: trajectory FILE.json or FILE.csv");
  c.study->add_option("--protocol", o.protocol,
                      "With --preset: a therapy protocol FILE.json, the whole session rehearsed");
  c.study->add_option("--members", o.members,
                      "With --preset: variations, the profile itself included (default 200)");
  c.study->add_option("--seed", o.seed, "With --preset: seed of the variations (default 1)");
  c.study->add_option("--out", o.out_dir, "Folder for the study's files (made if missing)")
      ->required();
  c.study->add_option("--jobs", o.jobs, "Worker threads (default: every core)");
  c.study->add_option("--shard", o.shard, "Run only shard K of N (runs r with r % N = K - 1)");
  c.study->add_option_function<long long>(
      "--export-member",
      [&o](long long id) {
        o.export_member = id;
        o.export_member_given = true;
      },
      "Write DIR/member-ID.json, the session of run ID, without running");
  addEmitOptions(*c.study, o.emit);
  c.merge = app.add_subcommand("study-merge",
                               "Combine the folders of a study's shards into the whole study");
  c.merge->add_option("DIR", o.merge_dirs, "Shard folders (kjosim-cli study --shard K/N)")
      ->required();
  c.merge->add_option("--out", o.out_dir, "Folder for the merged study (made if missing)")
      ->required();
  return c;
}

int studyCommand(const StudyOptions& o) {
  Problems problems;
  const auto shard = parseShard(o.shard, problems);
  if (!shard) return reportProblems(problems);
  const bool scenario_given = !o.session.empty() || !o.profile.empty() || !o.trajectory.empty() ||
                              !o.protocol.empty() || o.members.has_value() || o.seed.has_value();
  if (o.preset.empty() && (o.file.empty() || scenario_given)) {
    problems.push_back({"", "study",
                        o.file.empty()
                            ? "needs a study FILE, or --preset with the scenario to rehearse"
                            : "--session, --profile, --trajectory, --protocol, --members and "
                              "--seed go with --preset (a study FILE names its own base and "
                              "members)"});
    return reportProblems(problems);
  }
  auto study = o.preset.empty() ? loadStudy(o.file, defaultProfileDirs(), problems)
                                : presetStudy(o, problems);
  if (!study) return reportProblems(problems);
  if (o.export_member_given && (!o.shard.empty() || !o.emit.kind.empty())) {
    // It runs nothing, and its ID is a run of the whole study: a shard or an emit would be
    // silently ignored, so the combination is refused rather than guessed at.
    problems.push_back({"", "--export-member",
                        std::string("cannot be combined with ") +
                            (o.shard.empty() ? "--emit" : "--shard") +
                            " (it writes one run's session without running; the ID is a run "
                            "of the whole study)"});
    return reportProblems(problems);
  }
  if (shard->count > study->runs()) {
    problems.push_back({"", "--shard",
                        "N must be at most the study's " + std::to_string(study->runs()) +
                            " runs, so that every shard has runs (got \"" + o.shard + "\"; shard " +
                            std::to_string(study->runs() + 1) + " would run nothing)"});
    return reportProblems(problems);
  }
  if (!o.emit.kind.empty()) {
    const int code = emitStudy(o.emit, *study, o.out_dir, o.jobs, problems);
    return code == kExitOk ? code : reportProblems(problems);
  }
  const StudySamples samples = sampleStudy(*study);
  if (o.export_member_given) {
    if (o.export_member >= study->runs() || o.export_member < 0) {
      problems.push_back({"", "--export-member",
                          "must be a run from 0 to " + std::to_string(study->runs() - 1) +
                              " (got " + std::to_string(o.export_member) + ")"});
      return reportProblems(problems);
    }
    if (!prepareOutDir(o.out_dir, problems)) return reportProblems(problems);
    const fs::path path =
        fs::path(o.out_dir) / ("member-" + std::to_string(o.export_member) + ".json");
    if (!writeFile(path, memberSessionJson(*study, samples, o.export_member), problems))
      return reportProblems(problems);
    std::cout << path.string() << "\n";
    return kExitOk;
  }
  if (!checkOutDir(o.out_dir, problems)) return reportProblems(problems);

  StudyRunOptions run;
  run.jobs = o.jobs;
  run.shard = *shard;
  ProgressLine line(::isatty(STDERR_FILENO) == 1);
  // "120/200 runs, 85.3 runs/s, 0.9 s left"
  run.progress = [&line](long long done, long long total) {
    const double elapsed_s = line.elapsed_s();
    const double rate = elapsed_s > 0 ? static_cast<double>(done) / elapsed_s : 0.0;
    const double left_s = rate > 0 ? static_cast<double>(total - done) / rate : 0.0;
    line.show(done >= total, "study: %lld/%lld runs, %.1f runs/s, %.1f s left", done, total, rate,
              left_s);
  };
  StudyRunResult result = [&] {
    const CancelOnInterrupt interrupt;  // Ctrl-C cancels the runs only, not the writing
    run.cancel = interrupt.flag();
    return runStudy(*study, run);
  }();
  line.end();
  if (result.cancelled) {
    std::cerr << "kjosim-cli: study cancelled after " << result.runs_done
              << " runs; nothing written to " << o.out_dir << "\n";
    return kExitCancelled;
  }
  const std::string shard_text =
      shard->count > 1 ? std::to_string(shard->index) + "/" + std::to_string(shard->count) : "";
  if (!writeOutputs(o.out_dir, *study, samples, result.results, result.envelope, shard_text,
                    problems))
    return reportProblems(problems);
  std::cout << studyVerdictWords(*study, samples, result.results) << "\n";
  return kExitOk;
}

int studyMergeCommand(const StudyOptions& o) {
  Problems problems;
  if (!checkMergeOut(o.out_dir, o.merge_dirs, problems) || !checkOutDir(o.out_dir, problems))
    return reportProblems(problems);
  std::vector<ShardFolderText> shards;
  if (!checkShardFolders(o.merge_dirs, defaultProfileDirs(), problems, &shards))
    return reportProblems(problems);
  std::optional<Study> study;
  std::vector<MemberResult> results;
  StudyEnvelope envelope;
  // The texts the check verified (against their manifests), not a second read of the files.
  for (const ShardFolderText& shard : shards) {
    const fs::path d(shard.dir);
    if (!study) {
      study = parseStudy(shard.study, (d / "study.json").string(), defaultProfileDirs(), problems);
      if (!study) return reportProblems(problems);
      results.resize(static_cast<std::size_t>(study->runs()));
      envelope = StudyEnvelope(study->gridPoints(), study->envelopeBins());
    }
    StudyEnvelope part(study->gridPoints(), study->envelopeBins());
    if (!parseMembersCsv(shard.members, (d / "members.csv").string(), *study, results, problems) ||
        !parseEnvelopeState(shard.state, (d / "envelope-state.csv").string(), part, problems))
      return reportProblems(problems);
    envelope.merge(part);
  }
  if (!study) return reportProblems(problems);
  long long missing = 0, first_missing = -1;
  for (std::size_t r = 0; r < results.size(); ++r) {
    if (results[r].ran()) continue;
    if (missing++ == 0) first_missing = static_cast<long long>(r);
  }
  if (missing > 0) {
    problems.push_back({"", "study-merge",
                        std::to_string(missing) + " of " + std::to_string(results.size()) +
                            " runs are in none of the folders (first: run " +
                            std::to_string(first_missing) + "); give every shard"});
    return reportProblems(problems);
  }
  const StudySamples samples = sampleStudy(*study);
  if (!writeOutputs(o.out_dir, *study, samples, results, envelope, "", problems))
    return reportProblems(problems);
  std::cout << studyVerdictWords(*study, samples, results) << "\n";
  return kExitOk;
}

}  // namespace kjosim::cli
