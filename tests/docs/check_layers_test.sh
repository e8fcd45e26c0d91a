#!/usr/bin/env bash
# tools/check-layers.sh refuses what the folder table forbids: an upward include (model → study),
# Qt in the engine, and a folder missing from the table. Each is planted in a copy of the tree.
set -euo pipefail
checker=$1; root=$(cd "$(dirname "$0")/../.." && pwd)
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
git -C "$root" ls-files -z engine ui docs/architecture.md | (cd "$root" && xargs -0 cp --parents -t "$work")
git -C "$work" init -q && git -C "$work" add -A
bash "$checker" "$work" >/dev/null || { echo "FAIL: the tree as it is does not pass"; exit 1; }
expect_refused() { # WHAT FILE TEXT
  local what=$1 file=$2 text=$3
  cp "$work/$file" "$work/$file.keep"
  printf '%s\n' "$text" >>"$work/$file"; git -C "$work" add -A
  if out=$(bash "$checker" "$work"); then echo "FAIL: $what passed"; exit 1; fi
  grep -q "$file" <<<"$out" || { echo "FAIL: $what not named: $out"; exit 1; }
  mv "$work/$file.keep" "$work/$file"; git -C "$work" add -A
  echo "ok: $what refused"
}
expect_refused "model including study" engine/model/plant.cpp '#include "engine/study/study.h"'
expect_refused "Qt in the engine" engine/run/metrics.cpp '#include <QString>'
expect_refused "ui/setup including ui/window" ui/setup/field_form.cpp '#include "ui/window/main_window.h"'
mkdir -p "$work/engine/extra" && echo '#pragma once' >"$work/engine/extra/x.h" && git -C "$work" add -A
if bash "$checker" "$work" >/dev/null; then echo "FAIL: a folder outside the table passed"; exit 1; fi
echo "ok: a folder outside the table refused"
