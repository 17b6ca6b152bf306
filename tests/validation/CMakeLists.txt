# Physics against exact answers and published data (label: validation). One
# OpenMP thread each: ctest runs tests side by side, and spinning OpenMP
# threads on an oversubscribed machine slow everything down many times over.
add_executable(validation_tests validation_test.cpp rigid_coupling_test.cpp surfing_test.cpp)
target_include_directories(validation_tests PRIVATE ${PROJECT_SOURCE_DIR}/core ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(validation_tests PRIVATE SWELL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(validation_tests PRIVATE swell_core GTest::gtest_main)
add_dependencies(validation_tests kernels eos boundaries rigid controllers)
gtest_discover_tests(validation_tests TEST_PREFIX validation. PROPERTIES LABELS validation
  ENVIRONMENT OMP_NUM_THREADS=1 DISCOVERY_TIMEOUT 60)
# SPHERIC Test 2 at 0.04 m to t = 2 s against the experiment (about 2 min on
# 2 idle cores; the bounds and why: tests/validation/spheric_test2_coarse.py).
add_test(NAME validation.SphericTest2CoarseAgainstTheExperiment
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/spheric_test2_coarse.py $<TARGET_FILE:swell>
          ${CMAKE_CURRENT_BINARY_DIR}/spheric_test2)
set_tests_properties(validation.SphericTest2CoarseAgainstTheExperiment PROPERTIES
  LABELS validation ENVIRONMENT "SWELL_PLUGIN_PATH=;OMP_NUM_THREADS=2" TIMEOUT 1800
  PASS_REGULAR_EXPRESSION "spheric_test2 coarse: ok")
# The wave flume at 0.02 m against linear theory (about 2 min on 2 idle
# cores; the bounds and why: tests/validation/wave_tank_coarse.py).
add_test(NAME validation.WaveTankCoarseAgainstLinearTheory
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/wave_tank_coarse.py $<TARGET_FILE:swell>
          ${CMAKE_CURRENT_BINARY_DIR}/wave_tank)
set_tests_properties(validation.WaveTankCoarseAgainstLinearTheory PROPERTIES
  LABELS validation ENVIRONMENT "SWELL_PLUGIN_PATH=;OMP_NUM_THREADS=2" TIMEOUT 1800
  PASS_REGULAR_EXPRESSION "wave_tank coarse: ok")
