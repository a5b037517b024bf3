#!/usr/bin/env bash
# `reyes --progress`: into a file or a pipe, one line at each tenth of the
# buckets ("reyes: 10% (10/100 buckets)"), no carriage returns; on a
# terminal the one line redrawn with carriage returns.
set -u
reyes=$1
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
pass=0 fail=0
ok() { pass=$((pass + 1)); }
bad() { echo "FAIL $*"; fail=$((fail + 1)); }
show() { cat -A "$1" | head -c 300; }  # the start of a log, control characters visible

# 160x160 pixels in 16x16 buckets: 100 buckets per frame.
frame() {
  cat <<RIB
FrameBegin $1
Display "$tmp/f$1.exr" "openexr" "rgba"
Format 160 160 1
Option "limits" "bucketsize" [16 16]
Projection "perspective" "fov" [40]
WorldBegin
Translate 0 0 4
Surface "constant"
Sphere 1 -1 1 360
WorldEnd
FrameEnd
RIB
}
frame 1 >"$tmp/one.rib"
{ frame 1; frame 2; } >"$tmp/two.rib"

# The lines a file gets: 10%, 20%, ... 100%, each with a bucket count that
# has reached that tenth and not the next.
"$reyes" --progress --threads 2 "$tmp/one.rib" 2>"$tmp/log"; rc=$?
[ $rc -eq 0 ] && ok || bad "render: rc=$rc $(show "$tmp/log")"
n=$(tr -cd '\r' <"$tmp/log" | wc -c)
[ "$n" -eq 0 ] && ok || bad "want no carriage return in a file, got $n"
want=$(seq 10 10 100 | tr '\n' ' ')
got=$(sed -n 's|^reyes: \([0-9]*\)% (\([0-9]*\)/100 buckets)$|\1|p' "$tmp/log" | tr '\n' ' ')
[ "$got" = "$want" ] && ok || bad "want the percentages '$want', got '$got': $(show "$tmp/log")"
lines=$(wc -l <"$tmp/log")
[ "$lines" -eq 10 ] && ok || bad "want 10 lines, got $lines: $(show "$tmp/log")"
# The bucket count of each line lies in its tenth: 10% is 10..19 of 100.
sed -n 's|^reyes: \([0-9]*\)% (\([0-9]*\)/100 buckets)$|\1 \2|p' "$tmp/log" >"$tmp/pairs"
if awk '{ if ($2 < $1 || $2 >= $1 + 10) exit 1 }' "$tmp/pairs"; then ok; else
  bad "a bucket count outside its tenth: $(tr '\n' ',' <"$tmp/pairs")"; fi
tail -1 "$tmp/log" | grep -qx 'reyes: 100% (100/100 buckets)' && ok || bad "last line: $(tail -1 "$tmp/log")"

# Each frame counts its own buckets: two frames, twenty lines.
"$reyes" --progress "$tmp/two.rib" 2>&1 | cat >"$tmp/log2"
n=$(grep -c '^reyes: [0-9]*% ([0-9]*/100 buckets)$' "$tmp/log2")
[ "$n" -eq 20 ] && ok || bad "two frames through a pipe: want 20 lines, got $n: $(show "$tmp/log2")"

# --quiet has no progress.
"$reyes" --progress --quiet "$tmp/one.rib" 2>"$tmp/log3"
[ ! -s "$tmp/log3" ] && ok || bad "--quiet printed: $(show "$tmp/log3")"

# On a terminal (a pseudo-terminal made by script(1)) the line is redrawn.
if command -v script >/dev/null; then
  script -qec "'$reyes' --progress '$tmp/one.rib'" /dev/null >"$tmp/tty" 2>&1
  grep -q $'\rreyes: 100/100 buckets (100%)' "$tmp/tty" && ok || bad "terminal: $(show "$tmp/tty")"
fi

echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
