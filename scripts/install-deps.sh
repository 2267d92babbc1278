#!/usr/bin/env bash
# Installs Osteon's build and test dependencies from Debian 12's archive.
# Idempotent and non-interactive: packages already present are not touched, and
# `apt-get update` runs only when something is missing.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config
  libopenscenegraph-dev openscenegraph        # OSG 3.6 + osgviewer/osgconv
  libinsighttoolkit5-dev libgdcm-dev          # ITK 5.2 with GDCM for DICOM
  libfcl-dev                                  # FCL 0.7 proximity queries
  libspnav-dev                                # spacenavd's client: the SpaceMouse tracker
  libboost-dev zlib1g-dev
  libyaml-cpp-dev                             # config/ files
  nlohmann-json3-dev                          # .mrk.json, reports
  libcli11-dev                                # osteon's subcommand CLI
  libmeshoptimizer-dev                        # mesh simplification
  libimgui-dev                                # Dear ImGui 1.86: the studio's panels
  libgtest-dev libgmock-dev libbenchmark-dev
  xvfb xauth libgl1-mesa-dri                  # headless render tests (llvmpipe)
  xdotool                                     # real X events for the studio window's test
  fonts-dejavu-core                           # the viewer's overlay text
  bsdutils                                    # `script`: a pseudo-terminal for the progress-bar test
  clang libclang-rt-14-dev                    # libFuzzer for fuzz/ (scripts/fuzz.sh)
  clang-format                                # the code's layout (scripts/check-format.sh)
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if ((${#missing[@]} == 0)); then
  exit 0
fi

if [[ $(id -u) -ne 0 ]]; then
  echo "install-deps: missing packages: ${missing[*]}; run this script as root" >&2
  exit 2
fi

echo "install-deps: installing ${#missing[@]} missing package(s): ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
apt-get update -q
apt-get install -y -q --no-install-recommends "${missing[@]}"
