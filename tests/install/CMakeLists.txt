# Install the library into a temporary prefix and build a consumer project against it.
add_test(NAME install.consumer_builds
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/work
          -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer_test.cmake)
set_tests_properties(install.consumer_builds PROPERTIES LABELS quick TIMEOUT 600)
