#!/usr/bin/env bash
# Reruns every example of program output in README.md and docs/*.md and fails when the text in
# the document differs from what the programs print today.
#
#   bash tools/check-docs.sh [--update] [--build DIR] [FILE.md ...]
#
#   --update    rewrite the documents with today's output instead of failing (then review
#               `git diff`: a changed figure is a finding, not noise)
#   --build DIR the build folder whose app/kjosim-cli is run (default build/default)
#
# What is checked:
#  1. Example blocks (indented by 4 spaces, or fenced with ```) whose first line starts with
#     "$ ": each "$ COMMAND" line is run with bash in one scratch folder per block (so a later
#     command sees the files of an earlier one), `kjosim-cli` being the built binary and
#     KJOSIM_USER_DIR an empty folder (no user profiles). The lines after it, up to the next
#     "$ " line or the end of the block, must equal its stdout and stderr.
#  2. Generated regions
#         <!-- check-docs: COMMAND -->
#         ...
#         <!-- /check-docs -->
#     whose text must equal COMMAND's output (run in the repository root, same PATH).
#  A comment "<!-- check-docs setup: COMMAND -->" just before an example block runs COMMAND in
#  that block's scratch folder first ($REPO is the repository root), e.g. to copy an input file.
#
# Masked, because they differ from run to run by nature: the value of "wall_time_s" in the
# metrics JSON (wall-clock time of the run). Nothing else is masked. Timings elsewhere in the
# docs are quoted as ranges from the benchmarks (docs/performance.md) and are not checked here.
#
# Exit 0 when every example matches (or after --update), 1 when one differs, 2 on bad usage.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
update=0
build="build/default"
files=()
while [ $# -gt 0 ]; do
  case "$1" in
    --update) update=1 ;;
    --build) build="$2"; shift ;;
    -h|--help) sed -n '2,30p' "${BASH_SOURCE[0]}"; exit 0 ;;
    -*) echo "check-docs: unknown option $1" >&2; exit 2 ;;
    *) files+=("$1") ;;
  esac
  shift
