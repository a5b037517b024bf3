#!/usr/bin/env bash
# `reyes --stats` and `reyes --profile FILE` from the command line.
set -u
reyes=$1 root=$2
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
pass=0 fail=0
ok() { pass=$((pass + 1)); }
bad() { echo "FAIL $*"; fail=$((fail + 1)); }

printf 'Display "%s/p.exr" "openexr" "rgba"\nFormat 48 32 1\nProjection "perspective" "fov" [40]\nWorldBegin\nLightSource "distantlight" 1\nSurface "plastic"\nTranslate 0 0 5\nSphere 2.2 -2.2 2.2 360\nTranslate 0 0 -10\nSphere 1 -1 1 360\nTranslate 0 0 14\nSphere 0.3 -0.3 0.3 360\nWorldEnd\n' "$tmp" >"$tmp/p.rib"

# --stats: every counter the issue names, with the behind-the-camera sphere
# culled and the small one behind the big one occlusion-culled (the big one
# covers the two buckets around the centre).
out=$("$reyes" --stats --shaderpath "$root/shaders" "$tmp/p.rib" 2>&1); rc=$?
[ $rc -eq 0 ] && ok || bad "--stats: rc=$rc out=$out"
for field in "primitives  *3" "dicing ratio  *[0-9]" "splits" "eye splits" "culled  *[1-9]" "occlusion culled  *[1-9]" "grids  *[1-9]" "micropolygons  *[1-9]" \
             "shaded points  *[1-9]" "displacement violations  *0" "time bound/split" "time dice" "time shade" \
             "time hide" "time total" "peak memory"; do
  grep -q "$field" <<<"$out" && ok || bad "--stats lacks '$field': $out"
done

# --profile: JSON with per-line counters of both shaders, and the top lines printed.
out=$("$reyes" --profile "$tmp/prof.json" "$tmp/p.rib" 2>&1); rc=$?
[ $rc -eq 0 ] && [ -s "$tmp/prof.json" ] && ok || bad "--profile: rc=$rc out=$out"
json=$(cat "$tmp/prof.json" 2>/dev/null)
for key in '"name":"plastic"' '"name":"distantlight"' '"lines":[{"file":' '"uniform":' '"varying":' \
           '"activePoints":' '"gridPoints":' '"nanoseconds":' '"runs":' '"hints":['; do
  grep -qF "$key" <<<"$json" && ok || bad "profile JSON lacks $key"
done
if command -v python3 >/dev/null; then
  python3 -c 'import json,sys; json.load(open(sys.argv[1]))' "$tmp/prof.json" && ok || bad "profile is not valid JSON"
fi
grep -q "most expensive source lines" <<<"$out" && grep -q "plastic" <<<"$out" && ok || bad "no top lines: $out"
[ ! -e "$tmp/prof.json.tmp" ] && ok || bad "temporary profile left behind"

# An unwritable profile is an error, and leaves nothing behind.
"$reyes" --quiet --profile "$tmp/nodir/prof.json" "$tmp/p.rib" >/dev/null 2>&1; rc=$?
[ $rc -eq 1 ] && [ ! -e "$tmp/nodir" ] && ok || bad "unwritable --profile: rc=$rc"

echo "stats_profile: $pass passed, $fail failed"
[ $fail -eq 0 ]
