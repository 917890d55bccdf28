#!/usr/bin/env bash
# Builds the walk twin (tools/walk-twin/twin.cpp) into target/walk-twin/twin, with Embree linked
# (--embree-rounds) when its headers are installed (apt-get install -y libembree-dev).
set -euo pipefail
cd "$(dirname "$0")/../.."
mkdir -p target/walk-twin
FLAGS="-O3 -march=native -ffp-contract=off -std=c++17 -Wall -Wextra"
if [ -f /usr/include/embree3/rtcore.h ]; then
    ${CXX:-g++} $FLAGS -DWITH_EMBREE tools/walk-twin/twin.cpp -o target/walk-twin/twin -lembree3
else
    ${CXX:-g++} $FLAGS tools/walk-twin/twin.cpp -o target/walk-twin/twin
fi
echo "built target/walk-twin/twin"
