#!/usr/bin/env bash
# A frame rendered as tiles (reyes --crop --display-suffix --manifest, one
# process per tile, as a farm task renders it) and merged by reyes-merge is
# the image one reyes process writes of the whole frame, bit for bit, for
# every display (RGBA, an AOV, depth), three pixel filters and 1x1, 2x2 and
# 3x2 tilings, and for each frame of a two-frame RIB (--frame). A missing,
# overlapping or foreign tile is an error naming it, and nothing is written
# under the merged name.
set -u
reyes=$1 merge=$2 root=$3 quick=${4:-}
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
pass=0 fail=0
ok() { pass=$((pass + 1)); }
bad() { echo "FAIL $*"; fail=$((fail + 1)); }

# The same pixels, channels, channel formats and windows: one oiiotool run
# prints both headers (compared but for the file name and the time of
# writing) and then the exact difference.
same_image() {
  local out
  out=$(oiiotool --info -v "$1" "$2" --fail 0 --warn 0 --diff 2>&1)
  [ "$(tail -1 <<<"$out")" = PASS ] || return 1
  local a b
  a=$(awk '/^Reading/{n++; next} /^Computing diff/{exit} n==1' <<<"$out" | grep -v DateTime | sed '1s/^[^:]*://')
  b=$(awk '/^Reading/{n++; next} /^Computing diff/{exit} n==2' <<<"$out" | grep -v DateTime | sed '1s/^[^:]*://')
  [ -n "$a" ] && [ "$a" = "$b" ]
}

# scenes/default.rib at 160x120 with the given filter and three displays:
# RGBA (half), depth, and the arbitrary output variable N.
scene() {
  sed -e '/^Display/d' -e "s|^Option \"searchpath\" \"shader\" \\[\"|&$root/|" -e "s|:scenes/gallery|:$root/scenes/gallery|" \
      -e 's/^Format .*/Format 160 120 1/' -e "s/^PixelFilter .*/PixelFilter $1/" \
      -e "/^Format/i Display \"$2/img.exr\" \"openexr\" \"rgba\"\nDisplay \"+$2/depth.exr\" \"openexr\" \"z\"\nDisplay \"+$2/normal.exr\" \"openexr\" \"N\"" \
      "$root/scenes/default.rib"
}

# Renders scene $1 (extra reyes arguments in $2) as C x R tiles into $3,
# then merges each display; prints nothing, returns non-zero on failure.
render_tiles() {
  local rib=$1 extra=$2 dir=$3 C=$4 R=$5 i j k=0 files
  for ((j = 0; j < R; j++)); do
    for ((i = 0; i < C; i++)); do
      # Column i of C spans [i/C, (i+1)/C]: neighbours print the same bound.
      read -r x0 x1 y0 y1 < <(awk -v i=$i -v j=$j -v c=$C -v r=$R 'BEGIN{print i/c, (i+1)/c, j/r, (j+1)/r}')
      "$reyes" --quiet $extra --crop "$x0" "$x1" "$y0" "$y1" --display-suffix "tile$k" \
        --manifest "$dir/tile$k.manifest" "$rib" || return 1
      k=$((k + 1))
    done
  done
  # Every manifest names the same finals; each final's tiles are merged.
  cut -f1 "$dir/tile0.manifest" | while read -r final; do
    files=$(for ((t = 0; t < k; t++)); do awk -F'\t' -v f="$final" '$1 == f {print $2}' "$dir/tile$t.manifest"; done)
    [ "$(wc -l <<<"$files")" -eq "$k" ] || exit 1
    # shellcheck disable=SC2086
    "$merge" -o "$final" $files || exit 1
  done
}

