# Use ccache when it is installed; it changes nothing but the time of a rebuild. Paths under the
# source tree are hashed relative to it (CCACHE_BASEDIR, CCACHE_NOHASHDIR), so a fresh clone in
# another folder (CI's) reuses what an earlier build compiled.
find_program(MORPHOMAP_CCACHE ccache)
if(MORPHOMAP_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER
      "${CMAKE_COMMAND};-E;env;CCACHE_BASEDIR=${PROJECT_SOURCE_DIR};CCACHE_NOHASHDIR=1;${MORPHOMAP_CCACHE}")
  message(STATUS "MorphoMap: compiling through ${MORPHOMAP_CCACHE}")
endif()
