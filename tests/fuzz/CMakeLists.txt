# tests/fuzz (docs/design/0024-fuzzing.md): one libFuzzer target per reader, built with clang under
# AddressSanitizer + UndefinedBehaviorSanitizer when MORPHOMAP_FUZZ is ON (the sanitized tree,
# build-asan/: bash cmake/dev.sh fuzz), and in every build with tests a test that feeds the kept
# corpus and every regression input to the same target functions.

# name -> the source that registers it
set(morphomap_fuzz_targets
  pc2 mdd csv mesh_obj mesh_off mesh_ply mesh_stl spec_xml spec_json gmap model checkpoint studio)
set(fuzz_source_pc2 targets/point_cache_targets.cpp)
set(fuzz_source_mdd targets/point_cache_targets.cpp)
set(fuzz_source_csv targets/point_cache_targets.cpp)
foreach(format obj off ply stl)
  set(fuzz_source_mesh_${format} targets/mesh_targets.cpp)
endforeach()
set(fuzz_source_spec_xml targets/spec_targets.cpp)
set(fuzz_source_spec_json targets/spec_targets.cpp)
set(fuzz_source_gmap targets/gmap_target.cpp)
set(fuzz_source_model targets/model_target.cpp)
set(fuzz_source_checkpoint targets/checkpoint_target.cpp)
set(fuzz_source_studio targets/studio_target.cpp)

add_library(morphomap_fuzz_support STATIC fuzz_target.cpp host_fixture.cpp)
target_include_directories(morphomap_fuzz_support PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(morphomap_fuzz_support PUBLIC morphomap_studio_session morphomap_codegen_lib)
target_compile_definitions(morphomap_fuzz_support PRIVATE
  MORPHOMAP_FUZZ_PACK_DIR="${MORPHOMAP_PACK_OUTPUT_DIR}"
  MORPHOMAP_FUZZ_SMALL_MODEL="${CMAKE_CURRENT_SOURCE_DIR}/small_model.json"
  MORPHOMAP_FUZZ_MODEL_INPUTS="${CMAKE_CURRENT_SOURCE_DIR}/model_inputs")
morphomap_target_warnings(morphomap_fuzz_support)
add_dependencies(morphomap_fuzz_support morphomap_pack_core morphomap_pack_physics)

if(MORPHOMAP_FUZZ)
  add_custom_target(morphomap_fuzzers)
  foreach(name IN LISTS morphomap_fuzz_targets)
    add_executable(fuzz_${name} fuzz_main.cpp ${fuzz_source_${name}})
    target_compile_definitions(fuzz_${name} PRIVATE MORPHOMAP_FUZZ_TARGET_NAME="${name}")
    target_link_libraries(fuzz_${name} PRIVATE morphomap_fuzz_support)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    set_target_properties(fuzz_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/fuzz")
    morphomap_target_warnings(fuzz_${name})
    add_dependencies(morphomap_fuzzers fuzz_${name})
  endforeach()
endif()
if(MORPHOMAP_BUILD_TESTS)
  list(TRANSFORM morphomap_fuzz_targets PREPEND "fuzz_source_" OUTPUT_VARIABLE source_vars)
  set(target_sources "")
  foreach(v IN LISTS source_vars)
    list(APPEND target_sources ${${v}})
  endforeach()
  list(REMOVE_DUPLICATES target_sources)
  string(JOIN "," target_names ${morphomap_fuzz_targets})
  morphomap_add_test(fuzz_regression_tests SOURCES regression_test.cpp ${target_sources}
    LINK morphomap_fuzz_support LABELS sanitized)
  target_compile_definitions(fuzz_regression_tests PRIVATE
    MORPHOMAP_FUZZ_DIR="${CMAKE_CURRENT_SOURCE_DIR}" MORPHOMAP_FUZZ_TARGET_NAMES="${target_names}")
endif()

# The seeds only the library can make (G-maps, a checkpoint): built and run by hand, see its top.
if(NOT MORPHOMAP_FUZZ)
  add_executable(fuzz_make_seeds EXCLUDE_FROM_ALL make_seeds.cpp)
  target_link_libraries(fuzz_make_seeds PRIVATE morphomap_fuzz_support)
  morphomap_target_warnings(fuzz_make_seeds)
endif()
