#!/usr/bin/env bash
# The displacement bound against what gallery_tiles really does: it moves
# points by up to Km units of *shader* space, so with Km = 0.1
# - a bound of 0.1 in shader space is never exceeded, and one of 0.025 is;
# - with Scale 2 in force at the Displacement call the points move 0.2 in
#   camera space: 0.1 in shader space (= 0.2 in camera space) holds, 0.1 in
#   camera space does not, 0.2 in camera space holds;
# - no declared bound (0) is exceeded.
# `reyes --stats` reports the violations of each world block.
set -u
reyes=$1 root=$2
source "$(dirname "$0")/lib.sh"

# frame SCALE BOUND-ATTRIBUTE: one small render of a displaced sphere.
frame() {
  cat <<RIB
FrameBegin 1
Option "searchpath" "shader" ["$root/scenes/gallery/shaders:&"]
Display "$tmp/frame.exr" "openexr" "rgba"
Format 64 64 1
Projection "perspective" "fov" [40]
Translate 0 0 6
WorldBegin
  Scale $1 $1 $1
  $2
  Displacement "gallery_tiles" "float Km" [0.1] "float truedisp" [1]
  Sphere 1 -1 1 360
WorldEnd
FrameEnd
RIB
}
cases=(
  '1|Attribute "displacementbound" "sphere" [0.1] "coordinatesystem" ["shader"]|0'
  '1|Attribute "displacementbound" "sphere" [0.025] "coordinatesystem" ["shader"]|some'
  '2|Attribute "displacementbound" "sphere" [0.1] "coordinatesystem" ["shader"]|0'
  '2|Attribute "displacementbound" "sphere" [0.1] "coordinatesystem" ["camera"]|some'
  '2|Attribute "displacementbound" "sphere" [0.2] "coordinatesystem" ["camera"]|0'
  '1||some'
)
for c in "${cases[@]}"; do
  IFS='|' read -r scale attr want <<<"$c"
  frame "$scale" "$attr"
done >"$tmp/bound.rib"
"$reyes" --stats "$tmp/bound.rib" >"$tmp/log" 2>&1 || bad "render failed: $(grep -v '^  ' "$tmp/log")"
mapfile -t got < <(sed -n 's/^  displacement violations  *\([0-9]*\).*/\1/p' "$tmp/log")
[ ${#got[@]} -eq ${#cases[@]} ] && ok || bad "expected ${#cases[@]} worlds in --stats, got ${#got[@]}"
k=0
for c in "${cases[@]}"; do
  IFS='|' read -r scale attr want <<<"$c"
  n=${got[$k]:-missing}; k=$((k + 1))
  what="Scale $scale, ${attr:-no bound}: $n violations"
  echo "$what"
  if [ "$want" = 0 ]; then [ "$n" = 0 ] && ok || bad "$what, expected none"
  else [[ "$n" =~ ^[0-9]+$ ]] && [ "$n" -gt 0 ] && ok || bad "$what, expected some"; fi
done
finish
