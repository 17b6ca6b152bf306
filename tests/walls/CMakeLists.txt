# Walls that hold: leaks counted, extrapolated wall pressure, bodies against
# walls and the domain's faces, bodies across periodic seams.
add_executable(wall_tests walls_test.cpp)
target_include_directories(wall_tests PRIVATE ${PROJECT_SOURCE_DIR}/core ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(wall_tests PRIVATE SWELL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(wall_tests PRIVATE swell_core GTest::gtest_main)
add_dependencies(wall_tests kernels eos boundaries rigid controllers)
gtest_discover_tests(wall_tests TEST_PREFIX walls. PROPERTIES ENVIRONMENT OMP_NUM_THREADS=1
                     DISCOVERY_TIMEOUT 60)
