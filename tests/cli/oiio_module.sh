#!/usr/bin/env bash
# OpenImageIO is a module `reyes` loads only when a render needs it
# (oiio/loader.h): the executable does not link it, and when the module
# cannot be loaded the features that need it fail with an error naming the
# module and why, while the rest of the render goes on.
set -u
reyes=$1
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
pass=0 fail=0
ok() { pass=$((pass + 1)); }
bad() { echo "FAIL $*"; fail=$((fail + 1)); }

# Neither the executable nor anything it links needs OpenImageIO.
if command -v ldd >/dev/null; then
  n=$(ldd "$reyes" | grep -c 'libOpenImageIO')
  [ "$n" -eq 0 ] && ok || bad "reyes links OpenImageIO: $(ldd "$reyes" | grep libOpenImageIO)"
fi

# A map to make and read (binary PPM, written by hand), a shader that reads
# it, and a scene with an EXR and a TIFF display.
printf 'P6\n2 2\n255\n' >"$tmp/in.ppm"
printf '\x33\x66\xcc\x33\x66\xcc\x33\x66\xcc\x33\x66\xcc' >>"$tmp/in.ppm"
printf 'surface lookup(string map = "") { Ci = color texture(map, s, t); Oi = 1; }\n' >"$tmp/lookup.sl"
cat >"$tmp/scene.rib" <<RIB
MakeTexture "$tmp/in.ppm" "$tmp/in.tx" "clamp" "clamp" "box" 1 1
Display "$tmp/out.exr" "openexr" "rgba"
Display "+$tmp/out.tif" "tiff" "rgba"
Format 16 16 1
Projection "orthographic"
WorldBegin
Surface "lookup" "string map" ["$tmp/in.ppm"]
Translate 0 0 5
Patch "bilinear" "P" [-2 -2 0  2 -2 0  -2 2 0  2 2 0]
WorldEnd
RIB

# With the module beside the executable: everything is made and written.
out=$("$reyes" --quiet --shaderpath "$tmp" "$tmp/scene.rib" 2>&1); rc=$?
[ $rc -eq 0 ] && [ -s "$tmp/out.exr" ] && [ -s "$tmp/out.tif" ] && [ -s "$tmp/in.tx" ] && ok ||
  bad "with the module: rc=$rc out=$out"
rm -f "$tmp/out.exr" "$tmp/out.tif" "$tmp/in.tx"

# With REYES_OIIO_MODULE naming a file that is not there, and one that is
# not a module: MakeTexture and the lookup fail with the module's path and
# the loader's reason; the EXR and the TIFF (libtiff, no module) are still
# written; exit 1, no crash.
printf 'not a shared library\n' >"$tmp/junk.so"
for module in "$tmp/none/libreyes_oiio.so" "$tmp/junk.so"; do
  out=$(REYES_OIIO_MODULE=$module "$reyes" --shaderpath "$tmp" "$tmp/scene.rib" 2>&1); rc=$?
  [ $rc -eq 1 ] && ok || bad "$module: rc=$rc (want 1) out=$out"
  n=$(grep -c "error: .*cannot load the OpenImageIO module \"$module\": " <<<"$out")
  [ "$n" -eq 2 ] && ok || bad "$module: want 2 errors naming the module (MakeTexture, texture maps), got $n: $out"
  grep -q "MakeTexture: cannot load" <<<"$out" && ok || bad "$module: MakeTexture error: $out"
  grep -q "texture maps: cannot load" <<<"$out" && ok || bad "$module: lookup error: $out"
  [ -s "$tmp/out.exr" ] && [ -s "$tmp/out.tif" ] && [ ! -e "$tmp/in.tx" ] && ok ||
    bad "$module: want out.exr and out.tif only: $(ls "$tmp")"
  rm -f "$tmp/out.exr" "$tmp/out.tif"
done
out=$(REYES_OIIO_MODULE=$tmp/none.so "$reyes" "$tmp/scene.rib" 2>&1)
grep -q "No such file" <<<"$out" && ok || bad "missing module: no dlerror reason: $out"

# A render that needs no OpenImageIO never looks for the module.
printf 'Display "%s/plain.exr" "openexr" "rgba"\nFormat 8 8 1\nWorldBegin\nSphere 1 -1 1 360\nWorldEnd\n' "$tmp" >"$tmp/plain.rib"
out=$(REYES_OIIO_MODULE=$tmp/none.so "$reyes" "$tmp/plain.rib" 2>&1); rc=$?
[ $rc -eq 0 ] && [ -s "$tmp/plain.exr" ] && [ -z "$out" ] && ok || bad "EXR-only render: rc=$rc out=$out"

# Nor does one that writes TIFF, PNG, a framebuffer PNG and a depth map.
cat >"$tmp/ldr.rib" <<RIB
Display "$tmp/ldr.tif" "tiff" "rgba"
Display "+$tmp/ldr.png" "png" "rgba"
Display "+$tmp/view" "framebuffer" "rgb"
Display "+$tmp/ldr.z" "zfile" "z"
Format 8 8 1
WorldBegin
Sphere 1 -1 1 360
WorldEnd
RIB
out=$(REYES_OIIO_MODULE=$tmp/none.so "$reyes" --quiet "$tmp/ldr.rib" 2>&1); rc=$?
[ $rc -eq 0 ] && [ -s "$tmp/ldr.tif" ] && [ -s "$tmp/ldr.png" ] && [ -s "$tmp/view.png" ] && [ -s "$tmp/ldr.z" ] &&
  ! grep -q 'cannot load' <<<"$out" && ok || bad "TIFF/PNG/zfile render without the module: rc=$rc out=$out"

echo "oiio_module: $pass passed, $fail failed"
[ $fail -eq 0 ]
