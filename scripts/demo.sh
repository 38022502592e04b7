#!/usr/bin/env bash
# Installs the dependencies, builds waymark and runs the built-in demo: a go-kart closing in
# on a checkerboard, tracked, with the pose stream on stdout, annotated frames in waymark_demo/
# and the error against the ground truth on stderr.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)" --target waymark_cli
build/apps/waymark/waymark demo --out waymark_demo
