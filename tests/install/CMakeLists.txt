# Install the library into a temporary prefix and build a consumer project against it, with this build's compiler
# and flags (a sanitizer build's library needs the sanitizer runtime in the consumer too).
add_test(NAME install.consumer_builds
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/work
          -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer "-DCXX=${CMAKE_CXX_COMPILER}" "-DCXX_FLAGS=${CMAKE_CXX_FLAGS}"
          "-DLINK_FLAGS=${CMAKE_EXE_LINKER_FLAGS}" -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer_test.cmake)
set_tests_properties(install.consumer_builds PROPERTIES LABELS quick TIMEOUT 600)
