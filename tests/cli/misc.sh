#!/usr/bin/env bash
# Command-line behaviour of `reyes` beyond --check of single files.
set -u
reyes=$1 root=$2
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
pass=0 fail=0
ok() { pass=$((pass + 1)); }
bad() { echo "FAIL $*"; fail=$((fail + 1)); }

# Standard input.
if printf 'WorldBegin\nSphere 1 -1 1 360\nWorldEnd\n' | "$reyes" --check --quiet -; then ok; else bad "stdin: --check - failed"; fi

# Several files read as one stream: a Declare in the first serves the second.
printf 'Declare "gloss" "uniform float"\n' >"$tmp/a.rib"
printf 'WorldBegin\nSurface "plastic" "gloss" [2]\nWorldEnd\n' >"$tmp/b.rib"
out=$("$reyes" --check "$tmp/a.rib" "$tmp/b.rib" 2>&1); rc=$?
[ $rc -eq 0 ] && ! grep -q "gloss" <<<"$out" && ok || bad "two files as one stream: rc=$rc $out"
# Alone, "gloss" is typed by the shader, which has no such parameter: a warning naming it.
out=$("$reyes" --check "$tmp/b.rib" 2>&1); rc=$?
[ $rc -eq 0 ] && grep -q "b.rib:2: warning: .*'gloss'" <<<"$out" && ok || bad "undeclared 'gloss' alone: rc=$rc $out"

# gzip-compressed RIB.
gzip -c "$root/scenes/default.rib" >"$tmp/default.rib.gz"
if (cd "$root" && "$reyes" --check --quiet "$tmp/default.rib.gz"); then ok; else bad "gzip input"; fi

# --strict stops at the first error: the second error is never reported.
printf 'Frobnicate\nWorldBegin\nAttributeEnd\nWorldEnd\n' >"$tmp/two.rib"
n=$("$reyes" --check --quiet "$tmp/two.rib" 2>&1 | grep -c ': error:')
[ "$n" -eq 2 ] && ok || bad "expected 2 errors without --strict, got $n"
n=$("$reyes" --check --strict --quiet "$tmp/two.rib" 2>&1 | grep -c ': error:')
[ "$n" -eq 1 ] && ok || bad "expected 1 error with --strict, got $n"

# A missing file is an error naming it, not a crash.
out=$("$reyes" --check "$tmp/nothere.rib" 2>&1); rc=$?
[ $rc -eq 1 ] && grep -q "nothere.rib" <<<"$out" && ok || bad "missing file: rc=$rc out=$out"

# Rendering writes the image named by Display (and nothing under that name on failure).
printf 'Display "%s/r.exr" "openexr" "rgba"\nFormat 32 24 1\nProjection "perspective" "fov" [40]\nWorldBegin\nTranslate 0 0 5\nSurface "constant"\nSphere 1 -1 1 360\nWorldEnd\n' "$tmp" >"$tmp/r.rib"
out=$("$reyes" --quiet "$tmp/r.rib" 2>&1); rc=$?
[ $rc -eq 0 ] && [ -s "$tmp/r.exr" ] && ok || bad "render: rc=$rc out=$out"
printf 'Display "%s/nodir/r.exr" "openexr" "rgba"\nFormat 8 8 1\nWorldBegin\nWorldEnd\n' "$tmp" >"$tmp/bad.rib"
"$reyes" --quiet "$tmp/bad.rib" >/dev/null 2>&1; rc=$?
[ $rc -eq 1 ] && [ ! -e "$tmp/nodir/r.exr" ] && ok || bad "render into a missing directory: rc=$rc"

# Usage errors exit 2; --version and --help exit 0.
"$reyes" >/dev/null 2>&1; rc=$?; [ $rc -eq 2 ] && ok || bad "no arguments: rc=$rc"
"$reyes" --threads 0 x.rib >/dev/null 2>&1; rc=$?; [ $rc -eq 2 ] && ok || bad "--threads 0: rc=$rc"
"$reyes" --version | grep -q '^reyes ' && ok || bad "--version"
"$reyes" --help | grep -q -- '--catrib' && ok || bad "--help"

