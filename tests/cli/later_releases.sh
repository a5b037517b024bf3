#!/usr/bin/env bash
# Renders each RIB file of later_releases/ written for later RenderMan
# releases or other renderers (the base_*.rib files are the plain scenes
# they reduce to). A case's header says what it must give:
#   # warning: TEXT          a warning holding TEXT, exactly once
#   # warnings N: TEXT       ... exactly N times (once per render)
#   # compare: IMG BASE BIMG IMG is written and equals BIMG, the image of
#                            BASE rendered on its own (imgdiff, exact)
#   # catrib: TEXT           `reyes --catrib` prints a line holding TEXT
#   # not-rendered: N        `reyes --check` counts N requests not rendered
# Every case exits 0, reports no error and no warning it does not list.
set -u
reyes=$1 imgdiff=$2
here=$(cd "$(dirname "$0")/later_releases" && pwd)
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
pass=0 fail=0
ok() { pass=$((pass + 1)); }
bad() { echo "FAIL $*"; fail=$((fail + 1)); }
for f in "$here"/*.rib; do
  name=$(basename "$f")
  case $name in base_*) continue ;; esac
  dir="$tmp/${name%.rib}"; mkdir -p "$dir"
  err=$(cd "$dir" && "$reyes" "$f" 2>&1 >/dev/null); rc=$?
  [ $rc -eq 0 ] && ok || { bad "$name: exit $rc"; echo "$err" | head -5; }
  ! grep -q ': error:' <<<"$err" && ok || bad "$name: errors: $(grep ': error:' <<<"$err" | head -3)"
  expected=0
  while IFS= read -r line; do
    n=1 text=${line#\# warning: }
    if [[ $line == "# warnings "* ]]; then
      n=${line#\# warnings }; n=${n%%:*}; text=${line#\# warnings *: }
    fi
    expected=$((expected + n))
    got=$(grep -F -- ": warning: $text" <<<"$err" | wc -l)
    [ "$got" -eq "$n" ] && ok || bad "$name: warning '$text' given $got times, expected $n"
  done < <(grep -E '^# warning(s [0-9]+)?: ' "$f")
  total=$(grep -c ': warning:' <<<"$err")
  [ "$total" -eq "$expected" ] && ok || { bad "$name: $total warnings, expected $expected:"; echo "$err"; }
  while read -r _ _ img base bimg; do
    [ -f "$dir/$img" ] || { bad "$name: $img not written"; continue; }
    bdir="$tmp/base_${base%.rib}"
    if [ ! -d "$bdir" ]; then
      mkdir -p "$bdir"
      (cd "$bdir" && "$reyes" --quiet "$here/$base") || bad "$name: $base failed"
    fi
    out=$("$imgdiff" "$dir/$img" "$bdir/$bimg" 2>&1) && ok || bad "$name: $img differs from $base's $bimg: $out"
  done < <(grep '^# compare: ' "$f")
  while IFS= read -r line; do
    text=${line#\# catrib: }
    (cd "$dir" && "$reyes" --catrib "$f" 2>/dev/null) | grep -qF -- "$text" && ok || bad "$name: --catrib has no '$text'"
  done < <(grep '^# catrib: ' "$f")
  while read -r _ _ n; do
    summary=$(cd "$dir" && "$reyes" --check "$f" 2>&1 | tail -n 1)
    grep -qF -- " $n request(s) not rendered" <<<"$summary" && ok || bad "$name: --check says '$summary', expected $n not rendered"
  done < <(grep '^# not-rendered: ' "$f")
done
echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
