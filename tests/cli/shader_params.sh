#!/usr/bin/env bash
# Shader parameters typed by the shader itself (PRMan's rule): an undeclared
# parameter of a shader request takes the type the shader declares, with the
# shader found by name in the shader search path, as NAME.sl compiled on
# demand or as NAME.slo. Checked through `reyes --check` and `--catrib`.
set -u
reyes=$1 slc=$2
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
pass=0 fail=0
ok() { pass=$((pass + 1)); }
bad() { echo "FAIL $*"; fail=$((fail + 1)); }

mkdir -p "$tmp/sl" "$tmp/slo"
printf 'displacement mydisp(float amount = 0.1; string label = "") { P += amount * normalize(N); }\n' >"$tmp/sl/mydisp.sl"
printf 'surface tinted(color tint = 1; float weights[2] = {0, 0}) { Ci = tint; Oi = 1; }\n' >"$tmp/tinted.sl"
"$slc" -o "$tmp/slo/tinted.slo" "$tmp/tinted.sl" >/dev/null 2>&1 || bad "slc tinted.sl"
paths="$tmp/sl:$tmp/slo"

cat >"$tmp/good.rib" <<'RIB'
WorldBegin
Displacement "mydisp" "amount" [0.2] "label" "bumps"
Surface "tinted" "tint" [1 0 0] "weights" [0.5 0.25]
Sphere 1 -1 1 360
WorldEnd
RIB
out=$("$reyes" --check --shaderpath "$paths" "$tmp/good.rib" 2>&1); rc=$?
[ $rc -eq 0 ] && ! grep -qE 'warning:|error:' <<<"$out" && ok || bad "--check of typed parameters: rc=$rc $out"

# --catrib declares each of them inline, as the shader does; its output reads back the same.
out=$("$reyes" --catrib --shaderpath "$paths" "$tmp/good.rib" 2>"$tmp/err"); rc=$?
[ $rc -eq 0 ] && [ ! -s "$tmp/err" ] && ok || bad "--catrib: rc=$rc $(cat "$tmp/err")"
grep -qF 'Displacement "mydisp" "uniform float amount" [0.2] "uniform string label" ["bumps"]' <<<"$out" && ok ||
  bad "catrib of the .sl shader's parameters: $out"
grep -qF 'Surface "tinted" "uniform color tint" [1 0 0] "uniform float[2] weights" [0.5 0.25]' <<<"$out" && ok ||
  bad "catrib of the .slo shader's parameters: $out"
again=$("$reyes" --catrib - <<<"$out" 2>&1)
[ "$again" = "$out" ] && ok || bad "catrib of catrib output differs: $again"

# Option "searchpath" "shader" finds the shader as well as --shaderpath.
printf 'Option "searchpath" "shader" ["%s:&"]\nWorldBegin\nDisplacement "mydisp" "amount" [0.2]\nWorldEnd\n' "$tmp/sl" >"$tmp/opt.rib"
out=$("$reyes" --catrib "$tmp/opt.rib" 2>&1)
grep -qF '"uniform float amount" [0.2]' <<<"$out" && ok || bad "catrib with Option searchpath: $out"

# A value that does not fit the shader's declaration is an error at its line;
# a name the shader does not have is a warning naming it.
printf 'WorldBegin\nDisplacement "mydisp" "amount" "high"\nSurface "tinted" "tint" [1 0]\nSurface "tinted" "shine" [1]\nWorldEnd\n' >"$tmp/bad.rib"
out=$("$reyes" --check --shaderpath "$paths" "$tmp/bad.rib" 2>&1); rc=$?
[ $rc -eq 1 ] && ok || bad "mismatches: exit $rc, expected 1"
grep -q "bad.rib:2: error: .*'amount'" <<<"$out" && ok || bad "string for a float: $out"
grep -q "bad.rib:3: error: .*'tint'" <<<"$out" && ok || bad "2 values for a color: $out"
grep -q "bad.rib:4: warning: .*'shine'" <<<"$out" && ! grep -q "bad.rib:4: error" <<<"$out" && ok ||
  bad "unknown name: $out"

# Without the shader, --check reports the parameter it cannot type; --catrib
# warns and writes it by its bare name.
printf 'WorldBegin\nDisplacement "nowhere" "amount" [0.2]\nWorldEnd\n' >"$tmp/none.rib"
out=$("$reyes" --check "$tmp/none.rib" 2>&1); rc=$?
[ $rc -eq 1 ] && grep -q "none.rib:2: error: .*'amount'.*nowhere" <<<"$out" && ok || bad "missing shader --check: rc=$rc $out"
out=$("$reyes" --catrib "$tmp/none.rib" 2>"$tmp/err"); rc=$?
[ $rc -eq 0 ] && grep -qF 'Displacement "nowhere" "amount" [0.2]' <<<"$out" &&
  grep -q "none.rib:2: warning: .*'amount'" "$tmp/err" && ok || bad "missing shader --catrib: rc=$rc $out $(cat "$tmp/err")"

echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
