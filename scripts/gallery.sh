#!/usr/bin/env bash
# Renders the displacement/bump gallery: every shader of scenes/gallery/shaders
# on a sphere and on a flat patch, as true displacement and as bump mapping,
# then composes out/gallery/contact.png and out/gallery/index.html with each
# image's shader, mode, render time, micropolygons and displacement-bound
# violations (read from `reyes --stats`).
#
#   bash scripts/gallery.sh [BUILDDIR]     (default BUILDDIR: build)
#
# Needs build/bin/reyes and oiiotool (Debian's openimageio-tools).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=$(cd "${1:-$root/build}" && pwd)
reyes=$build/bin/reyes
out=$root/out/gallery
size=${GALLERY_SIZE:-180}
[ -x "$reyes" ] || { echo "gallery: $reyes is missing: build first (cmake --build $build --target reyes_cmd)" >&2; exit 1; }
command -v oiiotool >/dev/null || { echo "gallery: oiiotool is missing: bash scripts/install-deps.sh" >&2; exit 1; }
# Labels in the PNG need a font (Debian's fonts-dejavu-core); the HTML page has them anyway.
font=/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf
[ -f "$font" ] || { echo "gallery: no $font: contact.png has no labels (index.html has)" >&2; font=""; }
mkdir -p "$out/rib" "$out/exr" "$out/png" "$out/log"

# name | parameters | displacement bound (shader space) | what it shows [| id suffix]
shaders=(
  'gallery_bumps|"float Km" [0.06] "float frequency" [5]|0.06|round bumps on a lattice'
  'gallery_dents|"float Km" [0.1] "float frequency" [4] "float sharpness" [2]|0.1|hammered dents (noise turbulence)'
  'gallery_ripples|"float Km" [0.04] "float wavelength" [0.25]|0.04|concentric ripples around z'
  'gallery_threads|"float Km" [0.06] "float pitch" [0.2]|0.06|screw thread around y'
  'gallery_bricks|"float Km" [0.05]|0.05|brick mortar grooves'
  'gallery_tiles|"float Km" [0.04]|0.04|bevelled tiles, grout grooves'
  'gallery_terrain|"float Km" [0.12]|0.12|fBm noise terrain'
  'gallery_thinridges|"float Km" [0.15]|0.15|stress: fins 0.15 high, 0.012 wide'
  'gallery_thinridges|"float Km" [0.15]|0.05|the same with a bound 3x too small: counted as violations|_lowbound'
)
geometries=(sphere patch)
modes=(displacement bump)

# Writes the RIB of one gallery image to stdout.
scene() { # name params bound geometry mode exr
  local truedisp=1
  [ "$5" = bump ] && truedisp=0
  cat <<RIB
##RenderMan RIB
# Gallery image: $1 on a $4 as $5 (written by scripts/gallery.sh).
FrameBegin 1
Option "searchpath" "shader" ["$root/scenes/gallery/shaders:&"]
Display "$6" "openexr" "rgba"
Format $size $size 1
PixelSamples 2 2
ShadingRate 1
Projection "perspective" "fov" [30]
Translate 0 0 4.6
WorldBegin
  LightSource "ambientlight" 1 "intensity" [0.06]
  LightSource "distantlight" 2 "intensity" [1.0] "from" [-1.2 1.6 -1] "to" [0 0 0]
  LightSource "distantlight" 3 "intensity" [0.25] "from" [1.5 -0.4 -0.8] "to" [0 0 0]
  AttributeBegin
RIB
  if [ "$4" = sphere ]; then
    echo '    Rotate -20 1 0 0'
    echo '    Rotate 25 0 1 0'
  else
    echo '    Rotate -62 1 0 0'
    echo '    Translate 0 0 1'
  fi
  cat <<RIB
    Color [0.75 0.7 0.62]
    Surface "plastic" "Ks" [0.35] "roughness" [0.15]
    Attribute "displacementbound" "sphere" [$3] "coordinatesystem" ["shader"]
    Displacement "$1" $2 "float truedisp" [$truedisp]
RIB
  if [ "$4" = sphere ]; then
    echo '    Sphere 1 -1 1 360'
  else
    echo '    Patch "bilinear" "P" [-1 1 -1  1 1 -1  -1 -1 -1  1 -1 -1]'
  fi
  printf '  AttributeEnd\nWorldEnd\nFrameEnd\n'
}

# Reads one value from a --stats log: stat LOG "micropolygons".
stat() { sed -n "s/^  $2  *\([0-9.]*\).*/\1/p" "$1" | head -1; }

# Write one RIB per image; each is a frame of its own, so that one reyes run
# renders them all (starting reyes and oiiotool costs more than a small
# render) and each file still renders alone.
ids=() whats=()
for entry in "${shaders[@]}"; do
  IFS='|' read -r name params bound what tag <<<"$entry"
  for geom in "${geometries[@]}"; do
    for mode in "${modes[@]}"; do
      id=${name}${tag}_${geom}_${mode}
      ids+=("$id")
      scene "$name" "$params" "$bound" "$geom" "$mode" "$out/exr/$id.exr" >"$out/rib/$id.rib"
    done
  done
done

