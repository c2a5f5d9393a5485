# MORPHOMAP_FUZZ=ON: the libFuzzer targets of tests/fuzz (docs/design/0024-fuzzing.md). Clang only
# (libFuzzer is clang's); every target of the build, packs included, gets the fuzzer's coverage
# instrumentation and AddressSanitizer + UndefinedBehaviorSanitizer, so the core pack a target
# loads shares their runtimes. Configured in a tree of its own (build-asan/, by cmake/dev.sh),
# where the tests are built too and run under the same sanitizers: the g++ build is untouched.
option(MORPHOMAP_FUZZ "Build the libFuzzer targets of tests/fuzz (clang; its own build tree)" OFF)
if(MORPHOMAP_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "MORPHOMAP_FUZZ needs clang (libFuzzer): configure with CXX=clang++-14")
  endif()
  if(MORPHOMAP_SANITIZE)
    message(FATAL_ERROR "MORPHOMAP_FUZZ brings its own sanitizers: leave MORPHOMAP_SANITIZE empty")
  endif()
  # Configured with CMAKE_BUILD_TYPE=Fuzz (no flags of its own, so no NDEBUG: assertions stay on):
  # enough optimisation to fuzz fast, line tables for the sanitizers' reports, and a build much
  # quicker than RelWithDebInfo's.
  set(_fuzz_flags -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_compile_options(-O1 -gline-tables-only -fsanitize=fuzzer-no-link ${_fuzz_flags})
  add_link_options(${_fuzz_flags})
  message(STATUS "MorphoMap: fuzz targets (libFuzzer, address, undefined)")
endif()
