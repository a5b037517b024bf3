#!/usr/bin/env bash
# True displacement against bump mapping, measured on the images: a unit
# sphere seen through an orthographic camera covers pi r^2 of the screen
# window, so its alpha coverage gives its silhouette radius.
# - gallery_tiles raises every tile by Km (only the narrow grout lines stay
#   at 0), so displacing it grows the silhouette radius by about Km;
# - as a bump map it changes the shading but not the coverage, which stays
#   pi * 1^2 like the undisplaced sphere's.
set -u
reyes=$1 root=$2
source "$(dirname "$0")/lib.sh"
command -v oiiotool >/dev/null || { echo "oiiotool is missing (openimageio-tools)"; exit 1; }

km=0.1
# scene NAME DISPLACEMENT-LINE: a unit sphere, 3x3 units of screen window on 240x240 pixels.
scene() {
  cat >"$tmp/$1.rib" <<RIB
Option "searchpath" "shader" ["$root/scenes/gallery/shaders:&"]
Display "$tmp/$1.exr" "openexr" "rgba"
Format 240 240 1
PixelSamples 4 4
ShadingRate 1
Projection "orthographic"
ScreenWindow -1.5 1.5 -1.5 1.5
Translate 0 0 5
WorldBegin
  LightSource "distantlight" 1 "intensity" [1] "from" [-1 1 -1] "to" [0 0 0]
  Attribute "displacementbound" "sphere" [$km] "coordinatesystem" ["shader"]
  Surface "matte"
  $2
  Sphere 1 -1 1 360
WorldEnd
RIB
  if ! "$reyes" --quiet "$tmp/$1.rib" >"$tmp/$1.log" 2>&1; then bad "$1: render failed: $(cat "$tmp/$1.log")"; fi
}
params="\"float Km\" [$km] \"float tilesize\" [0.3] \"float grout\" [0.01] \"float bevel\" [0.01]"
scene plain ""
scene disp "Displacement \"gallery_tiles\" $params \"float truedisp\" [1]"
scene bump "Displacement \"gallery_tiles\" $params \"float truedisp\" [0]"

# avg CHANNEL FILE: the mean of one channel (0 R .. 3 A) over the image.
avg() { oiiotool --stats "$2" 2>/dev/null | awk -v c="$1" '/Stats Avg:/ { print $(3 + c) }'; }
# radius FILE: the silhouette radius implied by the alpha coverage of the 3x3 window.
radius() { awk -v a="$(avg 3 "$1")" 'BEGIN { printf "%.5f", sqrt(a * 9 / 3.14159265) }'; }
# check "WHAT" AWK-CONDITION: passes when the condition holds.
check() { if awk "BEGIN { exit !($2) }"; then ok; else bad "$1"; fi; }

rp=$(radius "$tmp/plain.exr") rd=$(radius "$tmp/disp.exr") rb=$(radius "$tmp/bump.exr")
echo "silhouette radius: plain $rp, bump $rb, displaced $rd (Km $km)"
check "undisplaced sphere radius $rp is not 1 (coverage is not pi r^2)" "$rp > 0.995 && $rp < 1.005"
check "bump mapping changed the coverage: radius $rb against $rp" "$rb - $rp < 0.002 && $rp - $rb < 0.002"
check "displacement grew the radius by $rd - $rb, not about Km = $km" \
  "$rd - $rb > 0.75 * $km && $rd - $rb < 1.05 * $km"

# Bump mapping changes the shading: the bumped image differs from the plain
# one by much more than noise, though the coverage is the same.
diff=$(oiiotool "$tmp/bump.exr" "$tmp/plain.exr" --sub --abs --ch R,G,B --printstats 2>/dev/null |
  awk '/Stats Avg:/ { print ($3 + $4 + $5) / 3 }')
echo "mean |bump - plain| over RGB: $diff"
check "bump mapping did not change the shading (mean difference $diff)" "$diff > 0.01"

finish
