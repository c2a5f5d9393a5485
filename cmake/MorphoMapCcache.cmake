# Use ccache when it is installed; it changes nothing but the time of a rebuild.
find_program(MORPHOMAP_CCACHE ccache)
if(MORPHOMAP_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${MORPHOMAP_CCACHE}")
  message(STATUS "MorphoMap: compiling through ${MORPHOMAP_CCACHE}")
endif()
