#!/usr/bin/env bash
# Installs every Debian package mmvo needs to build, test and run. Idempotent: packages already
# present are skipped, so a second run costs one dpkg query. Needs root (CI and dev machines are).
# qemu-user runs the renderer's shading tests on an emulated CPU without AVX (the baseline code
# path; sim/render/CMakeLists.txt). --browser also installs Chromium, which only the `report` ctest label needs (it renders the
# HTML report of `mmvo eval` headless); --fuzz also installs clang and libFuzzer (tools/fuzz.sh).
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config clang-format
  libeigen3-dev libembree-dev libtbb-dev libyaml-cpp-dev libcli11-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev libpng-dev libopencv-dev
  libbullet-dev libosmesa6-dev libceres-dev libnanoflann-dev libspdlog-dev libfmt-dev libpolyclipping-dev
  qemu-user
)

case "${1:-}" in
  --browser) packages+=(chromium) ;;
  --fuzz) packages+=(clang libfuzzer-14-dev) ;;  # tools/fuzz.sh: libFuzzer is clang's
esac

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages present"
  exit 0
fi

if [ "$(id -u)" -ne 0 ]; then
  echo "setup: missing packages (${missing[*]}); run as root to install them" >&2
  exit 1
fi

echo "setup: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
apt-get update -q
apt-get install -y -q --no-install-recommends "${missing[@]}"
