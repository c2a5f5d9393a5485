# morphomap_target_warnings(TARGET): the project's warning set, errors when MORPHOMAP_WERROR is ON.
# Installed with the package so out-of-tree packs can opt into the same discipline.
function(morphomap_target_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
    -Wold-style-cast -Wcast-align -Woverloaded-virtual -Wnull-dereference -Wimplicit-fallthrough)
  # GCC 12 reports -Wrestrict for ordinary std::string concatenation at -O2 (GCC bug 105329).
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    target_compile_options(${target} PRIVATE -Wno-restrict)
  endif()
  if(MORPHOMAP_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
