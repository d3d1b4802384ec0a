#!/usr/bin/env bash
# Installs the Debian packages gridnav builds and tests with (only those missing).
set -euo pipefail
packages=(
  cmake ninja-build g++ clang libclang-rt-14-dev python3
  libgtest-dev libbenchmark-dev librapidcheck-dev
  libyaml-cpp-dev libcli11-dev nlohmann-json3-dev libfmt-dev libeigen3-dev libcairo2-dev pkg-config
  clang-format chromium nodejs pybind11-dev python3-dev python3-numpy python3-scipy python3-matplotlib python3-pytest
  python3-pil python3-venv python3-pip python3-setuptools python3-wheel mypy help2man git libspng-dev
  parallel
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
# The replay page's browser test installs playwright-core with npm (Debian's nodejs lacks it).
command -v npm > /dev/null || missing+=(npm)
if [ ${#missing[@]} -gt 0 ]; then
  sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  echo "installing: ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  $sudo apt-get install -y --no-install-recommends "${missing[@]}" ||
    { $sudo apt-get update && $sudo apt-get install -y --no-install-recommends "${missing[@]}"; }
fi