cases=('"box" 1 1:3 2' '"gaussian" 2 2:1 1' '"gaussian" 2 2:2 2' '"gaussian" 2 2:3 2' '"catmull-rom" 3 3:2 2')
# quick (the sanitizer build): two cases, the errors below need gaussian 2x2.
[ "$quick" = quick ] && cases=('"box" 1 1:3 2' '"gaussian" 2 2:2 2')
for case in "${cases[@]}"; do
  filter=${case%%:*} tiles=${case#*:}
  d="$tmp/$(tr -dc 'a-z0-9' <<<"$case")"; mkdir -p "$d/whole" "$d/tiles"
  scene "$filter" "$d/whole" >"$d/whole.rib"
  scene "$filter" "$d/tiles" >"$d/tiles.rib"
  (cd "$root" && "$reyes" --quiet "$d/whole.rib") || { bad "whole render of $filter"; continue; }
  # shellcheck disable=SC2086
  (cd "$root" && render_tiles "$d/tiles.rib" "" "$d/tiles" $tiles) || { bad "tiles of $filter ($tiles)"; continue; }
  for f in img depth normal; do
    same_image "$d/whole/$f.exr" "$d/tiles/$f.exr" && ok || bad "$filter, $tiles tiles: $f.exr differs from the whole render"
  done
  leftover=$(find "$d/tiles" -name '*.partial-*' | head -1)
  [ -z "$leftover" ] && ok || bad "a temporary file is left: $leftover"
done

# Two frames: each frame's tiles (--frame N) merge into that frame's image.
cat >"$tmp/two.rib" <<EOF
Format 48 36 1
PixelFilter "gaussian" 2 2
FrameBegin 1
Display "$tmp/FRAMEDIR/f1.exr" "openexr" "rgba"
Projection "perspective" "fov" [40]
WorldBegin
Translate 0 0 5
Sphere 1 -1 1 360
WorldEnd
FrameEnd
FrameBegin 2
Display "$tmp/FRAMEDIR/f2.exr" "openexr" "rgba"
Projection "perspective" "fov" [40]
WorldBegin
Translate 0.7 0.2 4
Sphere 1 -1 1 360
WorldEnd
FrameEnd
EOF
mkdir -p "$tmp/whole2" "$tmp/frame1" "$tmp/frame2"
sed s/FRAMEDIR/whole2/ "$tmp/two.rib" >"$tmp/two_whole.rib"
"$reyes" --quiet "$tmp/two_whole.rib" || bad "two-frame whole render"
frames=$("$reyes" --list-frames "$tmp/two_whole.rib" | tr '\n' ' ')
[ "$frames" = "1 2 " ] && ok || bad "--list-frames printed '$frames'"
for n in 1 2; do
  sed s/FRAMEDIR/frame$n/ "$tmp/two.rib" >"$tmp/two_$n.rib"
  render_tiles "$tmp/two_$n.rib" "--frame $n" "$tmp/frame$n" 2 2 || bad "tiles of frame $n"
  same_image "$tmp/whole2/f$n.exr" "$tmp/frame$n/f$n.exr" && ok || bad "frame $n: merged tiles differ"
  other=$((3 - n))
  [ ! -e "$tmp/frame$n/f$other.exr" ] && ! ls "$tmp/frame$n"/f$other.* >/dev/null 2>&1 && ok ||
    bad "--frame $n rendered frame $other too"
done

# A depth map pass (scenes/shadows.rib's frame 1, a "zfile" display named
# .z, TIFF inside) merges too, its camera matrices kept; and --frame 1 stops
# at FrameEnd 1: the MakeShadow after it, which serves frame 2 and reads
# the merged depth map, is not run by frame 1's tiles.
sed -e 's/Format 512 512 1/Format 96 96 1/' "$root/scenes/shadows.rib" >"$tmp/shadows.rib"
mkdir -p "$tmp/zwhole" "$tmp/ztiles"
(cd "$tmp/zwhole" && "$reyes" --quiet --frame 1 "$tmp/shadows.rib") || bad "depth pass, whole"
for i in 0 1; do
  (cd "$tmp/ztiles" && "$reyes" --quiet --frame 1 --tile 2 1 $i 0 --display-suffix t$i "$tmp/shadows.rib") ||
    bad "depth pass, tile $i"
done
[ ! -e "$tmp/ztiles/shadows.shad" ] && ok || bad "--frame 1 ran the MakeShadow after FrameEnd 1"
"$merge" -o "$tmp/ztiles/shadows-light.z" "$tmp/ztiles/shadows-light.t0.z" "$tmp/ztiles/shadows-light.t1.z" ||
  bad "merging the depth map's tiles"
same_image "$tmp/zwhole/shadows-light.z" "$tmp/ztiles/shadows-light.z" && ok || bad "the merged depth map differs"

# Errors: the tile at fault is named and nothing is written.
t=$tmp/gaussian2222/tiles
out=$("$merge" -o "$tmp/bad.exr" "$t/img.tile0.exr" "$t/img.tile1.exr" "$t/img.tile2.exr" "$t/img.tile9.exr" 2>&1); rc=$?
[ $rc -eq 1 ] && grep -q "img.tile9.exr does not exist" <<<"$out" && [ ! -e "$tmp/bad.exr" ] && ok || bad "missing tile: rc=$rc $out"
out=$("$merge" -o "$tmp/bad.exr" "$t/img.tile0.exr" "$t/img.tile0.exr" 2>&1); rc=$?
[ $rc -eq 1 ] && grep -q "overlap" <<<"$out" && [ ! -e "$tmp/bad.exr" ] && ok || bad "overlapping tiles: rc=$rc $out"
out=$("$merge" -o "$tmp/bad.exr" "$t/img.tile0.exr" "$t/depth.tile1.exr" 2>&1); rc=$?
[ $rc -eq 1 ] && grep -q "depth.tile1.exr is not a crop of the same image" <<<"$out" && [ ! -e "$tmp/bad.exr" ] && ok ||
  bad "foreign tile: rc=$rc $out"
out=$("$merge" -o "$tmp/bad.exr" "$t/img.tile0.exr" "$t/img.tile3.exr" 2>&1); rc=$?
[ $rc -eq 1 ] && grep -q "uncovered" <<<"$out" && [ ! -e "$tmp/bad.exr" ] && ok || bad "a gap between tiles: rc=$rc $out"
out=$("$merge" -o "$tmp/bad.exr" 2>&1); rc=$?
[ $rc -eq 2 ] && ok || bad "no tiles: rc=$rc $out"

echo "tiles_merge: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
