# A second build of the core, scenario, output and study libraries with the test-only parts of
# tests/parts/test_parts.hpp appended to the three registries (TRACKLINE_TEST_PARTS), and the
# test that runs each of them end to end (docs/architecture.md, "Adding a part"). Built at
# -O1: these libraries run one short scenario, and the registry's instantiations (every
# vessel x path x controller) compile faster unoptimised.
set(parts_dir ${CMAKE_CURRENT_SOURCE_DIR}/parts)
set(parts_definition TRACKLINE_TEST_PARTS="${parts_dir}/test_parts.hpp")
set(parts_options -O1 -ffp-contract=off -fno-fast-math)
list(TRANSFORM TRACKLINE_CORE_SOURCES PREPEND ${PROJECT_SOURCE_DIR}/ REGEX "^src/")
add_library(trackline_with_test_parts STATIC ${TRACKLINE_CORE_SOURCES} ${TRACKLINE_GEO_SOURCES} ${TRACKLINE_SCENARIO_SOURCES}
            ${TRACKLINE_OUTPUT_SOURCES} ${TRACKLINE_STUDY_SOURCES} ${parts_dir}/test_parts.cpp)
add_dependencies(trackline_with_test_parts trackline_revision)
trackline_lane_math_flags()
trackline_unity_build(trackline_with_test_parts)
target_compile_definitions(trackline_with_test_parts PUBLIC ${parts_definition}
                           PRIVATE TRACKLINE_MATIO_SONAME="${TRACKLINE_MATIO_SONAME}")
target_compile_options(trackline_with_test_parts PUBLIC ${parts_options})
target_compile_features(trackline_with_test_parts PUBLIC cxx_std_20)
target_include_directories(trackline_with_test_parts PUBLIC ${PROJECT_SOURCE_DIR}/include ${TRACKLINE_GENERATED_INCLUDE} ${TRACKLINE_SLEEF_INCLUDE_DIR}
                           ${parts_dir} PRIVATE ${PROJECT_SOURCE_DIR}/src/sim ${MATIO_INCLUDE_DIRS} ${NLOPT_INCLUDE_DIRS}
                           ${GEOGRAPHICLIB_INCLUDE_DIRS} ${TRACKLINE_PUGIXML_INCLUDE})
# nlopt: the study sources' tune.cpp (CMakeLists.txt, trackline_study); GeographicLib and pugixml:
# the geo sources and the scenario reader's route files (CMakeLists.txt, trackline_geo).
target_link_libraries(trackline_with_test_parts PUBLIC yaml-cpp nlohmann_json::nlohmann_json ${TRACKLINE_SLEEF_LIBRARY}
                      PRIVATE trackline_warnings OpenSSL::Crypto ${CMAKE_DL_LIBS} Eigen3::Eigen nlopt GeographicLib
                      pugixml)
add_executable(trackline_parts_tests ${parts_dir}/test_added_parts.cpp)
target_link_libraries(trackline_parts_tests PRIVATE trackline_with_test_parts GTest::gtest GTest::gtest_main
                      trackline_warnings)
gtest_discover_tests(trackline_parts_tests DISCOVERY_TIMEOUT 60
                     PROPERTIES ENVIRONMENT ${TRACKLINE_TEST_ENVIRONMENT} LABELS "unit;parts")