# --catrib writes declarations inline.
out=$(printf 'Declare "gloss" "uniform float"\nSurface "plastic" "gloss" [2]\n' | "$reyes" --catrib -)
grep -qF 'Surface "plastic" "uniform float gloss" [2]' <<<"$out" && ok || bad "catrib inline declaration: $out"

# Options and attributes the renderer does not know are warnings, once per
# name per render; --strict still stops only at errors.
printf 'Option "foo" "bar" [1]\nWorldBegin\nAttribute "visibility" "camera" [1]\nAttribute "visibility" "camera" [0]\nWorldEnd\nWorldBegin\nAttribute "visibility" "camera" [1]\nWorldEnd\n' >"$tmp/vendor.rib"
out=$("$reyes" --check --strict "$tmp/vendor.rib" 2>&1); rc=$?
[ $rc -eq 0 ] && ok || bad "unknown options: exit $rc, expected 0: $out"
[ "$(grep -c 'vendor.rib:1: warning: Option "foo"' <<<"$out")" -eq 1 ] && ok || bad "Option foo warned about: $out"
[ "$(grep -c 'warning: Attribute "visibility"' <<<"$out")" -eq 2 ] && ok || bad "visibility: once per render: $out"
! grep -q 'error:' <<<"$out" && ok || bad "unknown options gave errors: $out"
# --catrib writes an undeclared Option parameter by its bare name, with a warning.
out=$("$reyes" --catrib "$tmp/vendor.rib" 2>"$tmp/err")
grep -qxF 'Option "foo" "bar" [1]' <<<"$out" && grep -q "vendor.rib:1: warning: .*'bar'" "$tmp/err" && ok ||
  bad "catrib of an undeclared option: $out $(cat "$tmp/err")"

# Requests parsed but not rendered: one warning per request name per render,
# with the count, reported by --check and counted by --stats.
nu='Blobby 1 [1001 0] [1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1] [""]'
printf 'Display "%s/nr.exr" "openexr" "rgba"\nFormat 16 16 1\nWorldBegin\n%s\n%s\nInterior "water"\nSphere 1 -1 1 360\nWorldEnd\n' \
  "$tmp" "$nu" "$nu" >"$tmp/nr.rib"
out=$("$reyes" --check "$tmp/nr.rib" 2>&1); rc=$?
[ $rc -eq 0 ] && ok || bad "not rendered --check: exit $rc: $out"
[ "$(grep -c 'nr.rib:4: warning: Blobby is not rendered yet; 2 skipped' <<<"$out")" -eq 1 ] && ok || bad "Blobby warning: $out"
grep -q 'nr.rib:6: warning: Interior is not rendered yet; 1 skipped' <<<"$out" && ok || bad "Interior warning: $out"
grep -q ', 3 request(s) not rendered$' <<<"$out" && ok || bad "--check summary: $out"
out=$("$reyes" --stats "$tmp/nr.rib" 2>&1); rc=$?
[ $rc -eq 0 ] && grep -qE '^ +Blobby +2 \(first at .*nr.rib:4\)' <<<"$out" && grep -qE '^ +Interior +1 \(first at' <<<"$out" && ok ||
  bad "not rendered --stats: rc=$rc $out"

