#!/usr/bin/env bash
# Every .ts of i18n/ is finished and up to date: no entry type="unfinished", and lupdate over
# today's sources (into a copy) changes nothing: a new tr() text would come in unfinished, a
# removed one would go. Fails naming what to do (docs/gui.md, "Languages").
# usage: check_ts.sh LUPDATE SOURCE_DIR SOURCES... -- LUPDATE_OPTIONS...
set -euo pipefail
lupdate="$1"
src="$2"
shift 2
sources=()
while [ $# -gt 0 ] && [ "$1" != "--" ]; do sources+=("$1"); shift; done
shift || true
options=("$@")
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
status=0
shopt -s nullglob
files=("$src"/i18n/kjosim_*.ts)
if [ ${#files[@]} -eq 0 ]; then
  echo "check_ts: no i18n/kjosim_*.ts in $src" >&2
  exit 1
fi
for ts in "${files[@]}"; do
  name="$(basename "$ts")"
  if grep -q 'type="unfinished"' "$ts"; then
    echo "check_ts: $name has unfinished translations:" >&2
    grep -B3 'type="unfinished"' "$ts" | grep '<source>' | head -20 >&2
    status=1
  fi
  cp "$ts" "$tmp/$name"
  only=()
  # English is the source: its file holds only the plural forms.
  if [ "$name" = kjosim_en.ts ]; then only=(-pluralonly); fi
  (cd "$src" && "$lupdate" "${options[@]}" "${only[@]}" "${sources[@]}" -ts "$tmp/$name") \
    >/dev/null 2>&1
  if ! cmp -s "$ts" "$tmp/$name"; then
    echo "check_ts: $name is not up to date with the sources (build the target kjosim_lupdate," \
      "then translate what it marks unfinished in Linguist):" >&2
    diff "$ts" "$tmp/$name" | grep '^[<>].*<source>' | head -20 >&2 || true
    status=1
  fi
done
[ $status -eq 0 ] && echo "check_ts: ${#files[@]} translation(s) finished and up to date"
exit $status
