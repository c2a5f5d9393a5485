# The studio's front end (docs/design/0016-studio.md): TypeScript bundled by esbuild into
# share/morphomap/studio/ of the build tree (the server finds it beside the executable) and
# installed there. Needs node and npm; without them the build goes on and the server says the
# front end is missing.
find_program(MORPHOMAP_NODE node)
find_program(MORPHOMAP_NPM npm)
find_program(MORPHOMAP_NPX npx)
if(NOT MORPHOMAP_NODE OR NOT MORPHOMAP_NPM OR NOT MORPHOMAP_NPX)
  if(DEFINED ENV{CI})  # CI must build and test the studio, never pass without it
    message(FATAL_ERROR "studio front end: node/npm not found under CI; cmake/setup-debian.sh installs them")
  endif()
  message(STATUS "studio front end: node/npm not found, not built (morphomap studio will say it is missing)")
  return()
endif()

set(studio_src "${CMAKE_CURRENT_SOURCE_DIR}")
set(studio_out "${PROJECT_BINARY_DIR}/share/morphomap/studio")
set(studio_stamp_dir "${CMAKE_CURRENT_BINARY_DIR}")
file(GLOB_RECURSE studio_sources CONFIGURE_DEPENDS
  "${studio_src}/src/*.ts" "${studio_src}/src/*.tsx" "${studio_src}/src/*.css")

# npm ci only when node_modules is missing or older than the lockfile.
add_custom_command(
  OUTPUT "${studio_stamp_dir}/npm-ci.stamp"
  COMMAND ${CMAKE_COMMAND} -DNPM=${MORPHOMAP_NPM} -DSRC=${studio_src}
          -DSTAMP=${studio_stamp_dir}/npm-ci.stamp -P "${studio_src}/npm_ci.cmake"
  DEPENDS "${studio_src}/package-lock.json" "${studio_src}/package.json" "${studio_src}/npm_ci.cmake"
  COMMENT "studio: npm ci (only when node_modules is missing or older than package-lock.json)"
  VERBATIM)

add_custom_command(
  OUTPUT "${studio_out}/index.html" "${studio_out}/assets/studio.js" "${studio_out}/assets/lod_worker.js" "${studio_out}/assets/socket_worker.js"
  COMMAND "${MORPHOMAP_NPX}" --no-install tsc --noEmit -p tsconfig.json
  COMMAND "${MORPHOMAP_NODE}" build.mjs "${studio_out}"
  WORKING_DIRECTORY "${studio_src}"
  DEPENDS "${studio_stamp_dir}/npm-ci.stamp" ${studio_sources} "${studio_src}/index.html"
          "${studio_src}/build.mjs" "${studio_src}/tsconfig.json"
          "${PROJECT_SOURCE_DIR}/component_specs/spec.schema.json"
  COMMENT "studio: type check (tsc, strict) and bundle (esbuild)"
  VERBATIM)
add_custom_target(morphomap_studio_assets ALL
  DEPENDS "${studio_out}/index.html" "${studio_out}/assets/studio.js" "${studio_out}/assets/lod_worker.js" "${studio_out}/assets/socket_worker.js")

install(DIRECTORY "${studio_out}/" DESTINATION "${CMAKE_INSTALL_DATADIR}/morphomap/studio")
