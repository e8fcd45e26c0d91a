#include "study_emit.h"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <filesystem>
#include <iostream>

#include "cli_common.h"
#include "engine/io/io.h"
#include "engine/study/study_io.h"

namespace kjosim::cli {
namespace {

namespace fs = std::filesystem;

constexpr long long kMaxShards = 10000;  // parseShard's bound for --shard K/N

bool writeScript(const fs::path& path, const std::string& text, bool executable,
                 Problems& problems) {
  std::string err;
  if (!writeFileAtomically(path.string(), text, &err)) {
    problems.push_back({"", "", err});
    return false;
  }
  std::error_code ec;
  if (executable)
    fs::permissions(path, fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec,
                    fs::perm_options::add, ec);
  return true;
}

}  // namespace

void addEmitOptions(CLI::App& study, EmitOptions& o) {
  CLI::Option* emit =
      study
          .add_option("--emit", o.kind,
                      "Write the scripts that run the study's --shards on a cluster instead of "
                      "running it: slurm (job array + merge job) or parallel (GNU Parallel)")
          ->check(CLI::IsMember({"slurm", "parallel"}));
  if (CLI::Option* shard = study.get_option_no_throw("--shard")) emit->excludes(shard);
  if (CLI::Option* member = study.get_option_no_throw("--export-member")) emit->excludes(member);
  study.add_option("--shards", o.shards, "With --emit: the number of shards N")->needs(emit);
  study.add_option("--sbatch", o.sbatch, "With --emit slurm: KEY=VALUE sets #SBATCH --KEY=VALUE")
      ->needs(emit);
  study
      .add_option("--setup", o.setup,
                  "With --emit: a shell line run before kjosim-cli (e.g. \"module load gcc\")")
      ->needs(emit);
  study.add_option("--hosts", o.hosts, "With --emit parallel: ssh hosts (GNU Parallel --sshlogin)")
      ->needs(emit);
  study.add_option("--cli", o.cli_path, "With --emit: kjosim-cli's path on the nodes")->needs(emit);
}

int emitStudy(const EmitOptions& o, const Study& st, const std::string& out_dir, unsigned jobs,
              Problems& problems) {
  if (o.shards < 1 || o.shards > kMaxShards || o.shards > st.runs()) {
    problems.push_back({"", "--shards",
                        "must be a number of shards from 1 to " +
                            std::to_string(std::min(kMaxShards, st.runs())) +
                            " (the study's runs, at most " + std::to_string(kMaxShards) +
                            ") (got " + std::to_string(o.shards) + ")"});
    return kExitInvalid;
  }
  if (!o.hosts.empty() && o.kind != "parallel") {
    problems.push_back({"", "--hosts", "is for --emit parallel (Slurm places the tasks itself)"});
    return kExitInvalid;
  }
  if (!o.sbatch.empty() && o.kind != "slurm") {
    problems.push_back({"", "--sbatch", "is for --emit slurm"});
    return kExitInvalid;
  }
  if (jobs == 0) jobs = 1;
  std::error_code ec;
  // Absolute paths: the scripts run from any folder, on any node that mounts them.
  const fs::path dir = fs::absolute(out_dir, ec).lexically_normal();
  std::string cli = o.cli_path;
  if (cli.empty()) cli = fs::read_symlink("/proc/self/exe", ec).string();
  if (cli.empty()) {
    problems.push_back(
        {"", "--cli", "is needed: this binary's path is unknown (" + ec.message() + ")"});
    return kExitInvalid;
  }
  // The scripts' text first: a folder or value they cannot hold is refused before anything
  // is written.
  const auto scripts = studyScripts(o, st, cli, dir.string(), jobs, problems);
  if (!scripts) return kExitInvalid;
  for (const fs::path& p : {dir, dir / "shards", dir / "logs"}) {
    fs::create_directories(p, ec);
    if (!fs::is_directory(p)) {
      problems.push_back({p.string(), "", "cannot be made: " + ec.message()});
      return kExitInvalid;
    }
  }
  std::string err;
  if (!writeFileAtomically((dir / "study.json").string(), studyToJson(st), &err)) {
    problems.push_back({"", "", err});
    return kExitInvalid;
  }
  for (const ScriptFile& f : scripts->files)
    if (!writeScript(dir / f.name, f.text, f.executable, problems)) return kExitInvalid;
  std::cout << scripts->summary;
  return kExitOk;
}

}  // namespace kjosim::cli
