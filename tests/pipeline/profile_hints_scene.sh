#!/usr/bin/env bash
# The shader profile's hints on a whole render (scenes/profile): cells.sl
# gets the hints its habits call for -- its varying loop counter 'o' could
# be uniform (the largest saving: a pow and the loop bookkeeping per point
# per octave) -- and cells_tuned.sl, the same shader after them, has no
# compiler hint site left and renders the same image bit for bit.
#   profile_hints_scene.sh REYES SLC IMGDIFF SOURCE_DIR
set -uo pipefail
reyes=$1 slc=$2 imgdiff=$3 src=$4
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
pass=0 fail=0
ok() { pass=$((pass + 1)); }
bad() { echo "FAIL $*"; fail=$((fail + 1)); }
cd "$src" || exit 1
for v in cells cells_tuned; do
  sed "s|out/profile-[a-z-]*\.exr|$tmp/$v.exr|" "scenes/profile/$v.rib" >"$tmp/$v.rib"
  "$reyes" --profile "$tmp/$v.json" "$tmp/$v.rib" 2>"$tmp/$v.err" && ok || bad "render of $v failed"
done
# The terminal summary names the largest hint under its shader.
grep -q "^    hint line 37: could be uniform (o), saves about" "$tmp/cells.err" && ok ||
  bad "summary lacks the hint: $(cat "$tmp/cells.err")"
python3 - "$tmp/cells.json" <<'PY' && ok || bad "cells: hints"
import json, sys
d = json.load(open(sys.argv[1]))
s = next(s for s in d["shaders"] if s["name"] == "cells")
hints = s["hints"]
assert hints, "no hints"
top = hints[0]   # the largest saving first
assert top["kind"] == "uniform_variable" and top["subject"] == "o", top
assert top["file"].endswith("cells.sl") and top["line"] == 37, top
saved = [h["savedNanoseconds"] for h in hints]
assert saved == sorted(saved, reverse=True), saved
PY
"$slc" "scenes/profile/shaders/cells_tuned.sl" -o "$tmp/t.slo" && ! grep -q "^hints" "$tmp/t.slo" && ok ||
  bad "cells_tuned still has hint sites: $(grep -A9 '^hints' "$tmp/t.slo")"
"$slc" "scenes/profile/shaders/cells.sl" -o "$tmp/c.slo" && grep -q '^  uniform_variable 0:37:19 "o"' "$tmp/c.slo" &&
  grep -q '^  loop_invariant 0:39:43 "Pg"' "$tmp/c.slo" && ok || bad "cells lacks its sites: $(grep -A9 '^hints' "$tmp/c.slo")"
"$imgdiff" --threshold 0 "$tmp/cells.exr" "$tmp/cells_tuned.exr" >/dev/null && ok || bad "tuned image differs"
echo "profile_hints_scene: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
