#!/usr/bin/env bash
# Installs, from Debian 12's packages, whatever the build and the tests need
# and the machine does not have yet. Safe to run again: it installs nothing
# that is already there. Run as root (or with sudo on the PATH).
set -euo pipefail

packages=(
  build-essential cmake pkg-config git
  clang libclang-rt-14-dev            # sanitizer and libFuzzer builds
  zlib1g-dev libtbb-dev libglm-dev libfmt-dev libcli11-dev
  libopenimageio-dev openimageio-tools libopenexr-dev libimath-dev
  libtiff-dev libpng-dev              # the TIFF and PNG displays
  libosd-dev libmcpp-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  fonts-dejavu-core                   # labels in the gallery contact sheet
  chromium                            # headless: the profile report's test and screenshots
  slurm-wlm munge python3             # reyes-farm and the local one-node cluster of its tests
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: everything is installed"
  exit 0
fi

sudo=""
if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
