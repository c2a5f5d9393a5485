#!/usr/bin/env bash
# The README's two commands:
#   bash cmake/dev.sh example   set up, build (Release) and run the main example
#   bash cmake/dev.sh test      set up, build and run the whole test suite (ctest)
# and two for maintainers:
#   bash cmake/dev.sh gallery   run every example of cmake/gallery.list, rewrite docs/gallery/*.png
#   bash cmake/dev.sh fuzz [SECONDS]  build the fuzz targets (clang, build-asan/) and run each for
#                               SECONDS (default 300); findings in build-asan/findings/<target>/
# Environment: MORPHOMAP_WERROR=ON (warnings are errors), MORPHOMAP_ALSO_SANITIZE=ON
# (a second build, with clang, under AddressSanitizer + UndefinedBehaviorSanitizer: the kernel's and
# the readers' tests run again, then every fuzz target for MORPHOMAP_FUZZ_SECONDS, default 20;
# =all builds and runs every test there), MORPHOMAP_JOBS (parallel jobs, default: all
# cores).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$here"
jobs=${MORPHOMAP_JOBS:-$(nproc)}
werror=${MORPHOMAP_WERROR:-OFF}
main_example=${MORPHOMAP_EXAMPLE:-fabric_tearing}

generator=()
command -v ninja >/dev/null && generator=(-G Ninja)

configure() { # build-dir, extra cmake args...
  local dir=$1; shift
  # A tree made by another generator stays with it (CMake refuses to switch in place).
  local gen=("${generator[@]}")
  [[ -f "$dir/CMakeCache.txt" ]] && gen=()
  cmake -S . -B "$dir" "${gen[@]}" -DCMAKE_BUILD_TYPE=Release -DMORPHOMAP_WERROR="$werror" "$@" \
    >"$dir.configure.log" 2>&1 ||
    { cat "$dir.configure.log" >&2; echo "MorphoMap: CMake configuration failed (log: $dir.configure.log)" >&2; exit 1; }
}

fuzz_targets=(pc2 mdd csv mesh_obj mesh_off mesh_ply mesh_stl spec_xml spec_json gmap model checkpoint studio)

# The sanitized tree, build-asan/ (docs/design/0025-build-time.md): clang with AddressSanitizer,
# UndefinedBehaviorSanitizer and the fuzzer's coverage, so one build serves both the tests run
# again under the sanitizers and the libFuzzer targets of tests/fuzz (docs/design/0024-fuzzing.md).
# Warnings are the g++ build's business.
sanitized_configure() {
  CC=clang-14 CXX=clang++-14 configure build-asan -DCMAKE_BUILD_TYPE=Fuzz -DMORPHOMAP_FUZZ=ON \
    -DMORPHOMAP_BUILD_BENCHMARKS=OFF -DMORPHOMAP_BUILD_PYTHON=OFF -DMORPHOMAP_WERROR=OFF "$@"
}

