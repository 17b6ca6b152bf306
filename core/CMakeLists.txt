# libswell-core: the particle store, plugin registry, scene language, the
# simulation and what runs it; the swell executable is a thin command line over
# it. docs/architecture.md walks through the rooms.
add_library(swell_core SHARED
  # The rooms from the bottom up: a room includes only rooms above it in this
  # list (tests/layering_check.py keeps it so).
  machine/memory_budget.cpp
  parallel/ranks.cpp
  parallel/coordinate_bisection.cpp
  parallel/halo_plan.cpp
  json/json_locator.cpp
  json/input_json.cpp
  json/scene_source.cpp
  sdk/interfaces.cpp
  sdk/parameters.cpp
  sdk/particle_store.cpp
  output/atomic_file.cpp
  output/series_file.cpp
  output/progress.cpp
  output/run_log.cpp
  output/vtk_writer.cpp
  geometry/lattice.cpp
  geometry/lattice_range.cpp
  geometry/tank.cpp
  neighbors/cell_list.cpp
  neighbors/neighbour_list.cpp
  fluid/kernel_table.cpp
  fluid/fluid_rates.cpp
  fluid/leapfrog.cpp
  fluid/equation_of_state_table.cpp
  plugin/closest_match.cpp
  plugin/plugin_registry.cpp
  plugin/plugin_fault.cpp
  plugin/finite_outputs.cpp
  rigid/body_geometry.cpp
  rigid/rigid_coupling.cpp
  rigid/step_change.cpp
  walls/wall_crossings.cpp
  walls/extrapolated_wall_pressure.cpp
  walls/wall_contact.cpp
  scene/plain_name.cpp
  scene/point_estimate.cpp
  scene/placement_check.cpp
  scene/scene_spec.cpp
  scene/scene_validator.cpp
  scene/scene_loader.cpp
  scene/scene_reference.cpp
  simulation/scene_settings.cpp
  simulation/checkpoint_file.cpp
  simulation/simulation.cpp
  simulation/time_loop.cpp
  simulation/simulation_checkpoint.cpp
  run/threads.cpp
  run/interruption.cpp
  run/run_folder.cpp
  run/probes.cpp
  run/body_series.cpp
  run/run_outputs.cpp
  run/run_summary.cpp
  run/runner.cpp
  run/bench.cpp
  sweep/sweep_spec.cpp
  sweep/sweep_runner.cpp
  sweep/member_processes.cpp
  sweep/slurm_script.cpp)
add_library(swell::core ALIAS swell_core)
set_target_properties(swell_core PROPERTIES
  OUTPUT_NAME swell-core
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}
  EXPORT_NAME core)
target_include_directories(swell_core
  PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/sdk/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_compile_features(swell_core PUBLIC cxx_std_20)
target_link_libraries(swell_core
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE spdlog::spdlog ${CMAKE_DL_LIBS})
if(OpenMP_CXX_FOUND)
  target_link_libraries(swell_core PRIVATE OpenMP::OpenMP_CXX)
endif()
if(MPI_CXX_FOUND)
  target_link_libraries(swell_core PRIVATE MPI::MPI_CXX)
  set_source_files_properties(parallel/ranks.cpp PROPERTIES COMPILE_DEFINITIONS SWELL_WITH_MPI=1)
else()
  set_source_files_properties(parallel/ranks.cpp PROPERTIES COMPILE_DEFINITIONS SWELL_WITH_MPI=0)
endif()
# No errno from sqrt and friends (nothing reads it): sqrt becomes one
# instruction the pair loops can vectorise, not a call guarded by a branch.
target_compile_options(swell_core PRIVATE -fno-math-errno)
if(SWELL_NATIVE)
  # The pair loops gain AVX/FMA and an inlined nearbyint (SSE2 has no rounding
  # instruction, so the minimum image was a libm call per pair). The binary
  # then runs only on CPUs like the one that built it. Only the hot-loop files:
  # Eigen's alignment of its 2- and 4-vectors follows the instruction set, and
  # the rest of the core shares such types with plugins built without it.
  set(hot_loop_flags -march=native)
  # GCC 12 tunes -march=native to emulate the pair loops' gathers with single
  # loads (slow gathers on some Intel parts); on the development machine the
  # gather instructions make the forces pass 20% faster (docs/performance.md).
  include(CheckCXXCompilerFlag)
  check_cxx_compiler_flag(-mtune-ctrl=use_gather SWELL_COMPILER_HAS_USE_GATHER)
  if(SWELL_COMPILER_HAS_USE_GATHER AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    list(APPEND hot_loop_flags -mtune-ctrl=use_gather)
  endif()
  set_source_files_properties(neighbors/cell_list.cpp neighbors/neighbour_list.cpp
    fluid/fluid_rates.cpp PROPERTIES COMPILE_OPTIONS "${hot_loop_flags};${SWELL_HOT_LOOP_FLAGS}")
endif()

add_executable(swell cli/main.cpp cli/command_line.cpp)
target_include_directories(swell PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(swell PRIVATE swell_core)

install(TARGETS swell_core EXPORT swellTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS swell RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# Regenerates docs/scene-language.md from the declared parameters.
add_custom_target(scene_language_doc
  COMMAND ${CMAKE_COMMAND} -E env SWELL_PLUGIN_PATH= $<TARGET_FILE:swell> docs > ${PROJECT_SOURCE_DIR}/docs/scene-language.md
  DEPENDS swell kernels eos boundaries
  COMMENT "Writing docs/scene-language.md")

# Regenerates docs/commands.md from the command line's table.
add_custom_target(commands_doc
  COMMAND $<TARGET_FILE:swell> docs commands > ${PROJECT_SOURCE_DIR}/docs/commands.md
  DEPENDS swell
  COMMENT "Writing docs/commands.md")
