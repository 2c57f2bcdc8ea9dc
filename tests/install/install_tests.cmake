# The installed CMake package and pkg-config files, consumed as a user would
# (check_install.cmake). Label `install`.
add_test(NAME install.consumer
         COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/install-work
                 -DCONSUMER=${CMAKE_CURRENT_SOURCE_DIR}/install/consumer -DCLI=$<TARGET_FILE:trackline_cli>
                 -DSCENARIO=${CMAKE_CURRENT_SOURCE_DIR}/cli/fixtures/short.yaml -DVERSION=${PROJECT_VERSION}
                 -DCXX=${CMAKE_CXX_COMPILER} "-DCXX_FLAGS=${CMAKE_CXX_FLAGS}"
                 "-DLINKER_FLAGS=${CMAKE_EXE_LINKER_FLAGS}" -DBUILD_TYPE=$<CONFIG>
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/install/check_install.cmake)
# RESOURCE_LOCK: python.install also runs `cmake --install` on the build tree (one install_manifest.txt).
set_tests_properties(install.consumer PROPERTIES LABELS install RESOURCE_LOCK trackline_build_install)
