# A sweep run through a real Slurm scheduler: `swell sweep --slurm`
# writes a job array, submit.sh submits it and the collect job on the one-node
# cluster of tools/slurm_one_node.sh (started by the test when it is not
# running), and every member must equal the plain `swell sweep`'s byte for
# byte, timings aside; a failing member must not stop the others. Without a
# cluster (Slurm not installed, the daemons do not start) the test says so and
# runs the generated scripts itself. Label `slurm`: ctest -L slurm.
add_test(NAME sweeps.slurm
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm_sweep_test.sh $<TARGET_FILE:swell>
          ${PROJECT_SOURCE_DIR}/tests/scenes/channel_body_2d.json
          ${PROJECT_SOURCE_DIR}/tools/slurm_one_node.sh
          ${CMAKE_CURRENT_BINARY_DIR}/runs/slurm)
# One thread, as the other sweep tests: the members are tiny, and spinning
# OpenMP threads on a loaded 2-core machine only slow them down. The timeout
# covers three rounds of jobs (each a few seconds here, a minute or two under
# the sanitizers) and a cluster start on a loaded CI machine.
set_tests_properties(sweeps.slurm PROPERTIES LABELS slurm
  ENVIRONMENT "SWELL_PLUGIN_PATH=;OMP_NUM_THREADS=1" TIMEOUT 900)
