# Probes a user of a validation case expects: a water-height gauge that moves
# smoothly with the surface, pressure sensors on faces that see only their
# side's fluid, and a refusal of either where it cannot measure.
add_executable(probe_tests probes_test.cpp)
target_include_directories(probe_tests PRIVATE ${PROJECT_SOURCE_DIR}/core ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(probe_tests PRIVATE SWELL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(probe_tests PRIVATE swell_core GTest::gtest_main)
add_dependencies(probe_tests kernels eos)
gtest_discover_tests(probe_tests TEST_PREFIX probes. PROPERTIES ENVIRONMENT OMP_NUM_THREADS=1
                     DISCOVERY_TIMEOUT 60)
