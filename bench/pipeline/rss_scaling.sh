#!/usr/bin/env bash
# Peak resident memory against scene size, one process per render so that
# getrusage's peak belongs to that render alone.
#
# 1. "column": the scene grows, the buckets do not. FRAMES frames of 12
#    spheres stacked into one image 640 x 480*FRAMES, ShadingRate 0.25: the
#    micropolygons per bucket are the same in every row, the scene has FRAMES
#    times as many. Peak memory should stay flat (the goal of issue 5):
#    "x_held" is the scene's micropolygons over the most held at once in
#    shaded grids (--stats "at most N held"), i.e. how many times the buckets
#    in flight the scene is.
# 2. "dense": the buckets grow. One sphere at ever finer ShadingRate: every
#    bucket holds 4x the micropolygons each step, so what the buckets in
#    flight hold grows with it (memory follows "held", not the scene).
#   bash bench/pipeline/rss_scaling.sh BUILD_DIR [THREADS]
set -eu
bin=${1:-build}/bin
threads=${2:-2}
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg) on $(nproc) cores; --threads $threads"
row() {  # row LABEL RIB
  sed "s|^WorldBegin|Display \"$tmp/d.exr\" \"openexr\" \"rgba\"\nWorldBegin|" "$2" >"$tmp/d.rib"
  local out mp held mb s
  out=$("$bin/reyes" --threads "$threads" --stats --quiet "$tmp/d.rib" 2>&1)
  mp=$(sed -n 's/^  micropolygons  *\([0-9]*\).*/\1/p' <<<"$out")
  held=$(sed -n 's/^  micropolygons .*at most \([0-9]*\) held.*/\1/p' <<<"$out")
  mb=$(sed -n 's/^  peak memory  *\([0-9.]*\).*/\1/p' <<<"$out")
  s=$(sed -n 's/^  time total  *\([0-9.]*\).*/\1/p' <<<"$out")
  printf '%-22s %14s %12s %8s %10s %9s\n' "$1" "$mp" "$held" \
    "$(awk -v a="$mp" -v b="$held" 'BEGIN {printf "%.0f", (b > 0) ? a / b : 0}')" "$mb" "$s"
}
printf '%-22s %14s %12s %8s %10s %9s\n' scene micropolygons held x_held peak_MB seconds
for frames in 1 4 16 64; do
  "$bin/make_bench_scene" column "$frames" 0.25 >"$tmp/s.rib"
  row "column $frames (640x$((480 * frames)))" "$tmp/s.rib"
done
for rate in 1 0.25 0.0625 0.015625; do
  "$bin/make_bench_scene" dense "$rate" >"$tmp/s.rib"
  row "dense rate $rate" "$tmp/s.rib"
done
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
