# The boundary plugins (inflow, free, wall_patch) and checkpoints.
add_executable(boundary_tests boundary_test.cpp checkpoint_test.cpp resume_test.cpp
  time_step_test.cpp bench_skins_test.cpp wavemaker_test.cpp)
target_include_directories(boundary_tests PRIVATE ${PROJECT_SOURCE_DIR}/core ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(boundary_tests PRIVATE SWELL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                  SWELL_TEST_PLUGIN_DIR="${SWELL_PLUGIN_OUTPUT_DIRECTORY}")
target_link_libraries(boundary_tests PRIVATE swell_core GTest::gtest_main)
if(OpenMP_CXX_FOUND)  # the determinism test sets the number of threads
  target_link_libraries(boundary_tests PRIVATE OpenMP::OpenMP_CXX)
endif()
add_dependencies(boundary_tests kernels eos boundaries rigid controllers)
gtest_discover_tests(boundary_tests TEST_PREFIX boundaries. TEST_FILTER "-Determinism.*"
  PROPERTIES ENVIRONMENT OMP_NUM_THREADS=1 DISCOVERY_TIMEOUT 60)
# The determinism test runs the whole loop on 2 threads: label threaded, which
# the ThreadSanitizer build runs (SWELL_TSAN, .ci/run).
gtest_discover_tests(boundary_tests TEST_PREFIX boundaries. TEST_FILTER "Determinism.*"
  PROPERTIES LABELS threaded ENVIRONMENT "${SWELL_THREADED_TEST_ENVIRONMENT}" DISCOVERY_TIMEOUT 60)