# --crop renders that window as the image's data window; bad bounds are a
# usage error (exit 2) that names the option, and nothing is written.
out=$("$reyes" --quiet --crop 0.25 0.75 0 0.5 "$tmp/r.rib" 2>&1); rc=$?
[ $rc -eq 0 ] && [ -s "$tmp/r.exr" ] && ok || bad "--crop render: rc=$rc out=$out"
rm -f "$tmp/r.exr"
for args in "0.5 0.2 0 1" "0 1 0 nan" "0 1e38 0 1" "-0.1 1 0 1" "0 1 0" "0 x 0 1"; do
  out=$("$reyes" --quiet --crop $args "$tmp/r.rib" 2>&1); rc=$?
  [ $rc -eq 2 ] && grep -q -- "--crop" <<<"$out" && [ ! -e "$tmp/r.exr" ] && ok || bad "--crop $args: rc=$rc out=$out"
done

# --display-suffix writes NAME.SUFFIX.EXT, --manifest lists it (the RIB's
# name, a tab, the file written); a bad suffix is a usage error; a failed
# render writes no manifest; --frame of a frame the stream lacks is an error.
out=$("$reyes" --quiet --display-suffix t7 --manifest "$tmp/m.txt" "$tmp/r.rib" 2>&1); rc=$?
[ $rc -eq 0 ] && [ -s "$tmp/r.t7.exr" ] && [ ! -e "$tmp/r.exr" ] && [ "$(cat "$tmp/m.txt")" = "$(printf '%s\t%s' "$tmp/r.exr" "$tmp/r.t7.exr")" ] &&
  ok || bad "--display-suffix/--manifest: rc=$rc out=$out $(cat "$tmp/m.txt" 2>&1)"
for suffix in "" "a/b"; do
  out=$("$reyes" --quiet --display-suffix "$suffix" "$tmp/r.rib" 2>&1); rc=$?
  [ $rc -eq 2 ] && grep -q -- "--display-suffix" <<<"$out" && ok || bad "--display-suffix '$suffix': rc=$rc out=$out"
done
printf 'Display "%s/f.exr" "openexr" "rgba"\nFormat 8 8 1\nWorldBegin\nSurface "nosuchshader"\nSphere 1 -1 1 360\nAttributeEnd\nWorldEnd\n' "$tmp" >"$tmp/f.rib"
out=$("$reyes" --quiet --manifest "$tmp/fm.txt" "$tmp/f.rib" 2>&1); rc=$?
[ $rc -eq 1 ] && [ ! -e "$tmp/fm.txt" ] && ok || bad "--manifest after an error: rc=$rc out=$out"
out=$("$reyes" --quiet --frame 3 "$tmp/r.rib" 2>&1); rc=$?
[ $rc -eq 1 ] && grep -q -- "--frame 3: the stream has no world block inside FrameBegin 3" <<<"$out" && ok ||
  bad "--frame of a missing frame: rc=$rc out=$out"
# --tile: bad indices and a tile left without pixels are errors, with nothing written.
for args in "2 2 2 0" "0 1 0 0" "2 2 0 -1" "2 2 0"; do
  out=$("$reyes" --quiet --tile $args "$tmp/r.rib" 2>&1); rc=$?
  [ $rc -eq 2 ] && grep -q -- "--tile" <<<"$out" && [ ! -e "$tmp/r.exr" ] && ok || bad "--tile $args: rc=$rc out=$out"
done
out=$("$reyes" --quiet --tile 64 1 40 0 "$tmp/r.rib" 2>&1); rc=$?
[ $rc -eq 1 ] && grep -q -- "--tile 64 1 40 0: the crop window's 32x24 pixels leave this tile empty" <<<"$out" &&
  [ ! -e "$tmp/r.exr" ] && ok || bad "--tile of no pixels: rc=$rc out=$out"
out=$("$reyes" --quiet --tile 2 2 0 0 --crop 0 1 0 1 "$tmp/r.rib" 2>&1); rc=$?
[ $rc -eq 2 ] && ok || bad "--tile with --crop: rc=$rc out=$out"
out=$("$reyes" --list-frames "$tmp/r.rib" 2>&1); rc=$?
[ $rc -eq 0 ] && [ "$out" = "-" ] && ok || bad "--list-frames outside any frame: rc=$rc out=$out"

echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
