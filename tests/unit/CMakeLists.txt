add_executable(unit_tests
  particle_store_test.cpp)
target_include_directories(unit_tests PRIVATE ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(unit_tests PRIVATE swell_core GTest::gtest_main)
gtest_discover_tests(unit_tests)
