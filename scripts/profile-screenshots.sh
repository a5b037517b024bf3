#!/usr/bin/env bash
# Screenshots of the shader-profile report (`reyes --profile-report DIR`) for
# the README: scenes/default.rib gives docs/profile-default.png and the
# displacement/bump gallery (the RIBs scripts/gallery.sh writes, rendered
# again in one profiled run) gives docs/profile-gallery.png, and the hints'
# demonstration scenes/profile/cells.rib gives docs/profile-cells.png.
#
#   bash scripts/profile-screenshots.sh [BUILDDIR]     (default BUILDDIR: build)
#
# Needs build/bin/reyes, chromium and what scripts/gallery.sh needs
# (oiiotool): bash scripts/install-deps.sh. The reports themselves are
# written to a scratch directory and removed; PROFILE_KEEP=DIR keeps them.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=$(cd "${1:-$root/build}" && pwd)
reyes=$build/bin/reyes
[ -x "$reyes" ] || { echo "profile-screenshots: $reyes is missing: build first" >&2; exit 1; }
chromium=$(command -v chromium) || { echo "profile-screenshots: chromium is missing: bash scripts/install-deps.sh" >&2; exit 1; }
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
# Chromium keeps its profile, caches and crash reports in a scratch home.
export HOME=$tmp/home XDG_CONFIG_HOME=$tmp/home/.config XDG_CACHE_HOME=$tmp/home/.cache
mkdir -p "$HOME" "$root/docs"

# The scenes name shaders and images relative to the repository root: render
# in a root of their own whose out/ is scratch, so the report names the
# sources as the scene does (shaders/plastic.sl) and reads them from there.
work=$tmp/root
mkdir -p "$work/out" "$work/gallery"
ln -s "$root/shaders" "$work/shaders"
ln -s "$root/scenes" "$work/scenes"

echo "profile-screenshots: scenes/default.rib"
(cd "$work" && "$reyes" --quiet --shaderpath shaders --profile-report "$tmp/default" scenes/default.rib)

echo "profile-screenshots: scenes/profile/cells.rib"
(cd "$work" && "$reyes" --quiet --profile-report "$tmp/cells" scenes/profile/cells.rib)

echo "profile-screenshots: the gallery's RIBs (scripts/gallery.sh)"
bash "$root/scripts/gallery.sh" "$build" >/dev/null
# The same frames with the shader path relative and the images in scratch.
for rib in "$root"/out/gallery/rib/*.rib; do
  id=$(basename "$rib" .rib)
  sed -e "s|^Option \"searchpath\" \"shader\" .*|Option \"searchpath\" \"shader\" [\"scenes/gallery/shaders:\&\"]|" \
      -e "s|^Display \"[^\"]*\"|Display \"out/$id.exr\"|" "$rib" >"$work/gallery/$id.rib"
done
(cd "$work" && "$reyes" --quiet --shaderpath shaders --profile-report "$tmp/gallery" gallery/*.rib)

# A headless screenshot of the top of each page (the hottest lines, the
# plots and the first shader's annotated source).
shoot() { # report-dir png
  timeout 120 "$chromium" --headless --no-sandbox --disable-gpu --hide-scrollbars --user-data-dir="$tmp/chrome" \
    --window-size=1280,1900 --screenshot="$2" "file://$1/index.html" >"$tmp/chrome.log" 2>&1 ||
    { echo "profile-screenshots: chromium failed:" >&2; tail -5 "$tmp/chrome.log" >&2; exit 1; }
  [ -s "$2" ] || { echo "profile-screenshots: no $2" >&2; exit 1; }
  echo "profile-screenshots: wrote $2 ($(stat -c %s "$2") bytes)"
}
shoot "$tmp/default" "$root/docs/profile-default.png"
shoot "$tmp/gallery" "$root/docs/profile-gallery.png"
shoot "$tmp/cells" "$root/docs/profile-cells.png"
if [ -n "${PROFILE_KEEP:-}" ]; then
  mkdir -p "$PROFILE_KEEP"
  cp -r "$tmp/default" "$tmp/gallery" "$tmp/cells" "$PROFILE_KEEP/"
  echo "profile-screenshots: reports kept in $PROFILE_KEEP"
fi
