#!/usr/bin/env bash
# Installs, with apt-get, whichever of workcell's Debian build dependencies are missing.
set -euo pipefail
packages=(build-essential cmake libeigen3-dev libyaml-cpp-dev libnlopt-cxx-dev libfcl-dev
          libassimp-dev nlohmann-json3-dev pkg-config libgtest-dev libbenchmark-dev liburdfdom-dev libdxflib-dev liborocos-kdl-dev)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi
sudo=""
if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
echo "install-deps: installing ${missing[*]}"
$sudo apt-get update -q
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
