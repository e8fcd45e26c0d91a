#!/usr/bin/env bash
# Self-test of tools/check-links.sh (ctest docs.links_selftest): in a scratch "repository" it must
# refuse a link that leaves the repository (the old README's ../shared/spec/SPEC.md), an absolute
# path and a missing file, naming each, and accept good links, web links, anchors and links that
# only look like links inside code or math.
#
#   bash tests/docs/check_links_test.sh tools/check-links.sh
set -euo pipefail
checker="$(cd "$(dirname "$1")" && pwd)/$(basename "$1")"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/repo/docs" "$work/shared/spec"
touch "$work/shared/spec/SPEC.md" "$work/repo/docs/model.md" "$work/repo/docs/shot.png"

cat >"$work/repo/README.md" <<'MD'
# Good
- [model](docs/model.md), [a section](docs/model.md#3-fractional-operators), ![shot](docs/shot.png)
- [web](https://example.org/x), [here](#good), <img src="docs/shot.png">
- `[not a link](../nowhere.md)` and $I^{1-\beta}[g](t)$ are code and math
```
[fenced](../fenced.md)
```
$$
I^{1-\beta}[g](t)
$$
MD
bash "$checker" --root "$work/repo" "$work/repo/README.md" >"$work/good.out" 2>&1 || {
  echo "FAIL: good links refused:"; cat "$work/good.out"; exit 1; }

cat >"$work/repo/docs/bad.md" <<'MD'
- [`../shared/spec/SPEC.md`](../../shared/spec/SPEC.md) is the source of truth.
- [spec](/work/shared/spec/SPEC.md) and [gone](missing.md) and [ref]

[ref]: ../../shared/spec/SPEC.md
MD
status=0
bash "$checker" --root "$work/repo" "$work/repo/docs/bad.md" >"$work/bad.out" 2>&1 || status=$?
cat "$work/bad.out"
[ "$status" -eq 1 ] || { echo "FAIL: bad links: exit $status, expected 1"; exit 1; }
for want in "docs/bad.md:1: ../../shared/spec/SPEC.md: links outside the repository" \
            "docs/bad.md:2: /work/shared/spec/SPEC.md: links outside the repository (an absolute path)" \
            "docs/bad.md:2: missing.md: names a file that does not exist" \
            "docs/bad.md:4: ../../shared/spec/SPEC.md: links outside the repository"; do
  grep -qxF "$want" "$work/bad.out" || { echo "FAIL: missing: $want"; exit 1; }
done
echo "check-links self-test: OK"
