#!/usr/bin/env bash
# Wall time of scenes/default.rib through the local Slurm cluster, split into
# 1, 2 and 4 tiles (reyes-farm --tiles 1x1, 2x1, 2x2 --wait, timed end to end:
# submission, tasks, merge), against one reyes process rendering the whole
# frame with every core (and with one); and the overhead per task, from submission to the
# task's start (reyes-farm's own summary line, from the tasks' status files).
#
#   bash bench/farm/tiles.sh BINDIR [WIDTH HEIGHT]   # 1920 1080, RUNS=3 by default
#
# Needs the cluster (bash scripts/slurm-local.sh start). Each farm task runs
# reyes --threads 1, so on an N-core node N tiles render at once. Run on an
# otherwise idle machine; the load average is printed before and after.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
[ $# -eq 1 ] || [ $# -eq 3 ] || { echo "usage: $0 BINDIR [WIDTH HEIGHT]" >&2; exit 2; }
bin=$(cd "$1" && pwd) width=${2:-1920} height=${3:-1080}
runs=${RUNS:-3}
bash "$root/scripts/slurm-local.sh" status >/dev/null || { echo "$0: the local cluster is down (bash scripts/slurm-local.sh start)" >&2; exit 1; }
eval "$(bash "$root/scripts/slurm-local.sh" env)"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT

# The scene at WIDTHxHEIGHT writing img/default.exr, with an absolute shader
# path so that it renders from the directory each run uses.
sed -e 's|^Display .*|Display "img/default.exr" "openexr" "rgba"|' -e "s/^Format .*/Format $width $height 1/" \
  -e "s|\"shaders:scenes/gallery/shaders:&\"|\"$root/shaders:$root/scenes/gallery/shaders:\&\"|" \
  "$root/scenes/default.rib" >"$tmp/scene.rib"

now() { date +%s.%N; }
since() { awk -v a="$1" -v b="$(now)" 'BEGIN { printf "%.2f", b - a }'; }
echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
echo "scenes/default.rib at ${width}x${height}, $(nproc) cores, $runs run(s) each"
for ((r = 1; r <= runs; ++r)); do
  d=$tmp/run$r
  mkdir -p "$d/img"
  for threads in "$(nproc)" 1; do
    t0=$(now)
    (cd "$d" && "$bin/reyes" --quiet --threads "$threads" "$tmp/scene.rib")
    printf '%-24s %6s s\n' "reyes --threads $threads" "$(since "$t0")"
  done
  for tiles in 1x1 2x1 2x2; do
    rm -f "$d/img/default.exr"
    t0=$(now)
    (cd "$d" && "$bin/reyes-farm" --tiles "$tiles" --wait --workdir "$d/work-$tiles" "$tmp/scene.rib" >"$d/out-$tiles")
    wall=$(since "$t0")
    [ -s "$d/img/default.exr" ] || { echo "$0: reyes-farm --tiles $tiles wrote no image" >&2; exit 1; }
    # "N task(s), T s from submission; submission to task start: mean A s, max B s"
    overhead=$(sed -n 's/.*submission to task start: //p' "$d/out-$tiles")
    printf '%-24s %6s s   submission to task start: %s\n' "reyes-farm --tiles $tiles" "$wall" "$overhead"
  done
done
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
