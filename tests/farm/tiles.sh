#!/usr/bin/env bash
# A frame rendered by reyes-farm as 1x1, 2x2 and 3x2 tiles and merged is the
# frame one reyes process renders, bit for bit, with box, gaussian and
# catmull-rom pixel filters, for the beauty image, an AOV (N) and depth (z).
# Not every filter with every tiling: the cluster starts about one wave of
# tasks a second, and tests/cli/tiles_merge.sh covers the tiles' pixels.
#   tiles.sh BINDIR SOURCEDIR
set -u
source "$(dirname "$0")/lib.sh"
need_cluster

displays=('Display "img/beauty.exr" "openexr" "rgba"' 'Display "+img/n.exr" "openexr" "N"'
  'Display "+img/z.exr" "openexr" "z"')
filters="box gaussian catmull-rom"
for filter in $filters; do make_scene "$tmp/$filter.rib" "$filter" "${displays[@]}"; done
# The RIB's own CropWindow: the tiles split it (reyes --tile), and the merge
# is its render, not the whole frame's.
sed '/^Format/a CropWindow 0.1 0.85 0.2 0.9' "$tmp/gaussian.rib" >"$tmp/cropwindow.rib"
filters="$filters cropwindow"
runs=()
# Every submission first, in the background, so the cluster's cores stay busy
# while the references render.
for case in box-1x1 box-2x2 gaussian-3x2 catmull-rom-3x2 cropwindow-3x2; do
  filter=${case%-*} tiles=${case##*-} d=$tmp/$case
  mkdir -p "$d/img"
  (cd "$d" && exec "$bin/reyes-farm" --tiles "$tiles" --wait --workdir "$d/work" "$tmp/$filter.rib" \
    >"$d/farm.out" 2>&1) &
  runs+=("$!:$case")
done
# The references: one process, the whole frame, rendered in a directory of
# its own (the scene's Display names are relative).
for filter in $filters; do
  mkdir -p "$tmp/ref-$filter/img"
  (cd "$tmp/ref-$filter" && "$bin/reyes" --quiet "$tmp/$filter.rib") || bad "reference render, $filter"
done

for run in "${runs[@]}"; do
  pid=${run%%:*} name=${run#*:} d=$tmp/${run#*:}
  filter=${name%-*} tiles=${name##*-}
  wait "$pid"; rc=$?
  [ $rc -eq 0 ] && ok || bad "$name: reyes-farm --wait exited $rc: $(cat "$d/farm.out")"
  for image in beauty n z; do
    same_image "$tmp/ref-$filter/img/$image.exr" "$d/img/$image.exr" "$name $image"
  done
  # Only the final images are left: the tiles were removed after the merge.
  left=$(cd "$d/img" && echo *)
  [ "$left" = "beauty.exr n.exr z.exr" ] && ok || bad "$name: img/ holds $left"
  # One task a tile; a merge job only when there are several tiles.
  n=$(grep -c "^reyes-farm: merge job" "$d/farm.out")
  grep -q "^reyes-farm: job array [0-9]*: $((${tiles%x*} * ${tiles#*x})) task(s)" "$d/farm.out" &&
    [ "$n" -eq "$([ "$tiles" = 1x1 ] && echo 0 || echo 1)" ] && ok || bad "$name: jobs: $(cat "$d/farm.out")"
done
finish
