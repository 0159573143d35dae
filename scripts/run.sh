#!/usr/bin/env bash
# Quick start of Surface_mesh_patch_layout on Debian 12: installs what is missing,
# configures and builds in Release, then
#   scripts/run.sh demo   runs the patch_layout tool on the part shipped in data/
#   scripts/run.sh test   runs the whole test suite through ctest
#   scripts/run.sh sanitize  builds the tests and the tool with ASan + UBSan (build-sanitize/) and runs them
# Idempotent: packages already installed and an up-to-date build are not redone.
set -euo pipefail

mode="${1:-demo}"
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${SMPL_BUILD_DIR:-$root/build}"

packages=(g++ cmake make libcgal-dev libeigen3-dev libboost-dev libtbb-dev libgtest-dev libbenchmark-dev)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "installing: ${missing[*]}"
  sudo_cmd=""
  [ "$(id -u)" -eq 0 ] || sudo_cmd="sudo"
  $sudo_cmd apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

jobs="$(nproc 2>/dev/null || echo 2)"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release > "$build.configure.log" 2>&1 \
  || { cat "$build.configure.log"; exit 1; }

case "$mode" in
  demo)
    cmake --build "$build" --target patch_layout -j "$jobs"
    mkdir -p "$root/out"
    "$build/examples/patch_layout" "$root/data/demo_box.off" -o "$root/out/demo_box.patches.ply" \
      --curves "$root/out/demo_box.curves.polylines.txt" \
      --report "$root/out/demo_box.report.json" --curvature "$root/out/demo_box.curvature.ply"
    echo "outputs in $root/out/"
    ;;
  test)
    cmake --build "$build" -j "$jobs"
    ctest --test-dir "$build" --output-on-failure -j "$jobs"
    ;;
  sanitize)
    san="${SMPL_SANITIZE_BUILD_DIR:-$root/build-sanitize}"
    cmake -S "$root" -B "$san" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSMPL_SANITIZE=ON -DSMPL_BUILD_BENCHMARKS=OFF \
      > "$san.configure.log" 2>&1 || { cat "$san.configure.log"; exit 1; }
    cmake --build "$san" -j "$jobs"
    ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
      ctest --test-dir "$san" --output-on-failure -j "$jobs"
    ;;
  *)
    echo "usage: scripts/run.sh [demo|test|sanitize]" >&2
    exit 2
    ;;
esac
