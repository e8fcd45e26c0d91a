#!/usr/bin/env bash
# Fails when a Markdown file of the repository links outside the repository or to a file that
# does not exist: someone who clones the project must be able to follow every link.
#
#   bash tools/check-links.sh [--root DIR] [FILE.md ...]
#
#   --root DIR  the repository root (default: the folder above this script)
#   FILE.md     the files to check (default: every *.md in the repository that git tracks or
#               would track, i.e. not ignored; without git, every *.md outside build/)
#
# What is checked, outside code and math (fenced blocks, `inline code`, $$ blocks and $inline$
# math are skipped):
#  - inline links and images, [text](target) and ![alt](target), reference definitions
#    "[label]: target", and HTML href="target" / src="target";
#  - a target that is a web address (http:, https:, mailto:) or only an anchor (#...) is fine;
#  - file:// targets and absolute paths (/...) are outside the repository: refused;
#  - a relative target is resolved from the folder of the Markdown file (anchor and query cut);
#    it must stay inside the root and name an existing file or folder.
# Anchors inside another file are not checked (GitHub's heading ids are its own business).
#
# Prints one line per problem, "FILE:LINE: target: why", and exits 1 when there is one, 0 when
# every link is good, 2 on bad usage. Needs bash and python3 (tools/dev.sh installs both).
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
files=()
while [ $# -gt 0 ]; do
  case "$1" in
    --root)
      [ $# -ge 2 ] || { echo "check-links: --root needs a folder" >&2; exit 2; }
      root="$(cd "$2" && pwd)"; shift ;;
    -h|--help) sed -n '2,22p' "${BASH_SOURCE[0]}"; exit 0 ;;
    -*) echo "check-links: unknown option $1" >&2; exit 2 ;;
    *) files+=("$1") ;;
  esac
  shift
done

if [ ${#files[@]} -eq 0 ]; then
  if git -C "$root" rev-parse --show-toplevel >/dev/null 2>&1; then
    mapfile -t files < <(cd "$root" && git ls-files --cached --others --exclude-standard -- '*.md' |
                         sort -u | sed "s|^|$root/|")
  else
    mapfile -t files < <(find "$root" -name build -prune -o -name '*.md' -print | sort)
  fi
fi
[ ${#files[@]} -gt 0 ] || { echo "check-links: no Markdown files under $root" >&2; exit 2; }

exec python3 - "$root" "${files[@]}" <<'PY'
import os, re, sys

root = os.path.realpath(sys.argv[1])
problems = 0

LINK = re.compile(r'!?\[(?:[^\]\\]|\\.)*\]\(\s*<?([^)\s>]*)>?(?:\s+"[^"]*")?\s*\)')
REFDEF = re.compile(r'^\s{0,3}\[[^\]]+\]:\s*<?(\S+?)>?(?:\s+.*)?$')
HTML = re.compile(r'\b(?:href|src)\s*=\s*["\']([^"\']*)["\']', re.I)
FENCE = re.compile(r'^\s{0,3}(`{3,}|~{3,})')
WEB = re.compile(r'^(?:https?:|mailto:)', re.I)


def strip_code_and_math(line):
    # `code`, ``code`` and $math$ (where [g](t) is not a link): blanked out.
    line = re.sub(r'(`+)(.+?)\1', lambda m: ' ' * len(m.group(0)), line)
    return re.sub(r'\$[^$\s][^$]*\$', lambda m: ' ' * len(m.group(0)), line)


def check(md, lineno, target):
    global problems
    why = None
    if not target or target.startswith('#') or WEB.match(target):
        return
    if target.lower().startswith('file:') or target.startswith('/') or re.match(r'^[a-z]:[\\/]', target, re.I):
        why = 'links outside the repository (an absolute path)'
    elif re.match(r'^[a-z][a-z0-9+.-]*:', target, re.I):
        why = 'is not a web address or a file of the repository'
    else:
        path = re.split(r'[#?]', target, 1)[0]
        full = os.path.realpath(os.path.join(os.path.dirname(md), path))
        if os.path.commonpath([full, root]) != root:
            why = 'links outside the repository'
        elif not os.path.exists(full):
            why = 'names a file that does not exist'
    if why:
        problems += 1
        print(f'{os.path.relpath(md, root)}:{lineno}: {target}: {why}')


for md in sys.argv[2:]:
    md = os.path.realpath(md)
    try:
        text = open(md, encoding='utf-8').read()
    except OSError as e:
        problems += 1
        print(f'{md}: cannot be read ({e.strerror})')
        continue
    fence = None
    math = False
    for lineno, line in enumerate(text.splitlines(), 1):
        if not fence and line.strip().startswith('$$'):
            # A display block: "$$" alone opens or closes it; "$$ ... $$" on one line is whole.
            one_line = line.strip() != '$$' and line.strip().endswith('$$')
            if not one_line:
                math = not math
            continue
        if math:
            continue
        m = FENCE.match(line)
        if fence:
            if m and m.group(1)[0] == fence[0] and len(m.group(1)) >= len(fence):
                fence = None
            continue
        if m:
            fence = m.group(1)
            continue
        line = strip_code_and_math(line)
        for target in LINK.findall(line):
            check(md, lineno, target)
        for target in HTML.findall(line):
            check(md, lineno, target)
        d = REFDEF.match(line)
        if d:
            check(md, lineno, d.group(1))

if problems:
    print(f'check-links: {problems} broken or outside link(s)', file=sys.stderr)
    sys.exit(1)
PY
