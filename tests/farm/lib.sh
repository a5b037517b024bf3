# Sourced by the farm tests, which are run as  TEST.sh BINDIR SOURCEDIR.
# Gives: $bin (reyes, reyes-merge, reyes-farm), $root, a temporary $tmp,
# ok/bad counters, need_cluster, make_scene, same_image and finish.
bin=$(cd "$1" && pwd) root=$(cd "$2" && pwd)  # absolute: the tests change directory
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
pass=0 fail=0
ok() { pass=$((pass + 1)); }
bad() { echo "FAIL $*"; fail=$((fail + 1)); }

# The tests need the local cluster (scripts/slurm-local.sh start). CI starts
# it and sets REYES_FARM_REQUIRED=1, so that a cluster that is down fails;
# elsewhere the test is skipped (exit 77).
need_cluster() {
  eval "$(bash "$root/scripts/slurm-local.sh" env)"
  local out
  if ! out=$(bash "$root/scripts/slurm-local.sh" status 2>&1); then
    if [ "${REYES_FARM_REQUIRED:-0}" != 0 ]; then
      echo "FAIL REYES_FARM_REQUIRED is set and the local Slurm cluster is down: $out"
      exit 1
    fi
    echo "SKIP the local Slurm cluster is down (bash scripts/slurm-local.sh start): $out"
    exit 77
  fi
}

# make_scene OUT FILTER DISPLAY...: scenes/default.rib at 160x120 with pixel
# filter FILTER (its width 2 2) and the given Display lines in place of its
# own; the shader path is made absolute so the scene renders from any
# directory (the tests render in directories of their own, with relative
# Display names).
make_scene() {
  local out=$1 filter=$2
  shift 2
  printf '%s\n' "$@" >"$out.displays"
  # The displays go where the scene's own Display line was.
  sed -e "/^Display /{r $out.displays" -e 'd}' -e 's/^Format .*/Format 160 120 1/' \
    -e "s/^PixelFilter .*/PixelFilter \"$filter\" 2 2/" \
    -e "s|\"shaders:scenes/gallery/shaders:&\"|\"$root/shaders:$root/scenes/gallery/shaders:\&\"|" \
    "$root/scenes/default.rib" >"$out"
  rm "$out.displays"
}

# The header as `oiiotool --info -v` prints it, without the file's name and
# the time of writing (OpenImageIO stamps a DateTime on what reyes-merge writes).
image_info() { oiiotool --info -v "$1" 2>&1 | sed -e 1d -e 's/^[^:]*: *\([0-9]* x\)/\1/' | grep -v DateTime; }

# same_image A B WHAT: the pixels are equal bit for bit and the channels,
# data window, display window and the rest of the header agree.
same_image() {
  local a=$1 b=$2 what=$3 out
  if [ ! -s "$a" ] || [ ! -s "$b" ]; then
    bad "$what: missing image: $(ls -l "$a" "$b" 2>&1 | tr '\n' ' ')"
    return
  fi
  out=$(oiiotool "$a" "$b" --diff --fail 0 --warn 0 2>&1)
  grep -q PASS <<<"$out" && ok || bad "$what: $a and $b differ: $out"
  if [ "$(image_info "$a")" = "$(image_info "$b")" ]; then ok; else
    bad "$what: headers differ: $(diff <(image_info "$a") <(image_info "$b") | tr '\n' ' ')"
  fi
}

finish() {
  echo "$pass passed, $fail failed"
  [ "$fail" -eq 0 ]
}
