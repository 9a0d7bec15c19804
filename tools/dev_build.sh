#!/usr/bin/env bash
# Developer build: compile the C libraries with CMake and copy them next to
# the Python sources, so that `PYTHONPATH=ground python -m pytest ...` runs
# against the working tree without reinstalling. Users and CI use `pip install .`.
# BUILD_DIR lets parallel builds use separate trees.
set -euo pipefail
cd "$(dirname "$0")/.."
build="${BUILD_DIR:-build/dev}"
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build "$build" -j2 > /dev/null
find "$build" -maxdepth 3 -name 'libphasebal_*.so' | while read -r lib; do
  cp "$lib" "ground/phasebal/$(basename "$lib").tmp.$$"
  mv -f "ground/phasebal/$(basename "$lib").tmp.$$" "ground/phasebal/$(basename "$lib")"
done
