#!/usr/bin/env bash
# What --profile costs: the whole render of each scene timed with and
# without the profile (and with the HTML report too), runs interleaved so a
# change in the machine's load touches all three alike. Prints the median
# wall time and peak memory of each and the ratios to the plain render.
#
#   bash bench/profile/overhead.sh [REYES] [SCENE.rib...]   # RUNS=5 by default
#
# REYES defaults to build/bin/reyes; the scenes to scenes/default.rib,
# scenes/bench/spheres_100.rib and scenes/bench/landscape.rib. Run it from
# the repository root (the scenes name shaders relative to it) on an idle
# machine: the load average is printed before and after.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
cd "$root"
runs=${RUNS:-5}
reyes=${1:-build/bin/reyes}
[ $# -gt 0 ] && shift
scenes=("$@")
[ ${#scenes[@]} -gt 0 ] || scenes=(scenes/default.rib scenes/bench/spheres_100.rib scenes/bench/landscape.rib)
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT

echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
median() { sort -g | awk '{a[NR]=$1} END {print (NR % 2) ? a[(NR+1)/2] : (a[NR/2] + a[NR/2+1]) / 2}'; }
for scene in "${scenes[@]}"; do
  for mode in plain profile report; do : >"$tmp/$mode.wall"; : >"$tmp/$mode.peak"; done
  for ((r = 1; r <= runs; ++r)); do
    for mode in plain profile report; do
      args=(--quiet)
      case $mode in
        profile) args+=(--profile "$tmp/p.json") ;;
        report) args+=(--profile "$tmp/p.json" --profile-report "$tmp/report") ;;
      esac
      /usr/bin/time -o "$tmp/time" -f "%e %M" "$reyes" "${args[@]}" "$scene" >/dev/null 2>"$tmp/err" ||
        { echo "$scene ($mode) failed: $(tail -1 "$tmp/err")" >&2; exit 1; }
      read -r wall peak <"$tmp/time"
      echo "$wall" >>"$tmp/$mode.wall"
      echo "$peak" >>"$tmp/$mode.peak"
    done
  done
  base=$(median <"$tmp/plain.wall")
  echo "== $scene ($runs runs each, medians)"
  for mode in plain profile report; do
    wall=$(median <"$tmp/$mode.wall")
    peak=$(median <"$tmp/$mode.peak")
    awk -v m="$mode" -v w="$wall" -v p="$peak" -v b="$base" \
      'BEGIN { printf "  %-8s %7.2f s  %7.1f MiB  x%.3f\n", m, w, p / 1024, (b > 0 ? w / b : 0) }'
  done
done
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
