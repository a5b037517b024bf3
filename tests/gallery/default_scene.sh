#!/usr/bin/env bash
# The README's default scene (scenes/default.rib) renders cleanly and shows
# what it promises: six primitive types, the four standard light types,
# plastic, matte, metal and painted surfaces and a displacement whose bound
# holds, and no pixel is overexposed (every channel stays within [0, 1]).
set -u
reyes=$1 root=$2
source "$(dirname "$0")/lib.sh"
command -v oiiotool >/dev/null || { echo "oiiotool is missing (openimageio-tools)"; exit 1; }

# The scene names its shader paths and its image relative to the repository
# root: give it a root of its own whose out/ is scratch.
ln -s "$root/shaders" "$tmp/shaders"
ln -s "$root/scenes" "$tmp/scenes"
mkdir "$tmp/out"
(cd "$tmp" && "$reyes" --stats scenes/default.rib) >"$tmp/log" 2>&1; rc=$?
[ $rc -eq 0 ] && [ -s "$tmp/out/default.exr" ] && ok || bad "render failed (rc $rc): $(cat "$tmp/log")"
grep -Eq ': (warning|error):' "$tmp/log" && bad "warnings or errors: $(grep -E ': (warning|error):' "$tmp/log")" || ok

for kind in Cone Cylinder Disk Patch Sphere Torus; do
  grep -Eq "^  $kind +1\$" "$tmp/log" && ok || bad "no $kind in the scene's --stats"
done
grep -Eq '^reyes: world 1 .*: 6 primitives, 4 lights$' "$tmp/log" && ok || bad "not 6 primitives and 4 lights"
for shader in ambientlight distantlight pointlight spotlight; do
  grep -q "LightSource \"$shader\"" "$root/scenes/default.rib" && ok || bad "no $shader"
done
for shader in plastic matte metal painted_checker; do
  grep -q "Surface \"$shader\"" "$root/scenes/default.rib" && ok || bad "no $shader surface"
done
grep -q '^    Displacement "gallery_' "$root/scenes/default.rib" && ok || bad "no gallery displacement"
v=$(sed -n 's/^  displacement violations  *\([0-9]*\).*/\1/p' "$tmp/log")
[ "$v" = 0 ] && ok || bad "displacement bound violated ($v)"

# Exposure: nothing above 1 in any channel, and the lit scene is not dark.
over=$(oiiotool "$tmp/out/default.exr" --ch R,G,B --rangecheck 0,0,0 1,1,1 2>/dev/null | awk '/> 1,1,1/ { print $1 }')
[ "$over" = 0 ] && ok || bad "${over:-unknown} pixels are overexposed (a channel above 1)"
mean=$(oiiotool --stats "$tmp/out/default.exr" 2>/dev/null | awk '/Stats Avg:/ { print ($3 + $4 + $5) / 3 }')
awk "BEGIN { exit !(${mean:-0} > 0.08) }" && ok || bad "the image is too dark: mean $mean"
finish
