#!/usr/bin/env bash
# Peak resident memory against micropolygon count: one dense sphere rendered
# at ever finer ShadingRate (4x the micropolygons each step), one process per
# size so that getrusage's peak belongs to that render alone. "x_in_flight"
# compares the scene's micropolygons with what the buckets in flight hold:
# the geometry step runs at most 8 buckets (16x16 pixels) ahead, i.e. about
# 8 * 256 / ShadingRate micropolygons.
#   bash bench/pipeline/rss_scaling.sh BUILD_DIR [THREADS]
set -eu
bin=${1:-build}/bin
threads=${2:-2}
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg) on $(nproc) cores; --threads $threads"
printf '%-12s %14s %12s %12s %10s\n' shadingrate micropolygons x_in_flight peak_MB seconds
for rate in 1 0.25 0.0625 0.015625; do
  "$bin/make_bench_scene" dense "$rate" | sed "s|^WorldBegin|Display \"$tmp/d.exr\" \"openexr\" \"rgba\"\nWorldBegin|" >"$tmp/d.rib"
  out=$("$bin/reyes" --threads "$threads" --stats --quiet "$tmp/d.rib" 2>&1)
  mp=$(awk '/micropolygons/ {print $2}' <<<"$out")
  mb=$(awk '/peak memory/ {print $3}' <<<"$out")
  s=$(awk '/time total/ {print $3}' <<<"$out")
  ratio=$(awk -v mp="$mp" -v r="$rate" 'BEGIN {printf "%.0f", mp / (8 * 256 / r)}')
  printf '%-12s %14s %12s %12s %10s\n' "$rate" "$mp" "$ratio" "$mb" "$s"
done
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
