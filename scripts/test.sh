#!/usr/bin/env bash
# The README's second command: the whole test suite. Builds twice: an
# optimised gcc build whose tests run first, then a clang ASan+UBSan build
# that runs the same tests again (but the farm's, whose Python and Slurm gain
# nothing from sanitizers) plus bounded libFuzzer runs of the parsers.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc)

bash scripts/install-deps.sh

echo "== gcc RelWithDebInfo build"
cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build build -j"$jobs"
# The farm tests (label farm) render through a local one-node Slurm cluster,
# started here and stopped when the gcc tests are done (or the script fails);
# one that was already up is left running.
started=0
if ! bash scripts/slurm-local.sh status >/dev/null; then
  bash scripts/slurm-local.sh start
  started=1
  trap 'bash scripts/slurm-local.sh stop' EXIT
fi
REYES_FARM_REQUIRED=1 ctest --test-dir build --output-on-failure -j"$jobs"
if [ $started -eq 1 ]; then
  bash scripts/slurm-local.sh stop
  trap - EXIT
fi

echo "== clang ASan+UBSan build, with fuzz targets"
CC=clang CXX=clang++ cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Debug \
  -DREYES_SANITIZE=ON -DREYES_FUZZ=ON -DREYES_BUILD_BENCH=OFF >/dev/null
cmake --build build-asan -j"$jobs"
# libmcpp (a system library) leaks small blocks inside its own calls; only
# those leaks are suppressed.
# OpenImageIO 2.4's own TextureSystem::destroy (a system library) frees its
# implementation object through a base-sized delete, which ASan reports as a
# new-delete type mismatch inside libOpenImageIO; that one check is off.
# Debian 12's clang 14 runtime intercepts __tls_get_addr and takes a dynamic
# TLS block that starts 16 bytes into a page for a glibc 2.19 header, reading
# the words before it as the block's bounds; the block of OpenImageIO, which
# a render loads with dlopen (oiio/loader.h), lands there now and then, and
# LeakSanitizer's tracer then crashes at exit after every test has passed
# ("Tracer caught signal 11", OiioModule.LoadedOnlyByARenderThatReadsAMap).
# The interceptor is off (later runtimes no longer make that guess).
ASAN_OPTIONS=detect_leaks=1:new_delete_type_mismatch=0:intercept_tls_get_addr=0 UBSAN_OPTIONS=print_stacktrace=1 \
  LSAN_OPTIONS=suppressions="$PWD/tests/slvm/lsan_mcpp.supp":print_suppressions=0 \
  ctest --test-dir build-asan --output-on-failure -j"$jobs" -LE farm
