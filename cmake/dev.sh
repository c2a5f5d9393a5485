#!/usr/bin/env bash
# The README's two commands:
#   bash cmake/dev.sh example   set up, build (Release) and run the main example
#   bash cmake/dev.sh test      set up, build and run the whole test suite (ctest)
# and one for maintainers:
#   bash cmake/dev.sh gallery   run every example of cmake/gallery.list, rewrite docs/gallery/*.png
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
    build/bin/morphomap run "examples/$main_example/model.json" --out "$out" --gif
    echo "MorphoMap: the frames of examples/$main_example are in $out (run.json beside them),"
    echo "           rendered as the run went, one PNG per frame in $out/render, with a contact"
    echo "           sheet $out/render/sheet.png and an animation $out/render/animation.gif"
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
  gallery)
    bash cmake/setup-debian.sh
    configure build
    cmake --build build -j "$jobs" --target morphomap morphomap_packs
    # Each line: name, model, frames A:B:S of the sheet, tile size, colouring, then --set overrides.
    grep -v '^#' cmake/gallery.list | while read -r name model frames size color sets; do
      [[ -n "$name" ]] || continue
      out="$here/build/gallery/$name"
      rm -rf "$out"
      set_args=()
      for s in $sets; do set_args+=(--set "$s"); done
      build/bin/morphomap run "$model" --out "$out" --quiet "${set_args[@]}"
      build/bin/morphomap render "$out" -o "docs/gallery/$name.png" --sheet --frames "$frames" \
        --size "$size" --color-by "$color" --quiet
      echo "MorphoMap: docs/gallery/$name.png"
    done
    # the paper's Figure 13 as one sweep (examples/plate_cracks/README.md): a row per threshold
    out="$here/build/gallery/plate_cracks_sweep"
    rm -rf "$out"
    build/bin/morphomap sweep examples/plate_cracks/model.json --vary sense.threshold=1.03,1.06,1.10 \
      --sheet-frames 0:35:7 --sheet-size 200x130 --out "$out" >/dev/null
    cp "$out/sheet.png" docs/gallery/plate_cracks_sweep.png
    echo "MorphoMap: docs/gallery/plate_cracks_sweep.png"
    ;;
  *)
    echo "usage: bash cmake/dev.sh example|test|gallery" >&2
    exit 2
    ;;
esac
