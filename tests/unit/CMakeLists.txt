add_executable(unit_tests
  particle_store_test.cpp
  json_locator_test.cpp
  closest_match_test.cpp
  kernel_test.cpp
  cell_list_test.cpp
  lattice_test.cpp
  series_file_test.cpp
  run_folder_test.cpp
  sweep_spec_test.cpp
  plugin_fault_test.cpp
  fluid_rates_test.cpp
  decomposition_test.cpp)
target_include_directories(unit_tests PRIVATE ${PROJECT_SOURCE_DIR}/core ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(unit_tests PRIVATE swell_core GTest::gtest_main)
# kernel_test.cpp loads the real kernel and eos plugins from the build's plugin folder.
target_compile_definitions(unit_tests PRIVATE SWELL_TEST_PLUGIN_DIR="${SWELL_PLUGIN_OUTPUT_DIRECTORY}")
add_dependencies(unit_tests kernels eos)
gtest_discover_tests(unit_tests TEST_FILTER "-CellList.*:FluidRates.*")
# The neighbour list and the fluid's pair passes are OpenMP loops: checked (the
# list against brute force, the passes' two precisions against each other) on
# 2 threads, and under ThreadSanitizer in its build (label threaded).
gtest_discover_tests(unit_tests TEST_FILTER "CellList.*:FluidRates.*"
  PROPERTIES LABELS threaded ENVIRONMENT "${SWELL_THREADED_TEST_ENVIRONMENT}")

# Under mpirun, where the build has MPI: the halo exchanged over 1-4 ranks
# gives each rank its points' sums exactly as one process does, and
# migration hands every point that left its box to its new owner
# (docs/parallel.md). --oversubscribe: 4 ranks on this 2-core machine. In
# the sanitizer build LeakSanitizer is off for them: Open MPI keeps memory
# at exit in components it has already unloaded, so the reports cannot be
# told apart from ours; AddressSanitizer's other checks stay on.
if(MPI_CXX_FOUND AND MPIEXEC_EXECUTABLE)
  add_executable(mpi_tests halo_exchange_mpi_test.cpp)
  target_include_directories(mpi_tests PRIVATE ${PROJECT_SOURCE_DIR}/core)
  target_link_libraries(mpi_tests PRIVATE swell_core GTest::gtest)
  foreach(ranks 1 2 3 4)
    add_test(NAME mpi.halo_and_migration_on_${ranks}_ranks
      COMMAND ${MPIEXEC_EXECUTABLE} --oversubscribe ${MPIEXEC_NUMPROC_FLAG} ${ranks} $<TARGET_FILE:mpi_tests>)
    set_tests_properties(mpi.halo_and_migration_on_${ranks}_ranks PROPERTIES TIMEOUT 120
      ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;ASAN_OPTIONS=detect_leaks=0")
  endforeach()
endif()
