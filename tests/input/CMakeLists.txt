# Careless and hostile input: JSON nested without bound, duplicate
# keys, scenes too large for memory, geometry outside the domain, names that
# become paths. Each refused as bad input with its place, never a crash.
add_executable(input_tests input_json_test.cpp point_estimate_test.cpp placement_check_test.cpp
                           plain_name_test.cpp)
target_include_directories(input_tests PRIVATE ${PROJECT_SOURCE_DIR}/core ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(input_tests PRIVATE SWELL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                               SWELL_TEST_PLUGIN_DIR="${SWELL_PLUGIN_OUTPUT_DIRECTORY}")
target_link_libraries(input_tests PRIVATE swell_core GTest::gtest_main)
add_dependencies(input_tests kernels eos boundaries rigid controllers)
gtest_discover_tests(input_tests TEST_PREFIX input.
  PROPERTIES ENVIRONMENT "SWELL_PLUGIN_PATH=;OMP_NUM_THREADS=1"
  DISCOVERY_TIMEOUT 60)
