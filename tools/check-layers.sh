#!/usr/bin/env bash
# Checks the folder rules of docs/architecture.md: every `#include "engine/…"` or `"ui/…"` in
# engine/ and ui/ names a folder that the table "The folders and what each may include" allows
# for the including file's folder (its own folder always), the engine includes no Qt, and the
# listed exceptions are the only others. Prints each breach as FILE: includes HEADER (FOLDER may
# include: …) and exits 1 if there is one. Usage: tools/check-layers.sh [REPO_ROOT]
set -euo pipefail
root=${1:-$(cd "$(dirname "$0")/.." && pwd)}
cd "$root"
doc=docs/architecture.md
declare -A allowed
# Table rows: | `engine/model` | what it holds | `engine/schema` `engine/…` |  ("—" for none)
while IFS='|' read -r _ folder _ may _; do
  folder=$(tr -d '` ' <<<"$folder")
  allowed[$folder]=$(grep -oE '`(engine|ui)/[a-z_]+`' <<<"$may" | tr -d '`' | tr '\n' ' ' || true)
done < <(grep -E '^\| `(engine|ui)/[a-z_]+` \|' "$doc")
[ ${#allowed[@]} -gt 0 ] || { echo "check-layers: no folder table in $doc" >&2; exit 2; }
# Exceptions, if the doc lists any: - `ui/a/file.cpp` → `ui/b/header.h`: why
mapfile -t exceptions < <(grep -oE '^- `[a-z_/]+\.(h|cpp)` → `[a-z_/]+\.h`' "$doc" |
  sed -E 's/^- `([^`]+)` → `([^`]+)`/\1 \2/')
bad=0
mapfile -t files < <(git ls-files 'engine/*.h' 'engine/*.cpp' 'ui/*.h' 'ui/*.cpp')
for file in "${files[@]}"; do
  folder=${file%/*}
  if [ -z "${allowed[$folder]+x}" ]; then
    echo "$file: its folder $folder is not in the table of $doc"; bad=1
  fi
done
while IFS=: read -r file _; do
  echo "$file: the engine includes Qt"; bad=1
done < <(grep -HE '^#include <Q' $(printf '%s\n' "${files[@]}" | grep '^engine/') /dev/null || true)
while IFS=: read -r file line; do
  header=${line#\#include \"}; header=${header%\"}
  folder=${file%/*}; target=${header%/*}
  [ "$target" = "$folder" ] && continue
  [ -n "${allowed[$folder]+x}" ] || continue
  [[ " ${allowed[$folder]} " == *" $target "* ]] && continue
  [[ " ${exceptions[*]} " == *" $file $header "* ]] && continue
  echo "$file: includes $header ($folder may include: ${allowed[$folder]:-nothing else})"
  bad=1
done < <(grep -HoE '^#include "(engine|ui)/[a-z_/]+\.h"' "${files[@]}" || true)
[ $bad -eq 0 ] && echo "check-layers: every include of engine/ and ui/ keeps to the folder table"
exit $bad
