#!/usr/bin/env bash
# Installs every Debian 12 package that tmprl needs to build, test and plot.
# Idempotent: packages already present are skipped by apt-get.
set -euo pipefail

packages=(
  build-essential cmake pkg-config git
  libbullet-dev libompl-dev libboost-dev libeigen3-dev libassimp-dev
  libcairo2-dev libosmesa6-dev libgl-dev libfreetype-dev fonts-dejavu-core   # maps; perspective views
  libgtest-dev libgmock-dev libbenchmark-dev
  libyaml-cpp-dev nlohmann-json3-dev libcli11-dev libspdlog-dev libfmt-dev
  libpng-dev gringo python3 python3-matplotlib
  python3-pil python3-yaml   # test/data/maps/make_floors.py, the segmentation corpus
  pybind11-dev python3-dev python3-numpy python3-pytest   # the Python module and its tests
  clang-format-14 universal-ctags   # tools/format.sh and tools/house_check.py, which CI runs
  slurm-wlm munge   # tools/slurm/local-cluster.sh and the Slurm test
  chromium chromium-driver python3-selenium   # the replay viewer's test in a real browser
  libavcodec-dev libavformat-dev libswscale-dev libavutil-dev   # replay videos (FFmpeg's libraries)
  ffmpeg   # ffprobe, which the video test reads the videos with
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
