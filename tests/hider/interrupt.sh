#!/bin/bash
# Ctrl-C during a render: the reyes command stops after the buckets in
# flight, exits 130, and leaves a valid EXR holding the finished buckets
# (and empty ones for the rest) under its final name, with no partial file.
#   interrupt.sh REYES OIIOTOOL
set -u
reyes=$1
oiiotool=$2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail() { echo "FAIL: $*"; cat "$dir/log" 2>/dev/null; exit 1; }

cat > "$dir/big.rib" <<RIB
Format 1024 1024 1
PixelSamples 8 8
PixelFilter "gaussian" 2 2
Option "limits" "bucketsize" [16 16]
Projection "perspective" "fov" [40]
Display "$dir/out.exr" "openexr" "rgba"
WorldBegin
Surface "constant"
Translate 0 0 3
Patch "bilinear" "P" [-2 2 0 2 2 0 -2 -2 0 2 -2 0]
WorldEnd
RIB

"$reyes" --progress --threads 1 "$dir/big.rib" 2> "$dir/log" &
pid=$!
# Wait until some buckets are finished (into a file, --progress writes a
# line at each tenth of the buckets: "reyes: 10% (410/4096 buckets)").
for _ in $(seq 1 2400); do
  grep -Eq "reyes: [1-9][0-9]*% " "$dir/log" && break
  kill -0 $pid 2>/dev/null || break
  sleep 0.05
done
kill -INT $pid 2>/dev/null
wait $pid
rc=$?
grep -q "reyes: 100%" "$dir/log" && fail "the render finished before the interrupt; make the scene heavier"
[ $rc -eq 130 ] || fail "exit status $rc, expected 130"
grep -q "render interrupted" "$dir/log" || fail "no 'render interrupted' warning"
left=$(ls -A "$dir" | sort | tr '\n' ' ')
[ "$left" = "big.rib log out.exr " ] || fail "files left: $left"
# A valid image: every pixel's alpha is 0 (bucket not finished) or 1, and
# both occur.
stats=$("$oiiotool" "$dir/out.exr" --printstats 2>&1) || fail "oiiotool cannot read out.exr: $stats"
echo "$stats" | grep -Eq "Min: +[0-9.]+ +[0-9.]+ +[0-9.]+ +0\.0+ " || fail "no empty bucket: $stats"
echo "$stats" | grep -Eq "Max: +[0-9.]+ +[0-9.]+ +[0-9.]+ +1\.0+ " || fail "no finished bucket: $stats"
echo "ok: interrupted with exit 130, out.exr valid"
