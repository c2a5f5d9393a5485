#!/usr/bin/env bash
# The README's two commands:
#   bash cmake/dev.sh example   set up, build (Release) and run the main example
#   bash cmake/dev.sh test      set up, build and run the whole test suite (ctest)
# Environment: MORPHOMAP_WERROR=ON (warnings are errors), MORPHOMAP_ALSO_SANITIZE=ON
# (a second build under AddressSanitizer + UndefinedBehaviorSanitizer, tests run again),
# MORPHOMAP_JOBS (parallel jobs, default: all cores).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$here"
jobs=${MORPHOMAP_JOBS:-$(nproc)}
werror=${MORPHOMAP_WERROR:-OFF}
main_example=${MORPHOMAP_EXAMPLE:-fabric_tearing}

configure() { # build-dir, extra cmake args...
  local dir=$1; shift
  cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=Release -DMORPHOMAP_WERROR="$werror" "$@" >"$dir.configure.log" 2>&1 ||
    { cat "$dir.configure.log" >&2; echo "MorphoMap: CMake configuration failed (log: $dir.configure.log)" >&2; exit 1; }
}

case "${1:-}" in
  example)
    bash cmake/setup-debian.sh
    configure build
    cmake --build build -j "$jobs" --target morphomap morphomap_packs
    out="$here/build/out/$main_example"
    build/bin/morphomap run "examples/$main_example/model.json" --out "$out"
    build/bin/morphomap render "$out" -o "$out/render" --sheet --quiet
    echo "MorphoMap: the frames of examples/$main_example are in $out (run.json beside them),"
    echo "           rendered one PNG per frame in $out/render, with a contact sheet: $out/render/sheet.png"
    ;;
  test)
    bash cmake/setup-debian.sh
    configure build
    cmake --build build -j "$jobs"
    ctest --test-dir build --output-on-failure -j "$jobs"
    if [[ "${MORPHOMAP_ALSO_SANITIZE:-OFF}" == ON ]]; then
      echo "MorphoMap: the tests once more under AddressSanitizer + UndefinedBehaviorSanitizer"
      configure build-asan -DMORPHOMAP_SANITIZE=address,undefined -DMORPHOMAP_BUILD_BENCHMARKS=OFF \
        -DCMAKE_BUILD_TYPE=RelWithDebInfo
      cmake --build build-asan -j "$jobs"
      ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
        LSAN_OPTIONS="suppressions=$here/tests/lsan.supp:print_suppressions=0" \
        ctest --test-dir build-asan --output-on-failure -j "$jobs" -LE no-sanitize
    fi
    ;;
  *)
    echo "usage: bash cmake/dev.sh example|test" >&2
    exit 2
    ;;
esac
