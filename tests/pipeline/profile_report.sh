#!/usr/bin/env bash
# `reyes --profile-report DIR` opened in headless Chromium: the page loads as
# a plain file, the shader's section is there, and the first row of the
# "Hottest lines" table is the line that is hot by construction (the noise()
# loop of tests/pipeline/profile_report/profile_hot.sl, marked HOT); a
# screenshot of it is a PNG of the window's size.
set -u
reyes=$1 root=$2
data=$root/tests/pipeline/profile_report
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
pass=0 fail=0
ok() { pass=$((pass + 1)); }
bad() { echo "FAIL $*"; fail=$((fail + 1)); }

chromium=$(command -v chromium || true)
if [ -z "$chromium" ]; then
  echo "FAIL chromium is missing: run scripts/install-deps.sh (Debian's chromium renders the report headless)"
  exit 1
fi
# Chromium keeps its profile, caches and crash reports in a scratch home.
export HOME=$tmp/home XDG_CONFIG_HOME=$tmp/home/.config XDG_CACHE_HOME=$tmp/home/.cache
mkdir -p "$HOME"
chrome() { timeout 120 "$chromium" --headless --no-sandbox --disable-gpu --user-data-dir="$tmp/chrome" "$@"; }

# The hot line, found in the shader's text rather than assumed.
hot=$(grep -n 'HOT \*/' "$data/profile_hot.sl" | cut -d: -f1)
[ -n "$hot" ] && ok || bad "no HOT line in profile_hot.sl"

# Render with both outputs: the JSON profile and the report.
out=$(cd "$tmp" && "$reyes" --shaderpath "$data" --profile "$tmp/prof.json" --profile-report "$tmp/report" \
        "$data/profile_hot.rib" 2>&1); rc=$?
[ $rc -eq 0 ] && [ -s "$tmp/report/index.html" ] && [ -s "$tmp/prof.json" ] && ok || bad "render: rc=$rc $out"
[ ! -e "$tmp/report/index.html.tmp" ] && ok || bad "temporary report left behind"
# The terminal summary names the hot line first under its shader.
first=$(grep -A1 '^  profile_hot ' <<<"$out" | sed -n 2p)
grep -Eq "^    line $hot +[0-9.]+ ms" <<<"$first" && ok || bad "summary's first line is not line $hot: $out"

# A report that cannot be written (its directory would sit under a file) is an error.
touch "$tmp/afile"
out=$(cd "$tmp" && "$reyes" --quiet --shaderpath "$data" --profile-report "$tmp/afile/report" \
        "$data/profile_hot.rib" 2>&1); rc=$?
[ $rc -eq 1 ] && grep -q 'error: --profile-report' <<<"$out" && ok || bad "unwritable report: rc=$rc $out"

# The DOM as Chromium loaded it.
chrome --dump-dom "file://$tmp/report/index.html" >"$tmp/dom.html" 2>"$tmp/chrome.log"; rc=$?
[ $rc -eq 0 ] && [ -s "$tmp/dom.html" ] && ok || bad "chromium --dump-dom: rc=$rc $(tail -5 "$tmp/chrome.log")"
grep -q '<section class="shader" id="s0">' "$tmp/dom.html" && grep -q '<h2>1\. profile_hot' "$tmp/dom.html" && ok ||
  bad "no profile_hot section first in the loaded page"
grep -q '<h2>2\. distantlight' "$tmp/dom.html" && ok || bad "no distantlight section in the loaded page"
# First body row of the Hottest-lines table: its location cell.
firstloc=$(tr -d '\n' <"$tmp/dom.html" | grep -o 'id="hottest">.*' | grep -o '<td class="l loc">[^<]*<a [^>]*>[^<]*</a>' |
             head -1 | sed 's/.*>\([^<]*\)<\/a>$/\1/')
[ "$firstloc" = "$data/profile_hot.sl:$hot" ] && ok ||
  bad "first hottest line is '$firstloc', not $data/profile_hot.sl:$hot"
grep -q '<script' "$tmp/dom.html" && bad "the page has a script" || ok

# A screenshot: a PNG of the window's size (IHDR width and height), not blank-small.
chrome --screenshot="$tmp/shot.png" --window-size=1280,2000 "file://$tmp/report/index.html" \
  >"$tmp/shot.log" 2>&1; rc=$?
[ $rc -eq 0 ] && [ -f "$tmp/shot.png" ] && ok || bad "chromium --screenshot: rc=$rc $(tail -5 "$tmp/shot.log")"
magic=$(od -An -tx1 -N8 "$tmp/shot.png" 2>/dev/null | tr -d ' \n')
[ "$magic" = 89504e470d0a1a0a ] && ok || bad "screenshot is not a PNG (magic $magic)"
size=$(od -An -tu1 -j16 -N8 "$tmp/shot.png" 2>/dev/null |
         awk '{ printf "%dx%d", (($1 * 256 + $2) * 256 + $3) * 256 + $4, (($5 * 256 + $6) * 256 + $7) * 256 + $8 }')
[ "$size" = 1280x2000 ] && ok || bad "screenshot is $size, not 1280x2000"
bytes=$(stat -c %s "$tmp/shot.png" 2>/dev/null || echo 0)
[ "$bytes" -gt 20000 ] && ok || bad "screenshot has only $bytes bytes"

echo "profile_report: $pass passed, $fail failed"
[ $fail -eq 0 ]
