# Physics against exact answers and published data (label: validation).
add_executable(validation_tests validation_test.cpp)
target_include_directories(validation_tests PRIVATE ${PROJECT_SOURCE_DIR}/core)
target_compile_definitions(validation_tests PRIVATE SWELL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(validation_tests PRIVATE swell_core GTest::gtest_main)
add_dependencies(validation_tests kernels eos boundaries)
gtest_discover_tests(validation_tests TEST_PREFIX validation. PROPERTIES LABELS validation
  ENVIRONMENT "SWELL_PLUGIN_PATH=" DISCOVERY_TIMEOUT 60)