done
case "$build" in /*) ;; *) build="$here/$build" ;; esac
if [ ! -x "$build/app/kjosim-cli" ]; then
  echo "check-docs: $build/app/kjosim-cli not found: build first (cmake --build --preset default)" >&2
  exit 2
fi
if [ ${#files[@]} -eq 0 ]; then
  files=("$here/README.md")
  for f in "$here"/docs/*.md; do files+=("$f"); done
fi

scratch="$(mktemp -d /tmp/kjosim-check-docs-XXXXXX)"
trap 'rm -rf "$scratch"' EXIT
mkdir -p "$scratch/bin" "$scratch/user"
ln -s "$build/app/kjosim-cli" "$scratch/bin/kjosim-cli"

export CHECK_DOCS_REPO="$here" CHECK_DOCS_SCRATCH="$scratch" CHECK_DOCS_UPDATE="$update"
export PATH="$scratch/bin:$PATH" KJOSIM_USER_DIR="$scratch/user" LC_ALL=C.UTF-8
exec python3 - "${files[@]}" <<'PY'
import os, re, subprocess, sys

repo = os.environ["CHECK_DOCS_REPO"]
scratch = os.environ["CHECK_DOCS_SCRATCH"]
update = os.environ["CHECK_DOCS_UPDATE"] == "1"
MASKS = [(re.compile(r'("wall_time_s":)[-+0-9.eE]+'), r"\1<varies>")]

def mask(text):
    for pattern, repl in MASKS:
        text = pattern.sub(repl, text)
    return text

def run(command, cwd):
    env = dict(os.environ, REPO=repo)
    p = subprocess.run(["bash", "-c", command], cwd=cwd, env=env, stdout=subprocess.PIPE,
                       stderr=subprocess.STDOUT, timeout=600)
    return [line.rstrip() for line in p.stdout.decode("utf-8", "replace").splitlines()]

failures = 0
block_id = 0

def check_block(path, lines, start, end, indent, setup):
    """lines[start:end] is an example block; returns its replacement lines."""
    global failures, block_id
    block_id += 1
    cwd = os.path.join(scratch, "block%d" % block_id)
    os.makedirs(cwd)
    if setup:
        run(setup, cwd)
    body = [l[len(indent):] if l.startswith(indent) else l.strip() for l in lines[start:end]]
    out = []
    i = 0
    while i < len(body):
        if not body[i].startswith("$ "):
            i += 1
            continue
        command = body[i][2:]
        j = i + 1
        while j < len(body) and not body[j].startswith("$ "):
            j += 1
        expected = body[i + 1:j]
        while expected and expected[-1] == "":
            expected.pop()
        actual = run(command, cwd)
        if [mask(l) for l in expected] != [mask(l) for l in actual]:
            if not update:
                failures += 1
                print("%s:%d: `%s` prints something else today:" %
                      (os.path.relpath(path, repo), start + i + 1, command))
                for l in expected:
                    if l not in actual:
                        print("  - " + l)
                for l in actual:
                    if l not in expected:
                        print("  + " + l)
            expected = actual
        out.append("$ " + command)
        out.extend(expected)
        i = j
    return [indent + l if l else "" for l in out]

for path in sys.argv[1:]:
    with open(path, encoding="utf-8") as f:
        lines = f.read().split("\n")
    result = []
    i = 0
    setup = None
    while i < len(lines):
        line = lines[i]
        m = re.match(r"\s*<!-- check-docs setup: (.*) -->\s*$", line)
        if m:
            setup = m.group(1)
            result.append(line)
            i += 1
            continue
        m = re.match(r"\s*<!-- check-docs: (.*) -->\s*$", line)
        if m:
            command = m.group(1)
            j = i + 1
            while j < len(lines) and not re.match(r"\s*<!-- /check-docs -->", lines[j]):
                j += 1
            if j == len(lines):
                print("%s:%d: <!-- check-docs: --> without <!-- /check-docs -->" %
                      (os.path.relpath(path, repo), i + 1))
                failures += 1
                result.extend(lines[i:])
                break
            expected = lines[i + 1:j]
            actual = run(command, repo)
            if [mask(l) for l in expected] != [mask(l) for l in actual]:
                if not update:
                    failures += 1
                    print("%s:%d: `%s` prints something else today (%d lines, %d in the doc)" %
                          (os.path.relpath(path, repo), i + 1, command, len(actual),
                           len(expected)))
                    for a, b in zip(expected, actual):
                        if a != b:
                            print("  - " + a + "\n  + " + b)
                            break
                expected = actual
            result.append(line)
            result.extend(expected)
            result.append(lines[j])
            i = j + 1
            continue
        fenced = line.strip().startswith("```")
        indented = line.startswith("    ") and line.strip().startswith("$ ") and (
            i == 0 or lines[i - 1].strip() == "" or lines[i - 1].strip().startswith("<!--"))
        if fenced and i + 1 < len(lines) and lines[i + 1].lstrip().startswith("$ "):
            j = i + 1
            while j < len(lines) and not lines[j].strip().startswith("```"):
                j += 1
            indent = lines[i + 1][:len(lines[i + 1]) - len(lines[i + 1].lstrip())]
            result.append(line)
            result.extend(check_block(path, lines, i + 1, j, indent, setup))
            setup = None
            i = j
            continue
        if indented:
            j = i
            # The block: indented lines, blank lines inside it included.
            while j < len(lines) and (lines[j].startswith("    ") or (
                    lines[j].strip() == "" and j + 1 < len(lines) and
                    lines[j + 1].startswith("    "))):
                j += 1
            result.extend(check_block(path, lines, i, j, "    ", setup))
            setup = None
            i = j
            continue
        if line.strip():
            setup = None
        result.append(line)
        i += 1
    if update:
        new = "\n".join(result)
        with open(path, encoding="utf-8") as f:
            old = f.read()
        if new != old:
            with open(path, "w", encoding="utf-8") as f:
                f.write(new)
            print("check-docs: updated %s" % os.path.relpath(path, repo))

if failures:
    print("check-docs: %d example(s) differ; rerun with --update to rewrite them, then review "
          "git diff" % failures)
    sys.exit(1)
print("check-docs: every example in %d file(s) matches" % (len(sys.argv) - 1))
PY
