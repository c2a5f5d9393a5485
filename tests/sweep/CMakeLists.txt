# `morphomap sweep` (issue 20): its parts, the local mode end to end through the binary, and the
# Slurm mode against a real one-node cluster the test starts itself (slurm_cluster.sh).
morphomap_add_test(sweep_tests SOURCES sweep_test.cpp sweep_parts_test.cpp
  LINK morphomap_sweep nlohmann_json::nlohmann_json)
add_dependencies(sweep_tests morphomap morphomap_pack_core morphomap_pack_physics morphomap_pack_testpack)
target_compile_definitions(sweep_tests PRIVATE
  MORPHOMAP_TEST_BINARY="$<TARGET_FILE:morphomap>"
  MORPHOMAP_TEST_TEST_PACK_DIR="${PROJECT_BINARY_DIR}/tests/integration/test_packs"
  MORPHOMAP_TEST_EXAMPLES="${PROJECT_SOURCE_DIR}/examples")

# slurmctld, slurmd and munged on ports and files of their own; one at a time (RESOURCE_LOCK)
add_test(NAME sweep_slurm
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_sweep_test.sh $<TARGET_FILE:morphomap>
          ${PROJECT_SOURCE_DIR}/examples/plate_cracks/model.json)
set_tests_properties(sweep_slurm PROPERTIES TIMEOUT 300 RESOURCE_LOCK slurm LABELS "slurm")
