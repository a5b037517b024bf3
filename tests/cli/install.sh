#!/usr/bin/env bash
# The installed renderer: `cmake --install BUILD --prefix DIR` puts reyes,
# slc, slshade, imgdiff, reyes-merge and reyes-farm in DIR/bin, the
# OpenImageIO module in DIR/lib/reyes and the standard shaders (.sl and .slo) in
# DIR/share/reyes/shaders, and the installed commands find the module and
# the shaders relative to themselves: the prefix is moved after the install
# and used from a directory outside the source tree.
#   install.sh CMAKE BUILDDIR SOURCEDIR BUILD_REYES
set -u
cmake=$1 build=$2 root=$3 buildReyes=$4
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
pass=0 fail=0
ok() { pass=$((pass + 1)); }
bad() { echo "FAIL $*"; fail=$((fail + 1)); }

if ! "$cmake" --install "$build" --prefix "$tmp/prefix" >"$tmp/install.log" 2>&1; then
  echo "FAIL cmake --install: $(cat "$tmp/install.log")"; exit 1
fi
for f in bin/reyes bin/slc bin/slshade bin/imgdiff bin/reyes-merge bin/reyes-farm; do
  [ -x "$tmp/prefix/$f" ] && ok || bad "not installed: $f"
done
[ -f "$tmp/prefix/lib/reyes/libreyes_oiio.so" ] && ok || bad "not installed: lib/reyes/libreyes_oiio.so"
# Every standard shader, as source and compiled.
n=0
for sl in "$root"/shaders/*.sl; do
  name=$(basename "$sl" .sl); n=$((n + 1))
  cmp -s "$sl" "$tmp/prefix/share/reyes/shaders/$name.sl" && ok || bad "not installed: $name.sl"
  [ -s "$tmp/prefix/share/reyes/shaders/$name.slo" ] && ok || bad "not installed: $name.slo"
done
[ "$n" -ge 15 ] && ok || bad "only $n standard shaders in $root/shaders"

# Moved elsewhere, and run from a directory of its own.
mv "$tmp/prefix" "$tmp/moved"
p=$tmp/moved
mkdir "$tmp/work"; cd "$tmp/work" || exit 1
shaders=$p/share/reyes/shaders

# reyes-farm runs the reyes and reyes-merge beside it, not those of the PATH:
# the moved prefix's reyes lists the RIB's frames.
printf 'FrameBegin 1\nWorldBegin\nWorldEnd\nFrameEnd\n' >frames.rib
out=$(PATH=/usr/bin:/bin "$p/bin/reyes-farm" --tiles 2x1 --frames 9 frames.rib 2>&1); rc=$?
[ $rc -eq 2 ] && grep -q "frames.rib has no FrameBegin 9 (its frames: 1)" <<<"$out" && ok ||
  bad "installed reyes-farm: rc=$rc $out"

# The installed compiled shaders are readable by the installed slc.
out=$("$p/bin/slc" --info "$shaders/plastic.slo" 2>&1)
grep -q '^surface "plastic"' <<<"$out" && ok || bad "slc --info plastic.slo: $out"

# A plastic sphere under a distant light: the installed reyes types the
# shaders' undeclared parameters (it finds them) and renders the image the
# build tree's reyes renders from the source shaders (the installed
# imgdiff compares them).
scene() {  # scene OUT.exr
  cat <<RIB
Display "$1" "openexr" "rgba"
Format 48 32 1
PixelSamples 2 2
Projection "perspective" "fov" [40]
WorldBegin
LightSource "distantlight" 1 "from" [-1 1 -1] "to" [0 0 0] "lightcolor" [1 0.9 0.8]
Translate 0 0 4
Surface "plastic" "specularcolor" [0.5 0.5 1]
Sphere 1 -1 1 360
WorldEnd
RIB
}
scene "$tmp/work/installed.exr" >installed.rib
scene "$tmp/work/built.exr" >built.rib
out=$("$p/bin/reyes" --check installed.rib 2>&1); rc=$?
[ $rc -eq 0 ] && grep -q '^reyes: 0 error(s), 0 warning(s)' <<<"$out" && ok || bad "installed --check: rc=$rc $out"
out=$("$p/bin/reyes" --profile profile.json installed.rib 2>&1); rc=$?
[ $rc -eq 0 ] && [ -s installed.exr ] && ! grep -q 'error' <<<"$out" && ok || bad "installed render: rc=$rc $out"
# What ran was the installed .slo (compiled from the bare file name), not the
# source tree's .sl (which names its full path).
grep -q '"file": *"plastic.sl"' profile.json && ! grep -q "$root/shaders" profile.json && ok ||
  bad "the profile does not show the installed plastic.slo: $(grep -o '"file": *"[^"]*"' profile.json)"
"$buildReyes" --quiet built.rib && ok || bad "build-tree render failed"
out=$("$p/bin/imgdiff" installed.exr built.exr 2>&1); rc=$?
[ $rc -eq 0 ] && ok || bad "installed and build-tree renders differ: $out"

# A shader that only the moved prefix holds is found by name, by reyes and slshade.
printf 'surface installmark() { Ci = color(0.25, 0.5, 0.75); Oi = 1; }\n' >"$shaders/installmark.sl"
cat >mark.rib <<RIB
Display "mark.exr" "openexr" "rgba"
Format 8 8 1
Projection "orthographic"
WorldBegin
Translate 0 0 5
Surface "installmark"
Patch "bilinear" "P" [-2 2 0  2 2 0  -2 -2 0  2 -2 0]
WorldEnd
RIB
sed 's/Surface "installmark"/Color [0.25 0.5 0.75] Surface "constant"/; s/mark.exr/constant.exr/' mark.rib >constant.rib
out=$("$p/bin/reyes" mark.rib 2>&1); rc=$?
[ $rc -eq 0 ] && ok || bad "installmark render: rc=$rc $out"
"$buildReyes" --quiet constant.rib || bad "constant render failed"
out=$("$p/bin/imgdiff" mark.exr constant.exr 2>&1); rc=$?
[ $rc -eq 0 ] && ok || bad "installmark is not the constant colour (0.25, 0.5, 0.75): $out"
out=$("$p/bin/slshade" --print Ci installmark 2>&1)
[ "$out" = "0.25 0.5 0.75" ] && ok || bad "slshade installmark: $out"

# slshade from the install, the issue's command: plastic by name under the
# standard distant light by name. Light and view are head-on (N.L = N.H = 1),
# so Ci = Kd * intensity + Ks * intensity = 0.3 * 2 + 0.1 * 2.
out=$("$p/bin/slshade" --param Kd=0.3 --param Ks=0.1 --light "distantlight intensity=2" --print Ci plastic 2>&1)
[ "$out" = "0.8 0.8 0.8" ] && ok || bad "slshade plastic under distantlight: $out"

# The installed module serves what needs OpenImageIO (here MakeTexture of
# a binary PPM); it is the moved prefix's: a broken one there is named in
# the error. A TIFF display needs no module: it is written all the same.
printf 'P6\n2 2\n255\n' >in.ppm
printf '\x33\x66\xcc\x33\x66\xcc\x33\x66\xcc\x33\x66\xcc' >>in.ppm
printf 'MakeTexture "in.ppm" "in.tx" "clamp" "clamp" "box" 1 1\n' >make.rib
out=$("$p/bin/reyes" make.rib 2>&1); rc=$?
[ $rc -eq 0 ] && [ -s in.tx ] && ok || bad "MakeTexture from the install: rc=$rc $out"
sed 's/Display "mark.exr" "openexr"/Display "mark.tif" "tiff"/' mark.rib >tiff.rib
printf 'not a shared library\n' >"$p/lib/reyes/libreyes_oiio.so"
out=$("$p/bin/reyes" make.rib 2>&1); rc=$?
[ $rc -eq 1 ] && grep -q "cannot load the OpenImageIO module \"$p/lib/reyes/libreyes_oiio.so\"" <<<"$out" && ok ||
  bad "a broken installed module: rc=$rc $out"
out=$("$p/bin/reyes" tiff.rib 2>&1); rc=$?
[ $rc -eq 0 ] && [ -s mark.tif ] && ok || bad "tiff display from the install, broken module: rc=$rc $out"

# The shaders searched are the moved prefix's, not the source tree's: once
# plastic is gone from there, it is not found, and the error names that path.
rm "$shaders"/plastic.sl*
out=$("$p/bin/reyes" installed.rib 2>&1); rc=$?
[ $rc -eq 1 ] && grep -q "shader \"plastic\": not found in the shader search path \"$shaders\"" <<<"$out" && ok ||
  bad "plastic removed from the install: rc=$rc $out"
out=$("$p/bin/slshade" plastic 2>&1); rc=$?
[ $rc -ne 0 ] && grep -q "not found in the shader search path \".:$shaders\"" <<<"$out" && ok ||
  bad "slshade, plastic removed from the install: rc=$rc $out"

echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
