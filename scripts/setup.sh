#!/usr/bin/env bash
# Installs every Debian package that waymark's build, tests and benchmarks need.
# Safe to run again; run as root (or with sudo available).
set -euo pipefail

packages=(
  build-essential cmake pkg-config clang-format
  python3                  # markers/tables/generate_tables.py and its ctest check
  clang                    # the fuzz targets (fuzz/README.md) are built with clang ...
  libclang-rt-14-dev       # ... and link its libFuzzer and sanitizer runtimes (libclang_rt.fuzzer)
  libopencv-dev            # core, imgproc, imgcodecs, videoio, calib3d
  libeigen3-dev
  libcli11-dev
  nlohmann-json3-dev
  libyaml-cpp-dev
  libceres-dev             # Ceres 2.1: the bundle adjustment of waymark map build (maps only)
  libgtest-dev libgmock-dev
  libbenchmark-dev
  opencv-doc               # real chessboard photos used by tests (examples/data)
  libopencv-contrib-dev    # peer: OpenCV aruco (bench and comparison tests only)
  libapriltag-dev          # peer: AprilTag 3 (bench only)
  libmrgingham-dev         # peer: mrgingham checkerboard detector (bench only)
  visp-images-data         # ViSP's AprilTag renders and photo with their truth (bench/markers)
  libvisp-doc              # ViSP's testAprilTag/perfApriltagDetection: those images' sizes and intrinsics
)

sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  export DEBIAN_FRONTEND=noninteractive
  "${sudo_cmd[@]}" apt-get update -q
  "${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
fi
echo "waymark setup: all packages present"
