# morphomap_target_warnings(TARGET): the project's warning set, errors when MORPHOMAP_WERROR is ON.
# Installed with the package so out-of-tree packs can opt into the same discipline.
function(morphomap_target_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
    -Wold-style-cast -Wcast-align -Woverloaded-virtual -Wnull-dereference -Wimplicit-fallthrough)
  if(MORPHOMAP_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
