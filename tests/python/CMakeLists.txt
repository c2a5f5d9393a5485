# `import morphomap` (docs/python.md), run by the Python the module is built for, with the
# PYTHONPATH docs/python.md documents.
set(morphomap_python_env
  "PYTHONPATH=${MORPHOMAP_PYTHON_OUTPUT_DIR}"
  "MORPHOMAP_PLUGIN_PATH="
  "MORPHOMAP_TEST_FABRIC=${PROJECT_SOURCE_DIR}/examples/fabric_tearing/model.json"
  "MORPHOMAP_TEST_TEST_PACKS=${PROJECT_BINARY_DIR}/tests/integration/test_packs"
  "MORPHOMAP_TEST_CLI=$<TARGET_FILE:morphomap>")
add_test(NAME python_module
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_module.py)
set_tests_properties(python_module PROPERTIES ENVIRONMENT "${morphomap_python_env}" LABELS python)

# The module in Debian's Blender (it embeds Debian's Python 3.11): skipped where blender is absent.
add_test(NAME python_in_blender
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_in_blender.py)
set_tests_properties(python_in_blender PROPERTIES
  ENVIRONMENT "${morphomap_python_env};MORPHOMAP_PYTHON_DIR=${MORPHOMAP_PYTHON_OUTPUT_DIR};MORPHOMAP_BLENDER_ADDON=${PROJECT_SOURCE_DIR}/host/python/blender/morphomap_tear.py"
  LABELS python SKIP_RETURN_CODE 77)

# Components written in Python (the python pack): the twin of core.PairDistance gives the fabric
# example's bytes; broken components fail with located messages.
if(TARGET morphomap_pack_python)
  add_test(NAME python_components
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_components.py)
  set_tests_properties(python_components PROPERTIES ENVIRONMENT "${morphomap_python_env}"
    LABELS python TIMEOUT 300)
endif()