# Each target for $1 seconds from the kept corpus (new inputs go to build-asan/corpus/<target>);
# a crash, leak, timeout or broken contract leaves its input in build-asan/findings/<target>/.
fuzz_run() { # seconds, targets to skip, seed (empty: libFuzzer picks one)
  local seconds=$1 skip=" ${2:-} " failed=() t seed=()
  [[ -n "${3:-}" ]] && seed=(-seed="$3")
  for t in "${fuzz_targets[@]}"; do
    [[ "$skip" == *" $t "* ]] && { echo "MorphoMap: not fuzzing $t (tests/fuzz/open_findings)"; continue; }
    local work="build-asan/corpus/$t" findings="build-asan/findings/$t" dict=()
    mkdir -p "$work" "$findings"
    [[ -f "tests/fuzz/dictionaries/$t.dict" ]] && dict=(-dict="tests/fuzz/dictionaries/$t.dict")
    echo "MorphoMap: fuzzing $t for ${seconds}s"
    if ! ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=0 \
        UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
        LSAN_OPTIONS="suppressions=$here/tests/lsan.supp:print_suppressions=0" \
        "build-asan/fuzz/fuzz_$t" "$work" "tests/fuzz/corpus/$t" "${dict[@]}" \
        -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=65536 "${seed[@]}" \
        -artifact_prefix="$findings/" -print_final_stats=1 >"build-asan/fuzz-$t.log" 2>&1; then
      tail -n 40 "build-asan/fuzz-$t.log" >&2
      failed+=("$t")
    fi
    grep -E '^(stat::number_of_executed_units|stat::new_units_added)' "build-asan/fuzz-$t.log" |
      tr '\n' ' ' && echo
  done
  if [[ ${#failed[@]} -ne 0 ]]; then
    echo "MorphoMap: fuzzing found problems in: ${failed[*]} (inputs in build-asan/findings/;" \
         "reproduce with build-asan/fuzz/fuzz_<target> FILE)" >&2
    return 1
  fi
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
    sanitize=${MORPHOMAP_ALSO_SANITIZE:-OFF}
    if [[ "$sanitize" == ON || "$sanitize" == all ]]; then
      sanitized_configure
      # ON: the kernel's and the readers' tests (label sanitized) and the fuzzers; all: every test.
      if [[ "$sanitize" == all ]]; then
        echo "MorphoMap: every test once more under AddressSanitizer + UndefinedBehaviorSanitizer"
        cmake --build build-asan -j "$jobs"
        select=(-LE no-sanitize)
      else
        echo "MorphoMap: the kernel's and the readers' tests under AddressSanitizer + UBSan"
        cmake --build build-asan -j "$jobs" --target morphomap_sanitized_tests morphomap_fuzzers
        select=(-L sanitized)
      fi
      ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
        LSAN_OPTIONS="suppressions=$here/tests/lsan.supp:print_suppressions=0" \
        ctest --test-dir build-asan --output-on-failure -j "$jobs" "${select[@]}"
      echo "MorphoMap: every fuzz target for ${MORPHOMAP_FUZZ_SECONDS:-20} s"
      # Targets named in MORPHOMAP_FUZZ_SKIP (none by default) are left out: a target whose
      # finding is open (tests/fuzz/open_findings/README.md) until it is fixed.
      # A fixed seed: what CI finds, the next run finds again (dev.sh fuzz explores afresh).
      fuzz_run "${MORPHOMAP_FUZZ_SECONDS:-20}" "${MORPHOMAP_FUZZ_SKIP-}" \
        "${MORPHOMAP_FUZZ_SEED-1}"
    fi
    ;;
  fuzz)
    bash cmake/setup-debian.sh
    sanitized_configure
    cmake --build build-asan -j "$jobs" --target morphomap_fuzzers
    fuzz_run "${2:-300}"
    ;;
  gallery)
    bash cmake/setup-debian.sh
    configure build
    cmake --build build -j "$jobs" --target morphomap morphomap_packs
    # Each line: name, model, frames A:B:S of the sheet, tile size, colouring, then words:
    # inst.param=value (--set), camera:FILE (render --camera), input:NAME=fetch:SCRIPT (--input
    # NAME=the path SCRIPT prints; a script exiting 77, as fetch_dragon.sh offline, skips the line).
    grep -v '^#' cmake/gallery.list | while read -r name model frames size color words; do
      [[ -n "$name" ]] || continue
      out="$here/build/gallery/$name"
      rm -rf "$out"
      run_args=() render_args=() skipped=""
      for w in $words; do
        case "$w" in
          camera:*) render_args+=(--camera "${w#camera:}") ;;
          input:*=fetch:*)
            spec=${w#input:}
            if path=$(sh "${spec#*=fetch:}"); then run_args+=(--input "${spec%%=*}=$path")
            else skipped="$spec"; fi ;;
          *) run_args+=(--set "$w") ;;
        esac
      done
      if [[ -n "$skipped" ]]; then
        echo "MorphoMap: docs/gallery/$name.png not redone: could not fetch $skipped" >&2
        continue
      fi
      build/bin/morphomap run "$model" --out "$out" --quiet "${run_args[@]}"
      build/bin/morphomap render "$out" -o "docs/gallery/$name.png" --sheet --frames "$frames" \
        --size "$size" --color-by "$color" --quiet "${render_args[@]}"
      echo "MorphoMap: docs/gallery/$name.png"
    done
    # the paper's Figure 13 as one sweep (examples/plate_cracks/README.md): a row per threshold
    out="$here/build/gallery/plate_cracks_sweep"
    rm -rf "$out"
    build/bin/morphomap sweep examples/plate_cracks/model.json --vary sense.threshold=1.02,1.06,1.4 \
      --sheet-frames 0:35:7 --sheet-size 200x130 --sheet-camera examples/plate_cracks/camera.json \
      --out "$out" >/dev/null
    cp "$out/sheet.png" docs/gallery/plate_cracks_sweep.png
    echo "MorphoMap: docs/gallery/plate_cracks_sweep.png"
    ;;
  *)
    echo "usage: bash cmake/dev.sh example|test|gallery|fuzz [SECONDS]" >&2
    exit 2
    ;;
esac
