#!/usr/bin/env bash
# Start-up cost of the reyes command, side by side for several builds:
# wall, user and system time and peak memory (/usr/bin/time) of
# `reyes --version`, of a render of scenes/default.rib (OpenEXR display, no
# map: OpenImageIO is not needed) and of scenes/shadows.rib (a depth
# display, MakeShadow and shadow lookups: OpenImageIO is needed), and the
# number of shared libraries each executable maps at start (ldd).
#
#   bash bench/startup/startup.sh REYES [REYES...]   # RUNS=3 by default
#
# The runs interleave the executables, so that a change in the machine's load
# touches all of them alike; the load average is printed before and after.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
runs=${RUNS:-3}
[ $# -ge 1 ] || { echo "usage: $0 REYES [REYES...]" >&2; exit 2; }
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
exes=()
for exe in "$@"; do exes+=("$(cd "$(dirname "$exe")" && pwd)/$(basename "$exe")"); done

echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
for exe in "${exes[@]}"; do echo "$exe: $(ldd "$exe" | wc -l) shared libraries (ldd)"; done
measure() {  # scene, directory, command...
  local scene=$1 dir=$2; shift 2
  local status=""
  (cd "$dir" && /usr/bin/time -o "$tmp/time" -f "%e s %U user %S sys %M KB" "$@" >/dev/null 2>"$tmp/err") ||
    status=" (failed: $(tail -1 "$tmp/err"))"
  printf '%-8s %-45s %s%s\n' "$scene" "$1" "$(tail -1 "$tmp/time")" "$status"
}
# default.rib names its shader directories and its output relative to the
# root: it runs in a directory that links them, writing there.
mkdir -p "$tmp/shadows" "$tmp/default/out"
ln -s "$root/shaders" "$tmp/default/shaders"
ln -s "$root/scenes" "$tmp/default/scenes"
for scene in version default shadows; do
  echo "== $scene"
  for ((r = 1; r <= runs; ++r)); do
    for exe in "${exes[@]}"; do
      case $scene in
        version) measure "$scene" "$tmp" "$exe" --version ;;
        default) measure "$scene" "$tmp/default" "$exe" --quiet --threads 2 "$root/scenes/default.rib" ;;
        shadows) measure "$scene" "$tmp/shadows" "$exe" --quiet --threads 2 "$root/scenes/shadows.rib" ;;
      esac
    done
  done
done
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
