#!/usr/bin/env bash
# A two-frame RIB through reyes-farm: with --frames 1,2 (tiled), with no
# --frames (every FrameBegin) and with --frames 2 alone; each frame written is
# the one a single reyes process renders from the whole RIB, bit for bit.
#   frames.sh BINDIR SOURCEDIR
set -u
source "$(dirname "$0")/lib.sh"
need_cluster

# Frame 1 and frame 2 differ in pixel filter and in the images they name.
make_scene "$tmp/one.rib" box 'Display "img/f1.exr" "openexr" "rgba"' 'Display "+img/f1z.exr" "openexr" "z"'
make_scene "$tmp/two.rib" catmull-rom 'Display "img/f2.exr" "openexr" "rgba"'
{
  for f in 1 2; do
    echo "FrameBegin $f"
    grep -v -e '^##RenderMan' -e '^version' "$tmp/$([ $f = 1 ] && echo one || echo two).rib"
    echo "FrameEnd"
  done
} >"$tmp/frames.rib"

# name|options: each run in a directory of its own, all submitted at once.
runs=("tiled|--frames 1,2 --tiles 2x1" "all|--threads 2" "second|--frames 2")
for run in "${runs[@]}"; do
  name=${run%%|*} d=$tmp/${run%%|*}
  mkdir -p "$d/img"
  # shellcheck disable=SC2086  # the options are words
  (cd "$d" && exec "$bin/reyes-farm" ${run#*|} --wait --workdir "$d/work" "$tmp/frames.rib" >"$d/farm.out" 2>&1) &
  pids+=("$!")
done
mkdir -p "$tmp/ref/img"
(cd "$tmp/ref" && "$bin/reyes" --quiet "$tmp/frames.rib") || bad "reference render of both frames"

i=0
for run in "${runs[@]}"; do
  name=${run%%|*} d=$tmp/${run%%|*}
  wait "${pids[$i]}"; rc=$?; i=$((i + 1))
  [ $rc -eq 0 ] && ok || bad "$name: reyes-farm --wait exited $rc: $(cat "$d/farm.out")"
  images="f2.exr"
  [ "$name" = second ] || images="f1.exr f1z.exr f2.exr"
  for image in $images; do same_image "$tmp/ref/img/$image" "$d/img/$image" "$name $image"; done
  left=$(cd "$d/img" && echo *)
  [ "$left" = "$images" ] && ok || bad "$name: img/ holds $left, expected $images"
done
# The tiled run: two tiles for each frame, one merge job per frame.
grep -q "job array [0-9]*: 4 task(s)" "$tmp/tiled/farm.out" && [ "$(grep -c "merge job .* for frame" "$tmp/tiled/farm.out")" -eq 2 ] &&
  ok || bad "tiled: jobs: $(cat "$tmp/tiled/farm.out")"
grep -q "job array [0-9]*: 2 task(s)" "$tmp/all/farm.out" && ok || bad "all: jobs: $(cat "$tmp/all/farm.out")"
# --threads 2 reaches reyes.
grep -q -- "--threads 2 --frame 1 " "$tmp/all/work/task-0.log" && ok || bad "all: task 0's command: $(head -n1 "$tmp/all/work/task-0.log")"

# --in-order: a two-pass RIB (scenes/shadows.rib, smaller: a depth map seen
# from the light, MakeShadow between the frames, then the beauty frame that
# reads the shadow map) renders as one process renders it: frame 2's task
# starts only once frame 1's tiles are merged into its depth map (a zfile
# display, tiled and merged like any other).
sed -e 's/Format 512 512 1/Format 128 128 1/' -e 's/Format 480 360 1/Format 160 120 1/' \
  "$root/scenes/shadows.rib" >"$tmp/shadows.rib"
mkdir -p "$tmp/shadows-ref" "$tmp/shadows-farm"
(cd "$tmp/shadows-ref" && "$bin/reyes" --quiet --shaderpath "$root/shaders" "$tmp/shadows.rib") ||
  bad "reference render of the two passes"
(cd "$tmp/shadows-farm" && "$bin/reyes-farm" --in-order --tiles 2x1 --wait "$tmp/shadows.rib" >"$tmp/shadows.out" 2>&1); rc=$?
[ $rc -eq 0 ] && ok || bad "--in-order: reyes-farm --wait exited $rc: $(cat "$tmp/shadows.out")"
[ "$(grep -c "job array [0-9]*: frame [12], 2 task(s)" "$tmp/shadows.out")" -eq 2 ] && ok ||
  bad "--in-order: one job array per frame expected: $(cat "$tmp/shadows.out")"
same_image "$tmp/shadows-ref/shadows.exr" "$tmp/shadows-farm/shadows.exr" "--in-order shadows.exr"
# Frame 2's tiles started after frame 1's merge ended.
end1=$(sed -n 's/^end=//p' "$tmp/shadows.farm/merge-1.status") start2=$(sed -n 's/^start=//p' "$tmp/shadows.farm/task-2.status")
awk -v a="$end1" -v b="$start2" 'BEGIN{exit !(a != "" && b != "" && b >= a)}' && ok ||
  bad "--in-order: frame 2 started at $start2, before frame 1 ended at $end1"
finish
