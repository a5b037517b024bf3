#!/usr/bin/env bash
# slshade against hand-computed values (the synthetic grid of the README).
set -u
slshade=$(cd "$(dirname "$1")" && pwd)/$(basename "$1") root=$2
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
pass=0 fail=0
expect() {  # expect NAME EXPECTED-TEXT COMMAND...
  local name=$1 want=$2; shift 2
  local got; got=$("$@" 2>/dev/null)
  if [ "$got" == "$want" ]; then pass=$((pass + 1)); else
    echo "FAIL $name:"; echo "  want: $(echo "$want" | tr '\n' '|')"; echo "  got:  $(echo "$got" | tr '\n' '|')"
    fail=$((fail + 1)); fi
}

# u and s run 0..1 across W vertices, v and t across H, u fastest.
printf 'surface uv() { Ci = color(u, v, s * t); Oi = 1; }\n' >"$tmp/uv.sl"
expect "grid u v s t" $'0 0 0\n0.5 0 0\n1 0 0\n0 1 0\n0.5 1 0.5\n1 1 1' \
  "$slshade" --grid 3x2 --print Ci "$tmp/uv.sl"

# matte under a distant light shining down +z onto N = (0,0,-1):
# Ci = Kd * intensity * (N . L) = 0.5 * 2 * 1.
expect "matte, head-on light" $'1 1 1\n1 1 1' \
  "$slshade" --grid 2x1 --param Kd=0.5 --light "$root/shaders/distantlight.sl intensity=2" \
  --print Ci "$root/shaders/matte.sl"
# The light along (1,0,1)/sqrt(2): N . L = 1/sqrt(2), so Ci = 2/sqrt(2).
expect "matte, 45 degree light" "1.41421 1.41421 1.41421" \
  "$slshade" --light "$root/shaders/distantlight.sl intensity=2 from=0,0,0 to=1,0,1" \
  --print Ci "$root/shaders/matte.sl"

# Shaders and lights are looked up by name as reyes does: --shaderpath, the
# current directory, the directory of a shader given as a file, then the
# standard shaders. The issue's command, from a directory holding only a
# copy of plastic.sl: plastic under the standard distant light, head-on
# (N.L = N.H = 1), Ci = Kd + Ks = 0.5 + 0.5.
mkdir "$tmp/work" "$tmp/a" "$tmp/b"
cp "$root/shaders/plastic.sl" "$tmp/work/"
expect "light by name, surface as a file" "1 1 1" \
  bash -c 'cd "$1/work" && "$2" --light "distantlight intensity=1" --print Ci plastic.sl' _ "$tmp" "$slshade"
# Both by name, from a directory holding no shader: Ci = 0.2 * 3 + 0.1 * 3.
expect "surface and light by name" "0.9 0.9 0.9" \
  bash -c 'cd "$1/a" && "$2" --param Kd=0.2 --param Ks=0.1 --light "distantlight intensity=3" --print Ci plastic' \
  _ "$tmp" "$slshade"
# --shaderpath comes first: a distantlight there (a fixed colour, whatever
# its intensity) wins over the standard one; a surface found in the second
# directory of the path.
printf 'light distantlight(float intensity = 1;) { solar(vector(0, 0, 1), 0) { Cl = color(0.25, 0.5, 1); } }\n' \
  >"$tmp/a/distantlight.sl"
printf 'surface lit() { Ci = diffuse(faceforward(normalize(N), I)); Oi = 1; }\n' >"$tmp/b/lit.sl"
expect "--shaderpath before the standard shaders" "0.25 0.5 1" \
  "$slshade" --shaderpath "$tmp/a:$tmp/b" --light "distantlight intensity=7" --print Ci lit
# A light beside the shader given as a file, run from elsewhere.
mv "$tmp/a/distantlight.sl" "$tmp/b/sidelight.sl"
sed -i 's/light distantlight/light sidelight/' "$tmp/b/sidelight.sl"
expect "a light beside the shader file" "0.25 0.5 1" \
  bash -c 'cd "$1/work" && "$2" --light sidelight --print Ci ../b/lit.sl' _ "$tmp" "$slshade"
# A name found nowhere is an error naming the path searched.
out=$("$slshade" --shaderpath "$tmp/a" nosuchshader 2>&1); rc=$?
if [ $rc -ne 0 ] && grep -q "nosuchshader.*not found in the shader search path \"$tmp/a:\.:$root/shaders\"" <<<"$out"; then
  pass=$((pass + 1)); else echo "FAIL unknown shader name: rc=$rc $out"; fail=$((fail + 1)); fi

# Errors exit non-zero and name the place.
printf 'surface bad() { Ci = 1 + ; }\n' >"$tmp/bad.sl"
out=$("$slshade" "$tmp/bad.sl" 2>&1); rc=$?
if [ $rc -ne 0 ] && grep -q "bad.sl:1:26: error:" <<<"$out"; then pass=$((pass + 1)); else
  echo "FAIL compile error: rc=$rc $out"; fail=$((fail + 1)); fi
"$slshade" "$tmp/missing.sl" >/dev/null 2>&1 && { echo "FAIL missing file accepted"; fail=$((fail + 1)); } || pass=$((pass + 1))

# --profile --profile-report DIR prints the counters and writes the HTML
# report: the shader's section, its source line annotated (one execution
# over the 16 points of the 4x4 grid); --profile-report alone counts too.
printf 'surface rep()\n{\n    Ci = color(u, v, 0);\n    Oi = 1;\n}\n' >"$tmp/rep.sl"
out=$("$slshade" --grid 4x4 --profile --profile-report "$tmp/rep" "$tmp/rep.sl" 2>/dev/null); rc=$?
if [ $rc -eq 0 ] && grep -q '^shader rep' <<<"$out" && grep -q '<h2>1\. rep' "$tmp/rep/index.html" &&
   grep -q '<td class="src">    Ci = color(u, v, 0);</td>' "$tmp/rep/index.html" &&
   grep -q "<tr id=\"s0-f0-l3\" class=\"ran\">.*<td>100.0%</td><td>16.0</td>" "$tmp/rep/index.html"; then
  pass=$((pass + 1)); else echo "FAIL --profile --profile-report: rc=$rc $out"; fail=$((fail + 1)); fi
out=$("$slshade" --grid 4x4 --profile-report "$tmp/rep2" "$tmp/rep.sl" 2>/dev/null); rc=$?
if [ $rc -eq 0 ] && [ -z "$out" ] && grep -q '<tr id="s0-f0-l3" class="ran">' "$tmp/rep2/index.html"; then
  pass=$((pass + 1)); else echo "FAIL --profile-report alone: rc=$rc $out"; fail=$((fail + 1)); fi

echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
