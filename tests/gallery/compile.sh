#!/usr/bin/env bash
# Every gallery shader compiles with slc, without a warning, to a
# displacement (or surface) shader with the parameters the gallery sets.
set -u
slc=$1 root=$2
source "$(dirname "$0")/lib.sh"

dir=$root/scenes/gallery/shaders
n=0
for src in "$dir"/*.sl; do
  n=$((n + 1))
  name=$(basename "$src" .sl)
  out=$("$slc" -o "$tmp/$name.slo" "$src" 2>&1); rc=$?
  if [ $rc -ne 0 ] || [ ! -s "$tmp/$name.slo" ]; then bad "$name does not compile: $out"; continue; fi
  if grep -q warning <<<"$out"; then bad "$name compiles with warnings: $out"; else ok; fi
  info=$("$slc" --info "$tmp/$name.slo" 2>&1)
  case $name in
    gallery_*)
      # A displacement shader named like its file, with Km and the truedisp switch.
      grep -q "displacement.*$name" <<<"$info" && grep -qw Km <<<"$info" && grep -qw truedisp <<<"$info" \
        && ok || bad "$name: not a displacement shader with Km and truedisp: $info"
      ;;
  esac
done
# The eight displacements the gallery shows (issue 7) are all there.
for want in bumps dents ripples threads bricks tiles terrain thinridges; do
  [ -f "$dir/gallery_$want.sl" ] && ok || bad "gallery_$want.sl is missing"
done
[ $n -ge 8 ] && ok || bad "only $n shaders in $dir"
finish
