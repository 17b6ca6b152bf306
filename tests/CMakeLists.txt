find_package(GTest REQUIRED)
include(GoogleTest)
# The tests labelled `threaded` run the OpenMP loops on 2 threads; they are
# what the ThreadSanitizer build (SWELL_TSAN) runs: ctest -L threaded.
set(SWELL_THREADED_TEST_ENVIRONMENT "OMP_NUM_THREADS=2")
add_subdirectory(unit)
add_subdirectory(plugins/broken)
add_subdirectory(cli)
add_subdirectory(out_of_tree)
if(SWELL_VALIDATION_TESTS)
  add_subdirectory(validation)
endif()
add_subdirectory(controllers)
add_subdirectory(rigid)
add_subdirectory(boundaries)
add_subdirectory(walls)
add_subdirectory(input)
add_subdirectory(sweeps)

# The linearised surfer model (issue 5's tool): mu = mu_actual must give the
# poles -3, -4, -5 the gains were designed for. Debian's python3 has numpy.
add_test(NAME tools.linearised_surfer_eigenvalues
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/linearised_surfer.py --check)
# The plant identification of issue 17: known constants of eq. (2) come back
# within 1% from noisy series made with them.
add_test(NAME tools.identify_surfer_recovers_known_plant
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/tools/identify_surfer_test.py
          ${CMAKE_CURRENT_BINARY_DIR}/tools/identify_surfer)
set_tests_properties(tools.identify_surfer_recovers_known_plant PROPERTIES
  PASS_REGULAR_EXPRESSION "identify_surfer: ok")
# Issue 17's test of a steady wave: made-up run folders, steady and not.
add_test(NAME tools.steady_wave_judges_made_up_runs
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/tools/steady_wave_test.py
          ${CMAKE_CURRENT_BINARY_DIR}/tools/steady_wave)
set_tests_properties(tools.steady_wave_judges_made_up_runs PROPERTIES
  PASS_REGULAR_EXPRESSION "steady_wave: ok")
# Issue 19's side-by-side script, against stand-ins for DualSPHysics, GenCase
# and swell whose numbers are known (no DualSPHysics build in CI).
add_test(NAME tools.dualsphysics_side_by_side_reports_known_ratios
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/tools/dualsphysics_side_by_side_test.py
          ${CMAKE_CURRENT_BINARY_DIR}/tools/dualsphysics_side_by_side)
set_tests_properties(tools.dualsphysics_side_by_side_reports_known_ratios PROPERTIES
  PASS_REGULAR_EXPRESSION "dualsphysics_side_by_side: ok")
add_subdirectory(fuzz)

# What the tests labelled `threaded` need, so that the ThreadSanitizer step of
# .ci/run builds only that: cmake --build build-tsan --target threaded_tests.
set(swell_threaded_test_executables unit_tests boundary_tests)
add_custom_target(threaded_tests DEPENDS ${swell_threaded_test_executables})
if(SWELL_TSAN)
  # Archer, linked (libomp finds it without OMP_TOOL_LIBRARIES), and TSan's
  # options compiled in: the executables need no environment (ctest writes
  # only the first entry of a list-valued ENVIRONMENT of discovered tests).
  add_library(swell_tsan_runtime OBJECT support/tsan_runtime.cpp)
  foreach(target IN LISTS swell_threaded_test_executables)
    target_link_libraries(${target} PRIVATE swell_tsan_runtime ${SWELL_ARCHER_LIBRARY})
  endforeach()
endif()
