#!/usr/bin/env bash
# Counts how many of tests/cli/later_releases/'s exported-style RIB files a
# `reyes` binary renders cleanly: per case its exit status and error count,
# then the totals and how many of the images the cases name were written.
# Usage: scripts/later-releases-count.sh REYES   (README, issue 20 figures)
set -u
[ $# -eq 1 ] || { echo "usage: $0 REYES" >&2; exit 2; }
reyes=$(realpath "$1")
here=$(cd "$(dirname "$0")/../tests/cli/later_releases" && pwd)
cases=0 clean=0 errors=0 named=0 written=0
for f in "$here"/*.rib; do
  name=$(basename "$f")
  case $name in base_*) continue ;; esac
  cases=$((cases + 1))
  dir=$(mktemp -d)
  err=$(cd "$dir" && "$reyes" "$f" 2>&1 >/dev/null); rc=$?
  e=$(grep -c ': error:' <<<"$err")
  errors=$((errors + e))
  for img in $(grep '^# compare: ' "$f" | awk '{print $3}'); do
    named=$((named + 1))
    [ -f "$dir/$img" ] && written=$((written + 1))
  done
  [ $rc -eq 0 ] && [ "$e" -eq 0 ] && clean=$((clean + 1))
  echo "$name: exit $rc, $e error(s)"
  rm -rf "$dir"
done
echo "$cases cases, $clean clean, $errors errors; $written of $named images written"
