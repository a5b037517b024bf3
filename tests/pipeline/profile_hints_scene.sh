#!/usr/bin/env bash
# The shader profile's hints on a whole render (scenes/profile): cells.sl
# gets the hints its habits call for -- its varying loop counter 'o' could
# be uniform (a pow and the loop bookkeeping per point per octave), the
# grain's transform could move out of the loop -- and cells_tuned.sl, the same shader after them, has no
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
python3 - "$tmp/cells.json" "$tmp/cells.err" <<'PY' && ok || bad "cells: hints"
import json, sys
d = json.load(open(sys.argv[1]))
s = next(s for s in d["shaders"] if s["name"] == "cells")
hints = s["hints"]
# Which saving is largest depends on the build (an unoptimised build
# weighs a transform against a pow otherwise): only membership and order
# are checked.
o = [h for h in hints if h["kind"] == "uniform_variable" and h["subject"] == "o"]
assert o and o[0]["file"].endswith("cells.sl") and o[0]["line"] == 37, hints
saved = [h["savedNanoseconds"] for h in hints]
assert saved == sorted(saved, reverse=True), saved
# The terminal summary names the largest hint under its shader.
titles = {"uniform_variable": "could be uniform", "loop_invariant": "loop-invariant", "sparse_if": "sparse varying if"}
top = hints[0]
want = "    hint line %d: %s (%s), saves about" % (top["line"], titles.get(top["kind"], ""), top["subject"])
err = open(sys.argv[2]).read()
assert want in err, (want, err)
PY
"$slc" "scenes/profile/shaders/cells_tuned.sl" -o "$tmp/t.slo" && ! grep -q "^hints" "$tmp/t.slo" && ok ||
  bad "cells_tuned still has hint sites: $(grep -A9 '^hints' "$tmp/t.slo")"
"$slc" "scenes/profile/shaders/cells.sl" -o "$tmp/c.slo" && grep -q '^  uniform_variable 0:37:19 "o"' "$tmp/c.slo" &&
  grep -q '^  loop_invariant 0:39:43 "Pg"' "$tmp/c.slo" && ok || bad "cells lacks its sites: $(grep -A9 '^hints' "$tmp/c.slo")"
"$imgdiff" --threshold 0 "$tmp/cells.exr" "$tmp/cells_tuned.exr" >/dev/null && ok || bad "tuned image differs"
echo "profile_hints_scene: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