start=$(date +%s.%N)
ribs=()
for id in "${ids[@]}"; do ribs+=("$out/rib/$id.rib"); done
rm -f "$out"/exr/*.exr
if ! "$reyes" --stats "${ribs[@]}" >"$out/stats.log" 2>&1; then
  echo "gallery: reyes failed:" >&2; grep -v '^  ' "$out/stats.log" >&2; exit 1
fi
rendered=$(date +%s.%N)

# Split the --stats output into one log per image (world k is image k).
awk -v dir="$out/log" -v list="${ids[*]}" '
  BEGIN { n = split(list, id, " ") }
  /^reyes: world [0-9]+ \(/ { k = $3 + 0 }
  { if (k > 0) print > (dir "/" id[k] ".log") }' "$out/stats.log"

# Reads one value from an image's --stats log: stat ID "micropolygons".
stat() { sed -n "s/^  $2  *\([0-9.]*\).*/\1/p" "$out/log/$1.log" | tail -1; }

# One oiiotool run: each image over a dark background, to sRGB, written as a
# PNG for the page; labelled copies stay on the stack for the mosaic.
compose=()
rows=""
total_mp=0 total_viol=0 total_time=0
k=0
for entry in "${shaders[@]}"; do
  IFS='|' read -r name params bound what tag <<<"$entry"
  rows+="<tr><th><a href=\"../../scenes/gallery/shaders/$name.sl\">$name$tag</a><br><small>$what<br>"
  rows+="bound $bound (shader space)<br><code>$(sed 's/"/\&quot;/g' <<<"$params")</code></small></th>"
  for geom in "${geometries[@]}"; do
    for mode in "${modes[@]}"; do
      id=${ids[$k]}; k=$((k + 1))
      [ -s "$out/exr/$id.exr" ] || { echo "gallery: $id was not rendered (see $out/stats.log)" >&2; exit 1; }
      secs=$(stat "$id" "time total")
      mp=$(stat "$id" micropolygons)
      viol=$(stat "$id" "displacement violations")
      warnings=$(grep -c "$id.rib:[0-9]*: warning" "$out/stats.log" || true)
      total_mp=$((total_mp + mp)) total_viol=$((total_viol + viol))
      total_time=$(awk -v a="$total_time" -v b="$secs" 'BEGIN { print a + b }')
      printf 'gallery: %-42s %6s s %9s micropolygons %3s bound violations\n' "$id" "$secs" "$mp" "$viol"
      compose+=("$out/exr/$id.exr" --pattern constant:color=0.16,0.17,0.19,1 "${size}x${size}" 4 --over
                --ch R,G,B --colorconvert linear sRGB -d uint8 -o "$out/png/$id.png")
      if [ -n "$font" ]; then
        compose+=(--text:x=4:y=14:size=12:color=1,1,0.8:font="$font" "${name#gallery_}${tag}"
                  --text:x=4:y=28:size=11:color=1,1,0.8:font="$font" "$geom, $mode"
                  --text:x=4:y=$((size - 5)):size=11:color=0.8,0.9,1:font="$font"
                  "${secs} s, ${mp} mp, ${viol} viol.")
      fi
      cls=""; [ "$viol" != 0 ] && cls=' class="warn"'
      rows+="<td><img src=\"png/$id.png\" width=\"$size\" height=\"$size\" alt=\"$id\"><br>"
      rows+="<b>${name#gallery_}${tag}</b> · $geom · $mode<br>$secs s · $mp micropolygons<br>"
      rows+="<span$cls>$viol displacement-bound violations</span>"
      [ "$warnings" != 0 ] && rows+="<br><span class=\"warn\">$warnings warnings</span>"
      rows+="<br><a href=\"rib/$id.rib\">RIB</a> · <a href=\"log/$id.log\">stats</a></td>"
    done
  done
  rows+="</tr>"$'\n'
done
oiiotool "${compose[@]}" --mosaic:pad=4 "4x${#shaders[@]}" -d uint8 -o "$out/contact.png"
end=$(date +%s.%N)
elapsed=$(awk -v a="$start" -v b="$end" 'BEGIN { printf "%.1f", b - a }')
renderwall=$(awk -v a="$start" -v b="$rendered" 'BEGIN { printf "%.1f", b - a }')

cat >"$out/index.html" <<HTML
<!DOCTYPE html>
<html><head><meta charset="utf-8"><title>reyes displacement/bump gallery</title>
<style>
body { font-family: sans-serif; background: #222; color: #ddd; }
table { border-collapse: collapse; } td, th { padding: 6px; vertical-align: top; font-size: 12px; }
th { text-align: left; max-width: 12em; } a { color: #9cf; } .warn { color: #f96; font-weight: bold; }
</style></head><body>
<h1>Displacement and bump gallery</h1>
<p>Each shader of <code>scenes/gallery/shaders</code> on a sphere and on a flat bilinear patch, as true
displacement (P moved along N, <code>N = calculatenormal(P)</code>) and as bump mapping (only N changed,
so silhouette and coverage stay those of the undisplaced surface). ${size}x${size} pixels, PixelSamples 2x2,
ShadingRate 1. Times, micropolygons and displacement-bound violations are what <code>reyes --stats</code>
reports for each image ("time total", wall clock, $(nproc) cores); all $(( ${#shaders[@]} * 4 )) images render in one
reyes run (<a href="stats.log">stats.log</a>): ${renderwall} s for the run, ${total_time} s summed over the images,
$total_mp micropolygons, $total_viol bound violations; ${elapsed} s with composing. The same images side by side: <a href="contact.png">contact.png</a>.</p>
<table>
<tr><th>shader</th><th>sphere, displacement</th><th>sphere, bump</th><th>patch, displacement</th><th>patch, bump</th></tr>
$rows</table></body></html>
HTML
echo "gallery: $(( ${#shaders[@]} * 4 )) images: reyes ${renderwall} s (${total_time} s summed over images), ${elapsed} s with composing; $total_mp micropolygons, $total_viol bound violations"
echo "gallery: wrote $out/contact.png and $out/index.html"
