# The rigid integrators (plugins/rigid), loaded through the plugin registry.
add_executable(rigid_tests
  omelyan_leapfrog_test.cpp
  quaternion_rk4_test.cpp
  shared_motion_test.cpp
  step_change_test.cpp
  plugin_test.cpp)
target_include_directories(rigid_tests PRIVATE ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(rigid_tests PRIVATE swell_core GTest::gtest_main)
target_compile_definitions(rigid_tests PRIVATE SWELL_TEST_PLUGIN_DIR="${SWELL_PLUGIN_OUTPUT_DIRECTORY}")
add_dependencies(rigid_tests rigid)
gtest_discover_tests(rigid_tests TEST_PREFIX rigid. PROPERTIES ENVIRONMENT "SWELL_PLUGIN_PATH=")
