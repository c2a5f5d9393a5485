# MORPHOMAP_SANITIZE=address,undefined instruments every target of the build, packs included,
# so a pack and the host share one sanitizer runtime.
if(MORPHOMAP_SANITIZE)
  set(_flags -fsanitize=${MORPHOMAP_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_compile_options(${_flags})
  # GCC's flow analysis is blinded by the instrumentation: -Wmaybe-uninitialized fires on
  # OpenMesh's deliberately uninitialised vectors, in system headers. The Release build keeps both.
  # -Wstringop-overflow likewise misreads instrumented std::vector code (bounds of 2^64 - 2).
  add_compile_options(-Wno-maybe-uninitialized -Wno-stringop-overflow)
  add_link_options(${_flags})
  message(STATUS "MorphoMap: sanitizers ${MORPHOMAP_SANITIZE}")
endif()
