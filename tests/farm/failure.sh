#!/usr/bin/env bash
# A tile that cannot be rendered: its task runs reyes twice, then fails;
# reyes-farm --wait exits non-zero naming the task and its log, the merge
# names the missing tile, and no final image is written. And a tile whose
# first attempt fails is rendered by the second.
#   failure.sh BINDIR SOURCEDIR
set -u
source "$(dirname "$0")/lib.sh"
need_cluster

# Only the second tile (task 1) meets the error: the file it must write,
# img/beauty.tile1.exr (reyes-farm's --display-suffix), is taken by a
# directory, so reyes fails to rename its image into place (exit 1). A
# missing DelayedReadArchive in that tile would not do: Procedural is not
# rendered yet (a warning, exit 0).
make_scene "$tmp/s.rib" gaussian 'Display "img/beauty.exr" "openexr" "rgba"' 'Display "+img/n.exr" "openexr" "N"'
mkdir -p "$tmp/img/beauty.tile1.exr"
(cd "$tmp" && "$bin/reyes-farm" --tiles 2x1 --wait "$tmp/s.rib" >"$tmp/out" 2>"$tmp/err"); rc=$?
work=$tmp/s.farm
[ $rc -eq 1 ] && ok || bad "reyes-farm --wait exited $rc, expected 1: $(cat "$tmp/out" "$tmp/err")"
grep -q "failed: task 1 (tile 1,0), Slurm job [0-9]*_1: exit 1 after 2 attempt(s); log $work/task-1.log" "$tmp/err" &&
  ok || bad "the failed task is not named with its log: $(cat "$tmp/err")"
grep -q "failed: merge, Slurm job [0-9]*: tile 1,0 (task 1, .*) has no manifest" "$tmp/err" && ok ||
  bad "the failed merge is not reported: $(cat "$tmp/err")"
! grep -q "failed: task 0" "$tmp/err" && ok || bad "task 0 reported as failed: $(cat "$tmp/err")"
# The task's log holds both attempts, each with reyes's own error.
log=$work/task-1.log
[ "$(grep -c "^reyes-farm: task 1 (tile 1,0), attempt [12] of 2: " "$log")" -eq 2 ] &&
  grep -q "attempt 1 failed (exit 1); running it once more" "$log" &&
  grep -q "attempt 2 failed (exit 1); the task fails" "$log" && ok || bad "task 1's log: $(cat "$log")"
[ "$(grep -c "cannot write the image" "$log")" -eq 2 ] && ok || bad "reyes's error, twice, in $(cat "$log")"
grep -q "merge: error: tile 1,0 (task 1, .*see $log" "$work/merge.log" && ok || bad "merge log: $(cat "$work/merge.log")"
# Nothing under the final names: the merge wrote nothing.
[ ! -e "$tmp/img/beauty.exr" ] && [ ! -e "$tmp/img/n.exr" ] && ok || bad "a final image exists: $(ls "$tmp/img")"
# A task whose first attempt fails and whose second succeeds: the retry
# renders the tile, the run succeeds, and the image is one process's. The
# tasks run a reyes (reyes-farm --reyes) that fails the first time each
# tile asks (a stand-in for a node that lost its mount for a moment).
cat >"$tmp/flaky-reyes" <<EOF
#!/bin/sh
case " \$* " in *" --list-frames "*) exec "$bin/reyes" "\$@" ;; esac
marker="$tmp/flaky-\$(echo "\$*" | cksum | cut -d' ' -f1)"
if [ ! -e "\$marker" ]; then : >"\$marker"; echo "flaky-reyes: failing once" >&2; exit 3; fi
exec "$bin/reyes" "\$@"
EOF
chmod +x "$tmp/flaky-reyes"
mkdir -p "$tmp/retry/img" "$tmp/retry-ref/img"
make_scene "$tmp/r.rib" gaussian 'Display "img/beauty.exr" "openexr" "rgba"'
(cd "$tmp/retry-ref" && "$bin/reyes" --quiet "$tmp/r.rib") || bad "reference render for the retry"
(cd "$tmp/retry" && "$bin/reyes-farm" --reyes "$tmp/flaky-reyes" --tiles 2x1 --wait "$tmp/r.rib" \
  >"$tmp/retry.out" 2>&1); rc=$?
[ $rc -eq 0 ] && ok || bad "a task that fails once: reyes-farm --wait exited $rc: $(cat "$tmp/retry.out")"
for t in 0 1; do
  log=$tmp/r.farm/task-$t.log
  grep -q "attempt 1 failed (exit 3); running it once more" "$log" && grep -q "flaky-reyes: failing once" "$log" &&
    ! grep -q "attempt 2 failed" "$log" && ok || bad "task $t's log after a retry: $(cat "$log")"
done
same_image "$tmp/retry-ref/img/beauty.exr" "$tmp/retry/img/beauty.exr" "after a retry"
finish
