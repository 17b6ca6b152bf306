# Google Benchmark micro-benchmarks of the pieces the pair loops are made of:
# the kernel evaluated three ways, the neighbour search, and the forces and
# continuity passes against a prototype that evaluates each pair once. Run
#   build/bin/swell_microbench
# (see docs/performance.md). Whole-scene speed is `swell bench`.
add_executable(swell_microbench kernel_evaluation.cpp neighbour_search.cpp pair_evaluation.cpp)
target_include_directories(swell_microbench PRIVATE ${PROJECT_SOURCE_DIR}/core
                                                    ${PROJECT_SOURCE_DIR}/plugins/kernels)
target_link_libraries(swell_microbench PRIVATE swell_core benchmark::benchmark_main)
if(OpenMP_CXX_FOUND)
  target_link_libraries(swell_microbench PRIVATE OpenMP::OpenMP_CXX)
endif()
target_compile_options(swell_microbench PRIVATE -fno-math-errno)
if(SWELL_NATIVE)
  # The core's hot-loop flags (core/CMakeLists.txt), so that the prototype
  # pass in pair_evaluation.cpp is compiled as the core's pass is.
  target_compile_options(swell_microbench PRIVATE -march=native)
  if(SWELL_COMPILER_HAS_USE_GATHER AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(swell_microbench PRIVATE -mtune-ctrl=use_gather)
  endif()
endif()
target_compile_definitions(swell_microbench PRIVATE
  SWELL_PLUGIN_DIR="${SWELL_PLUGIN_OUTPUT_DIRECTORY}")
add_dependencies(swell_microbench kernels)
