# ctest driver: install MorphoMap into a scratch prefix, build this pack against it with
# find_package(MorphoMap) only, and run a model that uses it beside the built-in core pack.
# -DBUILD_DIR=<main build> -DSOURCE_DIR=<this folder> -DWORK_DIR=<scratch>
file(REMOVE_RECURSE "${WORK_DIR}")
function(run)
  execute_process(COMMAND ${ARGV} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGV}\n${out}\n${err}")
  endif()
  set(last_output "${out}" PARENT_SCOPE)
endfunction()
run(${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${WORK_DIR}/prefix")
run(${CMAKE_COMMAND} -S "${SOURCE_DIR}" -B "${WORK_DIR}/build" -DCMAKE_BUILD_TYPE=Release
    "-DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix" -DCMAKE_CXX_COMPILER_LAUNCHER=)
run(${CMAKE_COMMAND} --build "${WORK_DIR}/build")
run("${WORK_DIR}/prefix/bin/morphomap" --plugins "${WORK_DIR}/build" run "${SOURCE_DIR}/model.json"
    --out "${WORK_DIR}/out" --quiet)
file(READ "${WORK_DIR}/out/vertex_counts.txt" counts)
# a 4 x 4 grid has 25 vertices; each torn edge from the border splits one more (the last also its end)
if(NOT counts STREQUAL "0 26\n1 27\n2 28\n3 30\n")
  message(FATAL_ERROR "unexpected vertex counts from the third-party pack:\n${counts}")
endif()

# `cmake --install` of the pack, with no option, puts it where the installed host finds it
run(${CMAKE_COMMAND} --install "${WORK_DIR}/build")
file(GLOB installed "${WORK_DIR}/prefix/lib*/morphomap/packs/*thirdparty*")
if(NOT installed)
  message(FATAL_ERROR "cmake --install of the pack put nothing in the prefix's pack folder")
endif()
run("${WORK_DIR}/prefix/bin/morphomap" run "${SOURCE_DIR}/model.json" --out "${WORK_DIR}/out-installed" --quiet)
file(READ "${WORK_DIR}/out-installed/vertex_counts.txt" installed_counts)
if(NOT installed_counts STREQUAL counts)
  message(FATAL_ERROR "the installed pack, found without --plugins, counted otherwise:\n${installed_counts}")
endif()

# `morphomap new-component` writes a spec, a snippet and a CMakeLists that build and load as they are
run("${WORK_DIR}/prefix/bin/morphomap" new-component --pack scratch --family sensor --name Probe --root "${WORK_DIR}/scratch")
run(${CMAKE_COMMAND} -S "${WORK_DIR}/scratch" -B "${WORK_DIR}/scratch/build" -DCMAKE_BUILD_TYPE=Release
    "-DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix" -DCMAKE_CXX_COMPILER_LAUNCHER=)
run(${CMAKE_COMMAND} --build "${WORK_DIR}/scratch/build")
run("${WORK_DIR}/prefix/bin/morphomap" --plugins "${WORK_DIR}/scratch/build" describe scratch.Probe --json)
if(NOT last_output MATCHES "\"family\": \"sensor\"")
  message(FATAL_ERROR "the scaffolded component does not describe itself as a sensor:\n${last_output}")
endif()

# A malformed spec stops the build with its message printed once, prefixed once, even when the
# build runs its codegen steps two at a time.
set(spec "${WORK_DIR}/scratch/component_specs/scratch/Probe.xml")
file(READ "${spec}" text)
string(REPLACE "default=\"1\"" "default=\"one\"" text "${text}")
file(WRITE "${spec}" "${text}")
execute_process(COMMAND ${CMAKE_COMMAND} --build "${WORK_DIR}/scratch/build" --parallel 2
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
string(REGEX MATCHALL "Probe.xml:3: default=\"one\" is not a real" said "${out}${err}")
list(LENGTH said times)
if(rc EQUAL 0 OR NOT times EQUAL 1 OR "${out}${err}" MATCHES "morphomap-codegen: morphomap-codegen:")
  message(FATAL_ERROR "a malformed spec should fail the build with its message once (rc ${rc}, said ${times} times):\n${out}\n${err}")
endif()

# `morphomap pack new` + `morphomap pack build`: a pack folder (its path has a space: no shell
# between the host and CMake) built against the SDK the installed host came with.
set(morphomap "${WORK_DIR}/prefix/bin/morphomap")
set(pack_dir "${WORK_DIR}/built pack")
set(pack_lib "${pack_dir}/build/morphomap_pack_built.so")
function(run_failing expected_text)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  string(FIND "${out}${err}" "${expected_text}" at)
  if(rc EQUAL 0 OR at EQUAL -1)
    message(FATAL_ERROR "expected a failure saying '${expected_text}' (rc ${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  set(last_output "${out}" PARENT_SCOPE)
endfunction()
# the 1-based line and column of the first `text` in `file`
function(position_of file text)
  file(STRINGS "${file}" lines)
  set(n 0)
  foreach(line IN LISTS lines)
    math(EXPR n "${n} + 1")
    string(FIND "${line}" "${text}" col)
    if(NOT col EQUAL -1)
      math(EXPR col "${col} + 1")
      set(found_line ${n} PARENT_SCOPE)
      set(found_column ${col} PARENT_SCOPE)
      return()
    endif()
  endforeach()
  message(FATAL_ERROR "'${text}' is not in ${file}")
endfunction()

# `pack build` fails, says `expected_text`, and leaves no library (a good build wrote one before)
function(pack_build_fails_saying expected_text)
  run_failing("${expected_text}" "${morphomap}" pack build "${pack_dir}")
  if(EXISTS "${pack_lib}")
    message(FATAL_ERROR "a failed pack build left the old ${pack_lib}")
  endif()
endfunction()

function(pack_build_writes_library)
  run("${morphomap}" pack build "${pack_dir}")
  if(NOT EXISTS "${pack_lib}")
    message(FATAL_ERROR "pack build exited 0 but wrote no ${pack_lib}")
  endif()
endfunction()

run("${morphomap}" pack new "${pack_dir}" --pack built)
pack_build_writes_library()
run("${morphomap}" --plugins "${pack_dir}/build" describe built.Probe --json)
if(NOT last_output MATCHES "\"family\": \"sensor\"")
  message(FATAL_ERROR "the pack built by pack build does not describe built.Probe:\n${last_output}")
endif()
run_failing("CMakeLists.txt exists and builds the pack 'built', not 'other'; nothing was written"
            "${morphomap}" pack new "${pack_dir}" --pack other)
run("${morphomap}" pack new "${pack_dir}" --pack built --component Second)  # same pack: one more

# a C++ error in the snippet: said at its line and column, in text and in JSON; no library left
set(snippet "${pack_dir}/component_specs/built/Probe.cpp")
file(READ "${snippet}" good_snippet)
string(REPLACE "out.count = " "out.count = undeclared_in_probe + " text "${good_snippet}")
file(WRITE "${snippet}" "${text}")
position_of("${snippet}" "undeclared_in_probe")
pack_build_fails_saying("component_specs/built/Probe.cpp:${found_line}:${found_column}: error: 'undeclared_in_probe' was not declared")
run_failing("the build failed" "${morphomap}" pack build "${pack_dir}" --json)
string(JSON count LENGTH "${last_output}")
set(matched OFF)
math(EXPR last "${count} - 1")
foreach(i RANGE ${last})
  string(JSON file GET "${last_output}" ${i} file)
  string(JSON line GET "${last_output}" ${i} line)
  string(JSON column GET "${last_output}" ${i} column)
  string(JSON severity GET "${last_output}" ${i} severity)
  if(file STREQUAL "component_specs/built/Probe.cpp" AND line EQUAL found_line
     AND column EQUAL found_column AND severity STREQUAL "error")
    set(matched ON)
  endif()
endforeach()
if(NOT matched)
  message(FATAL_ERROR "pack build --json has no error at Probe.cpp:${found_line}:${found_column}:\n${last_output}")
endif()

# a malformed spec: codegen's message at the spec's line
file(WRITE "${snippet}" "${good_snippet}")
pack_build_writes_library()  # repaired: a library for the next failure to remove
set(spec "${pack_dir}/component_specs/built/Probe.xml")
file(READ "${spec}" text)
string(REPLACE "default=\"1\"" "default=\"one\"" text "${text}")
file(WRITE "${spec}" "${text}")
position_of("${spec}" "default=\"one\"")
pack_build_fails_saying("component_specs/built/Probe.xml:${found_line}: error: default=\"one\" is not a real")

# the host in MorphoMap's build tree has no SDK config to offer, and says so
run_failing("this morphomap runs from its build tree"
            ${CMAKE_COMMAND} -E env --unset=MORPHOMAP_DIR --unset=CMAKE_PREFIX_PATH
            "${BUILD_DIR}/bin/morphomap" pack build "${pack_dir}")
file(WRITE "${WORK_DIR}/not a pack/CMakeLists.txt" "project(other)\n")
run_failing("CMakeLists.txt exists and builds no pack, not 'built'; nothing was written"
            "${morphomap}" pack new "${WORK_DIR}/not a pack" --pack built)

message(STATUS "third-party pack built out of tree and ran beside core, installed where the host finds it; a scaffolded pack built and loaded; a malformed spec said once; pack new + pack build built it, and said a broken snippet and spec at their lines")
