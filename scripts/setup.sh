#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Installs the build and run dependencies of neuraltailor from Debian 12
# packages; with --tests also what the tests, benchmarks, sanitizer build and
# fuzzers need. Idempotent: packages already present are left as they are.
#
#   bash scripts/setup.sh            # to build and run neuraltailor
#   bash scripts/setup.sh --tests    # and to build and run every test
set -euo pipefail

packages=(
  build-essential cmake ninja-build ccache pkg-config git python3
  libtorch-dev libgloo-dev libopenblas0-pthread
  libpcl-dev libflann-dev libeigen3-dev libboost-dev
  libyaml-cpp-dev libcli11-dev nlohmann-json3-dev
  libassimp-dev assimp-testmodels libcgal-dev libembree-dev libpng-dev
  libdxflib-dev libcairo2-dev
)
case "${1:-}" in
  --tests)
    # GoogleTest and Google Benchmark; clang with its sanitizer and libFuzzer
    # runtimes; ezdxf, poppler and rsvg read back the DXF, PDF and SVG files.
    packages+=(libgtest-dev libgmock-dev libbenchmark-dev clang libclang-rt-14-dev
               python3-ezdxf poppler-utils librsvg2-bin) ;;
  "") ;;
  *) echo "usage: bash scripts/setup.sh [--tests]" >&2; exit 2 ;;
esac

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
