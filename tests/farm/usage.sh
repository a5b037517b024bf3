#!/usr/bin/env bash
# reyes-farm's bad input: each case exits 2 with a message naming the
# problem, before anything is submitted or written. Needs no cluster.
#   usage.sh BINDIR SOURCEDIR
set -u
source "$(dirname "$0")/lib.sh"

printf 'FrameBegin 1\nWorldBegin\nWorldEnd\nFrameEnd\nFrameBegin 2\nWorldBegin\nWorldEnd\nFrameEnd\n' >"$tmp/two.rib"
printf 'WorldBegin\nWorldEnd\n' >"$tmp/one.rib"
printf 'FrameBegin 1\nWorldBegin\nWorldEnd\nFrameEnd\nWorldBegin\nWorldEnd\n' >"$tmp/mixed.rib"
printf 'Format 8 8 1\n' >"$tmp/noworld.rib"

# expect "ARGS" PATTERN: reyes-farm ARGS exits 2 and its message matches PATTERN.
expect() {
  local out rc
  # shellcheck disable=SC2086  # ARGS are words
  out=$(cd "$tmp" && "$bin/reyes-farm" $1 2>&1); rc=$?
  [ $rc -eq 2 ] && grep -q -- "$2" <<<"$out" && ok || bad "reyes-farm $1: exit $rc, expected 2 and '$2': $out"
}
expect "" "usage:"
for t in 0x2 2x0 2 2x x2 axb 1x-1; do expect "--tiles $t two.rib" "error: --tiles '$t': expected CxR"; done
expect "nothere.rib" "error: nothere.rib: no such file"
expect "-" "standard input"
expect "--threads 0 two.rib" "error: --threads 0"
expect "--frames 1,x two.rib" "error: --frames '1,x': 'x' is not a frame"
expect "--frames 3-2 two.rib" "the range '3-2' is empty"
expect "--frames 2,3,5-6 two.rib" "two.rib has no FrameBegin 3, 5, 6 (its frames: 1, 2)"
expect "--frames 1 one.rib" "one.rib has no FrameBegin 1 (its frames: none)"
expect "mixed.rib" "outside any FrameBegin"
expect "noworld.rib" "no world block"
# Nothing was submitted: no work directory was made.
left=$(cd "$tmp" && echo *)
[ "$left" = "mixed.rib noworld.rib one.rib two.rib" ] && ok || bad "reyes-farm left files: $left"
finish
