# Runs `npm ci` in SRC when SRC/node_modules is missing or older than SRC/package-lock.json,
# then touches STAMP. Called by the studio's build (CMakeLists.txt).
set(lock "${SRC}/package-lock.json")
set(marker "${SRC}/node_modules/.package-lock.json")
if(NOT EXISTS "${marker}" OR ("${lock}" IS_NEWER_THAN "${marker}" AND NOT "${marker}" IS_NEWER_THAN "${lock}"))
  execute_process(COMMAND "${NPM}" ci --no-audit --no-fund --prefer-offline
    WORKING_DIRECTORY "${SRC}" RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "studio: npm ci failed (${rc})")
  endif()
endif()
file(TOUCH "${STAMP}")
