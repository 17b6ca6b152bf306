find_package(GTest REQUIRED)  # found already by the top-level CMakeLists.txt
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
add_subdirectory(probes)

# The linearised surfer model (tools/linearised_surfer.py): mu = mu_actual must
# give the poles -3, -4, -5 the gains were designed for. Debian's python3 has numpy.
add_test(NAME tools.linearised_surfer_eigenvalues
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/linearised_surfer.py --check)
# The plant identification (tools/identify_surfer.py): known constants of eq. (2)
# come back within 1% from noisy series made with them.
add_test(NAME tools.identify_surfer_recovers_known_plant
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/tools/identify_surfer_test.py
          ${CMAKE_CURRENT_BINARY_DIR}/tools/identify_surfer)
set_tests_properties(tools.identify_surfer_recovers_known_plant PROPERTIES
  PASS_REGULAR_EXPRESSION "identify_surfer: ok")
# The steady-wave test (tools/steady_wave.py): made-up run folders, steady and not.
add_test(NAME tools.steady_wave_judges_made_up_runs
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/tools/steady_wave_test.py
          ${CMAKE_CURRENT_BINARY_DIR}/tools/steady_wave)
set_tests_properties(tools.steady_wave_judges_made_up_runs PROPERTIES
  PASS_REGULAR_EXPRESSION "steady_wave: ok")
# The side-by-side script with DualSPHysics, against stand-ins for DualSPHysics,
# GenCase and swell whose numbers are known (no DualSPHysics build in CI).
add_test(NAME tools.dualsphysics_side_by_side_reports_known_ratios
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/tools/dualsphysics_side_by_side_test.py
          ${CMAKE_CURRENT_BINARY_DIR}/tools/dualsphysics_side_by_side)
set_tests_properties(tools.dualsphysics_side_by_side_reports_known_ratios PROPERTIES
  PASS_REGULAR_EXPRESSION "dualsphysics_side_by_side: ok")
# docs/results/members.csv's builder (tools/results_members.py) against made-up
# sweep folders with known figures; the pages tools/table1.py and
# tools/controllers.py make from its CSV are those they make from the folders.
add_test(NAME tools.results_members_builds_the_csv
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/tools/results_members_test.py
          ${CMAKE_CURRENT_BINARY_DIR}/tools/results_members)
set_tests_properties(tools.results_members_builds_the_csv PROPERTIES
  PASS_REGULAR_EXPRESSION "results_members: ok")
# SPHERIC Test 2's tool (tools/spheric_test2.py): its scenes are current, and
# its errors, peaks and arrivals come back from made-up runs whose are known.
add_test(NAME tools.spheric_test2_measures_known_runs
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/tools/spheric_test2_test.py
          ${CMAKE_CURRENT_BINARY_DIR}/tools/spheric_test2)
set_tests_properties(tools.spheric_test2_measures_known_runs PROPERTIES
  PASS_REGULAR_EXPRESSION "spheric_test2: ok")
# The wave flume's tool (tools/wave_tank.py): its scenes are current, and
# linear theory's own wave comes back with its height, period and speed.
add_test(NAME tools.wave_tank_measures_known_waves
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/tools/wave_tank_test.py
          ${CMAKE_CURRENT_BINARY_DIR}/tools/wave_tank)
set_tests_properties(tools.wave_tank_measures_known_waves PROPERTIES
  PASS_REGULAR_EXPRESSION "wave_tank: ok")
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

# The core's rooms include only rooms below them (tests/layering_check.py).
add_test(NAME design.includes_run_down_the_layers
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/layering_check.py ${PROJECT_SOURCE_DIR})

# Every shipped scene validates, and the guide's whole-scene blocks are the
# files as shipped (tests/shipped_scenes_check.py).
add_test(NAME docs.shipped_scenes_are_valid_and_shown_as_shipped
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/shipped_scenes_check.py $<TARGET_FILE:swell> ${PROJECT_SOURCE_DIR})
set_tests_properties(docs.shipped_scenes_are_valid_and_shown_as_shipped PROPERTIES
  ENVIRONMENT "SWELL_PLUGIN_PATH=" PASS_REGULAR_EXPRESSION "shipped scenes: ok")
# Every relative link in the repository's Markdown resolves, inside it
# (tests/docs_links_check.py).
add_test(NAME docs.links_resolve
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/docs_links_check.py ${PROJECT_SOURCE_DIR})
set_tests_properties(docs.links_resolve PROPERTIES PASS_REGULAR_EXPRESSION "docs links: ok")
