#!/usr/bin/env bash
# Quick start of Surface_mesh_patch_layout on Debian 12: installs what is missing,
# configures and builds in Release, then
#   scripts/run.sh demo   runs the patch_layout tool on the part shipped in data/
#   scripts/run.sh test   runs the whole test suite through ctest
#   scripts/run.sh sanitize  builds the tests and the tool with ASan + UBSan (build-sanitize/, -O1 -g1) and runs them
#   scripts/run.sh cgal6 TARBALL  unpacks CGAL 6.x's release TARBALL (e.g. ../shared/cgal/cgal-6.1.1.tar.xz),
#                            builds the tests and examples against it (build-cgal6/) and runs them
# Idempotent: packages already installed and an up-to-date build are not redone.
set -euo pipefail

mode="${1:-demo}"
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${SMPL_BUILD_DIR:-$root/build}"

# the build and the tests; the manual (doxygen, MathJax); the tool's HTML report (three.js)
# and its test in a headless browser (chromium)
packages=(g++ cmake make libcgal-dev libeigen3-dev libboost-dev libtbb-dev libgtest-dev libbenchmark-dev
          doxygen libjs-mathjax libjs-three chromium)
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
# -Werror on the examples and the tool: a warning in the package's headers fails the build
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DSMPL_WERROR=ON > "$build.configure.log" 2>&1 \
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
    # -O1 -g1: line tables for the reports, in less than half the compile time of -O2 -g
    cmake -S "$root" -B "$san" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
      -DSMPL_SANITIZE=ON -DSMPL_BUILD_BENCHMARKS=OFF \
      > "$san.configure.log" 2>&1 || { cat "$san.configure.log"; exit 1; }
    cmake --build "$san" -j "$jobs"
    ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
      ctest --test-dir "$san" --output-on-failure -j "$jobs"
    ;;
  cgal6)
    tarball="${2:?usage: scripts/run.sh cgal6 CGAL-6.x.tar.xz}"
    cgal6="${SMPL_CGAL6_BUILD_DIR:-$root/build-cgal6}"
    mkdir -p "$cgal6/cgal"
    tar -xJf "$tarball" -C "$cgal6/cgal"
    cgal_dir="$(dirname "$(find "$cgal6/cgal" -maxdepth 2 -name CGALConfig.cmake | head -n 1)")"
    [ -f "$cgal_dir/CGALConfig.cmake" ] || { echo "no CGALConfig.cmake in $tarball" >&2; exit 1; }
    cmake -S "$root" -B "$cgal6" -DCMAKE_BUILD_TYPE=Release -DCGAL_DIR="$cgal_dir" -DSMPL_BUILD_BENCHMARKS=OFF \
      > "$cgal6.configure.log" 2>&1 || { cat "$cgal6.configure.log"; exit 1; }
    grep -q "Surface_mesh_patch_layout: CGAL 6\." "$cgal6.configure.log" \
      || { echo "the build did not pick up CGAL 6 from $cgal_dir" >&2; exit 1; }
    cmake --build "$cgal6" -j "$jobs"
    ctest --test-dir "$cgal6" --output-on-failure -j "$jobs"
    ;;
  *)
    echo "usage: scripts/run.sh [demo|test|sanitize|cgal6 TARBALL]" >&2
    exit 2
    ;;
esac
