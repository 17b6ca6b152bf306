# Fuzz harnesses. Two ways to build each:
#  - always: fuzz_replay_NAME, the harness with a plain main() that replays the
#    corpus in corpus/NAME/ (ctest fuzz.replay_NAME), so that every input that
#    ever crashed a harness stays a regression test, under ASan too;
#  - with clang and -DSWELL_FUZZ=ON (tools/fuzz.sh does it): fuzz_NAME, the
#    libFuzzer binary that searches for new crashes.
set(swell_fuzz_harnesses scene_loader set_override checkpoint_reader sweep_parser)
foreach(name IN LISTS swell_fuzz_harnesses)
  add_executable(fuzz_replay_${name} fuzz_${name}.cpp replay_main.cpp)
  target_include_directories(fuzz_replay_${name} PRIVATE ${PROJECT_SOURCE_DIR}/core)
  target_link_libraries(fuzz_replay_${name} PRIVATE swell_core)
  add_test(NAME fuzz.replay_${name}
           COMMAND fuzz_replay_${name} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  set_tests_properties(fuzz.replay_${name} PROPERTIES
    ENVIRONMENT "SWELL_PLUGIN_PATH=${SWELL_PLUGIN_OUTPUT_DIRECTORY};OMP_NUM_THREADS=1")
  add_dependencies(fuzz_replay_${name} kernels eos boundaries controllers rigid)
  if(SWELL_FUZZ)
    add_executable(fuzz_${name} fuzz_${name}.cpp)
    target_include_directories(fuzz_${name} PRIVATE ${PROJECT_SOURCE_DIR}/core)
    target_link_libraries(fuzz_${name} PRIVATE swell_core)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  endif()
endforeach()
