#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Installs every build and run dependency of neuraltailor from Debian 12 packages.
# Idempotent: packages already present are left as they are.
set -euo pipefail

packages=(
  build-essential cmake ninja-build ccache pkg-config git python3
  libtorch-dev libgloo-dev libopenblas0-pthread
  libpcl-dev libflann-dev libeigen3-dev
  libyaml-cpp-dev libcli11-dev libgtest-dev libgmock-dev libbenchmark-dev nlohmann-json3-dev
  libassimp-dev assimp-testmodels libcgal-dev libembree-dev libpng-dev librsvg2-bin
  clang libclang-rt-14-dev
  libdxflib-dev libcairo2-dev python3-ezdxf poppler-utils
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages already installed"
  exit 0
fi

SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
echo "setup: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
echo "setup: done"
