# morphomap_add_component_pack(NAME [VERSION v] [SPECS spec...] [SOURCES src...] [LINK target...]
#                              [STAMP_ABI n])
#
# Builds the component pack NAME as the loadable module morphomap_pack_NAME.so: hidden visibility
# (only the pack's entry point is exported), linked to the SDK only.
#
# SPECS are component specs (Foo.xml or Foo.json) each beside its snippet (Foo.cpp).
# morphomap-codegen turns each spec into Foo.generated.hpp/.cpp in the build tree (the base class
# FooBase: typed parameters, inlets, outlets and the declared state) — regenerated whenever the spec
# or the generator changes, never edited — and writes the pack's registration. The snippet is an
# ordinary C++ file compiled as written (so it is in compile_commands.json): it includes
# Foo.generated.hpp, derives `class Foo final : public FooBase` and ends with MORPHOMAP_COMPONENT
# (docs/components/writing-a-component.md). The generated directory is on its include path.
# SOURCES are extra hand-written sources (helpers shared by several snippets, or a hand-written
# pack that defines MORPHOMAP_DEFINE_PACK itself when there are no SPECS).
#
# In-tree packs land in the build tree's pack directory beside the host; out-of-tree packs land in
# their own build tree (point the host at it with --plugins DIR or MORPHOMAP_PLUGIN_PATH).
#
# STAMP_ABI n (or -DMORPHOMAP_PACK_STAMP_ABI=n for every pack of a build) is for testing only: the
# pack says it was built for ABI n, so that a host refuses it (docs/components/abi.md).
set(MORPHOMAP_PACK_STAMP_ABI "" CACHE STRING
    "testing only: stamp the packs built here with this ABI version, so that hosts refuse them")
if(NOT TARGET morphomap_packs)
  add_custom_target(morphomap_packs)
endif()

function(morphomap_add_component_pack name)
  cmake_parse_arguments(PARSE_ARGV 1 ARG "" "VERSION;STAMP_ABI" "SPECS;SOURCES;LINK")
  if(NOT ARG_STAMP_ABI AND MORPHOMAP_PACK_STAMP_ABI)
    set(ARG_STAMP_ABI "${MORPHOMAP_PACK_STAMP_ABI}")
  endif()
  if(NOT name MATCHES "^[a-z][a-z0-9_]*$")
    message(FATAL_ERROR "morphomap_add_component_pack: pack name '${name}' must be lower case letters, digits and _")
  endif()
  if(NOT ARG_VERSION)
    set(ARG_VERSION 0.0.0)
  endif()
  set(target morphomap_pack_${name})
  set(gen_dir "${CMAKE_CURRENT_BINARY_DIR}/${target}_generated")
  set(codegen "$<TARGET_FILE:MorphoMap::codegen>")
  set(generated "")
  set(generated_headers "")
  set(abs_specs "")
  set(spec_dirs "")
  foreach(spec IN LISTS ARG_SPECS)
    get_filename_component(spec "${spec}" ABSOLUTE)
    get_filename_component(stem "${spec}" NAME_WE)
    get_filename_component(dir "${spec}" DIRECTORY)
    set(snippet "${dir}/${stem}.cpp")
    if(NOT EXISTS "${snippet}")
      message(FATAL_ERROR "morphomap_add_component_pack(${name}): the spec ${spec} has no snippet ${snippet} beside it")
    endif()
    # The base class FooBase comes from the spec alone: editing the snippet never regenerates it.
    add_custom_command(
      OUTPUT "${gen_dir}/${stem}.generated.hpp" "${gen_dir}/${stem}.generated.cpp"
      COMMAND "${codegen}" component "${spec}" --pack ${name} --out-dir "${gen_dir}"
      DEPENDS "${spec}" "${codegen}"
      COMMENT "morphomap-codegen: ${name}.${stem}"
      VERBATIM)
    # The snippet is compiled as written; the generator only checks its form first (an old-form
    # snippet is refused with file:line and how to convert it).
    add_custom_command(
      OUTPUT "${gen_dir}/${stem}.snippet-checked"
      COMMAND "${codegen}" snippet "${snippet}" --component ${stem} --stamp "${gen_dir}/${stem}.snippet-checked"
      DEPENDS "${snippet}" "${codegen}"
      COMMENT "morphomap-codegen: checking the snippet ${stem}.cpp"
      VERBATIM)
    set_source_files_properties("${snippet}" PROPERTIES OBJECT_DEPENDS "${gen_dir}/${stem}.snippet-checked"
      SKIP_UNITY_BUILD_INCLUSION ON)
    list(APPEND generated "${gen_dir}/${stem}.generated.cpp" "${snippet}")
    list(APPEND generated_headers "${gen_dir}/${stem}.generated.hpp")
    list(APPEND abs_specs "${spec}")
    list(APPEND spec_dirs "${dir}")  # a pack's own port types are declared in headers beside its specs
  endforeach()
  if(abs_specs)
    # After every spec's own step: a malformed spec is then reported once, by its step, instead of
    # also by this one reading it at the same time.
    add_custom_command(
      OUTPUT "${gen_dir}/pack.generated.cpp"
      COMMAND "${codegen}" pack --name ${name} --version ${ARG_VERSION} --out "${gen_dir}/pack.generated.cpp" ${abs_specs}
      DEPENDS ${abs_specs} ${generated_headers} "${codegen}"
      COMMENT "morphomap-codegen: pack ${name}"
      VERBATIM)
    list(APPEND generated "${gen_dir}/pack.generated.cpp")
  endif()

  add_library(${target} MODULE ${ARG_SOURCES} ${generated})
  if(ARG_SOURCES)
    set_source_files_properties(${ARG_SOURCES} PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
  endif()
  # The generated units (the bases' spec(), ports and process()) are small and all parse the same
  # SDK headers: they are compiled in batches; snippets and SOURCES are compiled one by one.
  set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 16)
  set_target_properties(${target} PROPERTIES
    PREFIX ""
    OUTPUT_NAME morphomap_pack_${name}
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON)
  if(DEFINED MORPHOMAP_PACK_OUTPUT_DIR)
    set_target_properties(${target} PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${MORPHOMAP_PACK_OUTPUT_DIR}")
  endif()
  list(REMOVE_DUPLICATES spec_dirs)
  target_include_directories(${target} PRIVATE "${gen_dir}" ${spec_dirs})
  target_compile_definitions(${target} PRIVATE MORPHOMAP_PACK_NAME="${name}")
  if(ARG_STAMP_ABI)
    if(NOT ARG_STAMP_ABI MATCHES "^[0-9]+$")
      message(FATAL_ERROR "morphomap_add_component_pack(${name}): STAMP_ABI '${ARG_STAMP_ABI}' is not a number")
    endif()
    target_compile_definitions(${target} PRIVATE MORPHOMAP_PACK_ABI_STAMP=${ARG_STAMP_ABI})
    message(STATUS "MorphoMap: pack ${name} stamped with ABI ${ARG_STAMP_ABI}, for testing: hosts of another ABI refuse it")
  endif()
  target_link_libraries(${target} PRIVATE MorphoMap::sdk ${ARG_LINK})
  if(COMMAND morphomap_target_warnings)
    morphomap_target_warnings(${target})
  endif()
  add_dependencies(morphomap_packs ${target})
  if(DEFINED MORPHOMAP_PACK_INSTALL_DIR)
    install(TARGETS ${target} LIBRARY DESTINATION "${MORPHOMAP_PACK_INSTALL_DIR}")
  endif()
endfunction()
