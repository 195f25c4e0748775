#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Installs every build, test and benchmark dependency of chutewear from Debian packages.
# Idempotent: packages already present are skipped and nothing is printed for them.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config
  libyaml-cpp-dev libeigen3-dev libcli11-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev libsuitesparse-dev libopenblas0-pthread libnlopt-cxx-dev
  python3 python3-vtk9 python3-numpy python3-matplotlib python3-yaml chromium
  libopenmpi-dev openmpi-bin
)
# Peers used only by bench/ (not needed to build or test).
if [[ "${CHUTEWEAR_BENCH_PEERS:-0}" == 1 ]]; then
  packages+=(liggghts calculix-ccx openmpi-bin time)
fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
    missing+=("$p")
  fi
done
[[ ${#missing[@]} -eq 0 ]] && exit 0

echo "install-deps: installing ${missing[*]}" >&2
sudo_cmd=()
[[ $(id -u) -ne 0 ]] && sudo_cmd=(sudo)
export DEBIAN_FRONTEND=noninteractive
if ! "${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}" >/tmp/chutewear-apt.log 2>&1; then
  "${sudo_cmd[@]}" apt-get update -q >>/tmp/chutewear-apt.log 2>&1
  "${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}" >>/tmp/chutewear-apt.log 2>&1 \
    || { echo "install-deps: apt-get failed, see /tmp/chutewear-apt.log" >&2; exit 1; }
fi
