# Command-line behaviour: every broken input gets its own one-line message and
# exit code 2; a run that blows up exits 1 with the step, the point and the
# likely cause. Each case is one ctest test.
set(expect "${CMAKE_CURRENT_SOURCE_DIR}/expect_failure.sh")
set(scenes "${PROJECT_SOURCE_DIR}/tests/scenes")
set(valid "${scenes}/valid_small_2d.json")

# swell_cli_test(NAME CODE PATTERN [ENV var=value] -- swell arguments...)
function(swell_cli_test name code pattern)
  cmake_parse_arguments(PARSE_ARGV 3 ARG "" "ENV" "")
  set(args ${ARG_UNPARSED_ARGUMENTS})
  list(POP_FRONT args)  # the "--"
  add_test(NAME cli.${name} COMMAND ${expect} ${code} "${pattern}" -- $<TARGET_FILE:swell> ${args}
           WORKING_DIRECTORY "${scenes}")
  set(env "SWELL_PLUGIN_PATH=${ARG_ENV}")
  set_tests_properties(cli.${name} PROPERTIES ENVIRONMENT "${env}")
endfunction()

# Broken scenes: every tests/scenes/broken/NAME.json has NAME.expect, the
# extended regular expression its one-line error must match after "FILE:LINE:COL: ".
file(GLOB broken_scenes RELATIVE "${scenes}/broken" CONFIGURE_DEPENDS "${scenes}/broken/*.json")
foreach(file IN LISTS broken_scenes)
  string(REGEX REPLACE "\\.json$" "" name "${file}")
  if(NOT EXISTS "${scenes}/broken/${name}.expect")
    message(FATAL_ERROR "tests/scenes/broken/${file} has no ${name}.expect")
  endif()
  swell_cli_test(scene.${name} 2 "@${scenes}/broken/${name}.expect" -- validate broken/${file})
endforeach()

# The command line itself.
swell_cli_test(missing_scene_file 2 "cannot read scene no_such_scene.json: no such file" -- validate no_such_scene.json)
swell_cli_test(set_without_slash 2 "bad --set 'time/end=1': expected /json/pointer=value" -- validate ${valid} --set time/end=1)
swell_cli_test(set_index_past_end 2 "bad --set /fluid/blocks/5/min: the scene has nothing at /fluid/blocks/5"
               -- validate ${valid} --set /fluid/blocks/5/min=[0,0])
swell_cli_test(set_unknown_section 2 "--set /nothing/here: /nothing: unknown key 'nothing'; valid keys: .*checks"
               -- validate ${valid} --set /nothing/here=1)
# A section the file leaves out is made by --set; its values are validated like any other.
swell_cli_test(set_makes_a_section 2 "--set /checks/max_density_ratio: /checks/max_density_ratio: expected a number in \\[1, inf\\), found the string \"abc\""
               -- validate ${valid} --set /checks/max_density_ratio=abc)
swell_cli_test(set_wrong_type 2 "--set /time/end: /time/end: expected a number in \\(0, inf\\), found the string \"abc\""
               -- validate ${valid} --set /time/end=abc)
swell_cli_test(set_not_an_index 2 "'x' is not an index of the array at /fluid/blocks" -- validate ${valid} --set /fluid/blocks/x=1)
swell_cli_test(unknown_command 2 "unknown command 'frobnicate'" -- frobnicate)
swell_cli_test(unknown_option 2 "unknown option '--fast'" -- run ${valid} --fast)
swell_cli_test(no_command 2 "no command given" --)
swell_cli_test(unknown_plugin_topic 2 "no plugin type or category 'nonesuch'" -- plugins nonesuch)
swell_cli_test(plugin_topic_typo 2 "no plugin type or category 'tiat'; known: .*tait.*; did you mean 'tait'\\?" -- plugins tiat)

# The stability guard: refused before the run with --strict; a blow-up without it.
swell_cli_test(strict_refuses_large_step 2 "--set /time/step: /time/step: 0.005 s exceeds the stability limit .*refused because of --strict"
               -- run ${valid} --set /time/step=0.005 --set /time/end=0.1 --strict --quiet --out ${CMAKE_CURRENT_BINARY_DIR}/runs/strict)
swell_cli_test(blow_up_stops_with_cause 1 "run stopped at step [0-9]+, t = .* s: fluid point [0-9]+ at .*likely cause: the time step 0.003 s exceeds the stability limit"
               -- run ${valid} --set /time/step=0.003 --set /time/end=0.5 --quiet --out ${CMAKE_CURRENT_BINARY_DIR}/runs/blow_up)

# A body whose centre of mass leaves the domain across a face that does not
# wrap: exit 1, the body, the step, where it is.
swell_cli_test(body_leaves_domain 1 "^swell: run failed: step 361, t = 0.09025 s: body 'stone' left the domain: its centre of mass is at \\(0.5, 1.00[0-9]*, 0\\) m, above y = 1 "
               -- run body_thrown_out_2d.json --quiet --out ${CMAKE_CURRENT_BINARY_DIR}/runs/body_out)

# Broken plugins (tests/plugins/broken), one on the search path at a time.
set(broken "${SWELL_BROKEN_PLUGIN_ROOT}")
swell_cli_test(plugin.missing_entry_point 2 "missing_entry_point.so is not a swell plugin: it has no 'swell_plugin_entry' symbol"
               ENV "${broken}/missing_entry_point" -- validate ${valid} "--set=/fluid/eos={\"type\":\"no_entry\"}")
swell_cli_test(plugin.wrong_abi_version 2 "was built for plugin ABI 999, this core has ABI 3"
               ENV "${broken}/wrong_abi_version" -- validate ${valid} "--set=/fluid/eos={\"type\":\"old_abi\"}")
swell_cli_test(plugin.wrong_fingerprint 2 "was built with 'sdk=0.1;stdlib=libstdc\\+\\+-cxx11abi1;scalar=float' but this core has 'sdk=.*scalar=double"
               ENV "${broken}/wrong_fingerprint" -- validate ${valid} "--set=/fluid/eos={\"type\":\"other_build\"}")
swell_cli_test(plugin.duplicate_type 2 "duplicate kernel type 'cubic_spline': provided by .*duplicate_type.so and .*kernels.so"
               ENV "${broken}/duplicate_type" -- validate ${valid})
swell_cli_test(plugin.throwing_factory 2 "/fluid/eos: eos 'throwing' from /.*/throwing_factory/broken_throwing_factory\\.so refused its parameters: deliberate failure in the constructor"
               ENV "${broken}/throwing_factory" -- validate ${valid} "--set=/fluid/eos={\"type\":\"throwing\"}")
swell_cli_test(plugin.throwing_registration 2 "failed while registering its types \\(unknown exception\\)"
               ENV "${broken}/throwing_registration" -- validate ${valid} "--set=/fluid/eos={\"type\":\"never\"}")
swell_cli_test(plugin.registers_twice 2 "registers eos type 'twice' twice"
               ENV "${broken}/registers_twice" -- validate ${valid} "--set=/fluid/eos={\"type\":\"twice\"}")
swell_cli_test(plugin.manifest_mismatch 2 "does not match its manifest .*promised but not registered: eos promised; registered but not promised: eos other"
               ENV "${broken}/manifest_mismatch" -- validate ${valid} "--set=/fluid/eos={\"type\":\"promised\"}")
swell_cli_test(plugin.not_a_library 2 "cannot load plugin library .*not_a_library.so: .*"
               ENV "${broken}/not_a_library" -- validate ${valid} "--set=/fluid/eos={\"type\":\"text\"}")

# Plugins that fail during a run: each fault stops the run with the
# plugin's type, its place in the scene, its library and the phase, exit 1
# (a fault found at set-up is bad input, exit 2); never a crash.
set(channel "${scenes}/channel_body_2d.json")
set(controlled --set /bodies/0/hold_until=0 --quiet)
swell_cli_test(plugin.controller_throws_mid_run 1
  "^swell: run failed: controller 'throws_mid_run' \\(/bodies/0/controller\\) from /.*/broken_throwing_controller\\.so threw during 'controllers' at step 10, t = 0\\.005 s: deliberate failure in update\\(\\)$"
  ENV "${broken}/throwing_controller"
  -- run ${channel} ${controlled} "--set=/bodies/0/controller={\"type\":\"throws_mid_run\",\"at\":0.005}" --out ${CMAKE_CURRENT_BINARY_DIR}/runs/throws_mid_run)
swell_cli_test(plugin.controller_throws_on_save 1
  "^swell: run failed: controller 'throws_on_save' \\(/bodies/0/controller\\) from /.*/broken_throwing_controller\\.so threw during 'saving a checkpoint' at step 2, t = 0\\.001 s: deliberate failure in save_state\\(\\)$"
  ENV "${broken}/throwing_controller"
  -- run ${channel} ${controlled} "--set=/bodies/0/controller={\"type\":\"throws_on_save\"}" --set /time/end=0.001 --set /output/final_checkpoint=true --out ${CMAKE_CURRENT_BINARY_DIR}/runs/throws_on_save)
swell_cli_test(plugin.boundary_throws_non_std 1
  "^swell: run failed: boundary 'throws_non_std' \\(/boundaries/0\\) from /.*/broken_non_std_exception\\.so threw during 'boundaries \\(after integration\\)' at step 3, t = 0\\.0006[0-9]* s: an exception not derived from std::exception$"
  ENV "${broken}/non_std_exception"
  -- run ${valid} "--set=/boundaries=[{\"type\":\"throws_non_std\"}]" --quiet --out ${CMAKE_CURRENT_BINARY_DIR}/runs/throws_non_std)
swell_cli_test(plugin.controller_nan_forces 1
  "^swell: run failed: controller 'nan_forces' \\(/bodies/0/controller\\) from /.*/broken_nan_controller\\.so returned a non-finite value during 'controllers' at step 10, t = 0\\.005 s: force 0 of body 'board' is \\(0, nan, 0\\) N at the body point \\(0, 0, 0\\)$"
  ENV "${broken}/nan_controller"
  -- run ${channel} ${controlled} "--set=/bodies/0/controller={\"type\":\"nan_forces\",\"at\":0.005}" --out ${CMAKE_CURRENT_BINARY_DIR}/runs/nan_forces)
swell_cli_test(plugin.integrator_nan_state 1
  "^swell: run failed: rigid_integrator 'nan_state' \\(/bodies/0/integrator\\) from /.*/broken_nan_models\\.so returned a non-finite value during 'rigid integration' at step [0-9]+, t = [0-9.]+ s: a state of body 'board' that is not finite \\(position\\) from finite loads"
  ENV "${broken}/nan_models"
  -- run ${channel} ${controlled} "--set=/bodies/0/integrator={\"type\":\"nan_state\"}" --out ${CMAKE_CURRENT_BINARY_DIR}/runs/nan_state)
swell_cli_test(plugin.eos_nan_mid_run 1
  "^swell: run failed: eos 'nan_above_rest' \\(/fluid/eos\\) from /.*/broken_nan_models\\.so returned a non-finite value during 'fluid forces' at step [1-9][0-9]*, t = [0-9.]+ s: a pressure of nan Pa for the density 100[0-9.]+ kg/m\\^3 of (fluid|wall) point [0-9]+$"
  ENV "${broken}/nan_models"
  -- run ${valid} "--set=/fluid/eos={\"type\":\"nan_above_rest\"}" --quiet --out ${CMAKE_CURRENT_BINARY_DIR}/runs/nan_eos)
# Extrapolated walls invert the equation of state over the health check's
# density band at set-up: a NaN anywhere in it is found before the run.
swell_cli_test(plugin.eos_nan_found_by_extrapolated_walls 2
  "/fluid/eos: eos 'nan_above_rest' from /.*/broken_nan_models\\.so returned a non-finite value during 'sampling the equation of state': p\\(1001\\.0[0-9]+\\) = nan Pa"
  ENV "${broken}/nan_models"
  -- validate ${valid} "--set=/fluid/eos={\"type\":\"nan_above_rest\"}" "--set=/fluid/wall_density=\"extrapolated\"")
swell_cli_test(plugin.kernel_nan_at_setup 2
  "/fluid/kernel: kernel 'nan_kernel' from /.*/broken_nan_models\\.so returned a non-finite value during 'tabulating the kernel': a value or derivative that is not finite at q = 1\\.000488"
  ENV "${broken}/nan_models"
  -- validate ${valid} "--set=/fluid/kernel={\"type\":\"nan_kernel\"}")

# A plugin that writes past the end of a store column: no check of the core can
# see it, the sanitizer build must, and its report must point into the plugin's
# library (frame #0: symbolize=0 prints each frame's module and offset).
if(SWELL_SANITIZE)
  add_test(NAME cli.plugin.out_of_bounds_write_is_reported
    COMMAND $<TARGET_FILE:swell> run ${valid} "--set=/boundaries=[{\"type\":\"writes_past_end\"}]" --quiet
            --out ${CMAKE_CURRENT_BINARY_DIR}/runs/out_of_bounds
    WORKING_DIRECTORY "${scenes}")
  set_tests_properties(cli.plugin.out_of_bounds_write_is_reported PROPERTIES
    ENVIRONMENT "SWELL_PLUGIN_PATH=${broken}/out_of_bounds;ASAN_OPTIONS=symbolize=0"
    PASS_REGULAR_EXPRESSION "ERROR: AddressSanitizer: (heap-buffer|container)-overflow on address [^\n]*\nWRITE of size 8 [^\n]*\n *#0 0x[0-9a-f]+ +\\([^)]*/broken_out_of_bounds\\.so\\+0x[0-9a-f]+\\)")
endif()

# What works: the listing names every shipped type with its parameters.
add_test(NAME cli.plugins_lists_parameters COMMAND $<TARGET_FILE:swell> plugins)
set_tests_properties(cli.plugins_lists_parameters PROPERTIES ENVIRONMENT "SWELL_PLUGIN_PATH="
  PASS_REGULAR_EXPRESSION "eos 'tait' \\(eos.so\\).*c: a number in \\(0, inf\\) \\[m/s\\], required.*gamma: a number in \\[1, 20\\], default 7.*kernel 'cubic_spline'")
add_test(NAME cli.validate_valid_scene COMMAND $<TARGET_FILE:swell> validate ${valid})
set_tests_properties(cli.validate_valid_scene PROPERTIES ENVIRONMENT "SWELL_PLUGIN_PATH="
  PASS_REGULAR_EXPRESSION "valid; 2D, 104 points \\(64 fluid, 40 wall, 0 rigid, 0 ghost\\)")

# docs/scene-language.md is generated from the declared parameters; it must be
# what `swell docs` prints now (regenerate with: cmake --build build --target scene_language_doc).
add_test(NAME docs.scene_language_is_current
  COMMAND bash -c "'$<TARGET_FILE:swell>' docs | diff -u '${PROJECT_SOURCE_DIR}/docs/scene-language.md' -")
set_tests_properties(docs.scene_language_is_current PROPERTIES ENVIRONMENT "SWELL_PLUGIN_PATH=")
# docs/commands.md is generated from the command line's table; it must be what
# `swell docs commands` prints now (regenerate: cmake --build build --target commands_doc).
add_test(NAME docs.commands_reference_is_current
  COMMAND bash -c "'$<TARGET_FILE:swell>' docs commands | diff -u '${PROJECT_SOURCE_DIR}/docs/commands.md' -")
swell_cli_test(docs_unknown_topic 2 "'swell docs' prints 'scene-language' or 'commands', found 'comands'" -- docs comands)
add_test(NAME cli.schema_is_json_schema COMMAND $<TARGET_FILE:swell> schema)
set_tests_properties(cli.schema_is_json_schema PROPERTIES ENVIRONMENT "SWELL_PLUGIN_PATH="
  PASS_REGULAR_EXPRESSION "\"\\$schema\": \"https://json-schema.org/draft/2020-12/schema\".*\"const\": \"tait\"")

# A scene pays only for what it names: an empty scene loads no plugin, declares
# no field but position and runs no fluid phase; the hydrostatic tank loads the
# kernel and eos libraries but not the boundary library.
add_test(NAME cli.empty_scene_loads_nothing
  COMMAND $<TARGET_FILE:swell> run empty_domain.json --out ${CMAKE_CURRENT_BINARY_DIR}/runs/empty
  WORKING_DIRECTORY "${scenes}")
set_tests_properties(cli.empty_scene_loads_nothing PROPERTIES ENVIRONMENT "SWELL_PLUGIN_PATH="
  PASS_REGULAR_EXPRESSION "3D, 0 points: .*; fields: position\n.*phases per step: \\(none\\)\n"
  FAIL_REGULAR_EXPRESSION "plugin library")
add_test(NAME cli.tank_loads_only_named_plugins
  COMMAND $<TARGET_FILE:swell> run ${valid} --out ${CMAKE_CURRENT_BINARY_DIR}/runs/tank)
set_tests_properties(cli.tank_loads_only_named_plugins PROPERTIES ENVIRONMENT "SWELL_PLUGIN_PATH="
  PASS_REGULAR_EXPRESSION "plugin library kernels 1.0.*plugin library eos 1.0"
  FAIL_REGULAR_EXPRESSION "boundaries.so")

# Checkpoints on the command line: a missing file, and one that is not a checkpoint.
swell_cli_test(from_missing_checkpoint 2 "checkpoint no_such.checkpoint: cannot be opened"
               -- run ${valid} --from no_such.checkpoint --quiet --out ${CMAKE_CURRENT_BINARY_DIR}/runs/from_missing)
swell_cli_test(from_not_a_checkpoint 2 "checkpoint .*valid_small_2d.json: not a swell checkpoint"
               -- run ${valid} --from ${valid} --quiet --out ${CMAKE_CURRENT_BINARY_DIR}/runs/from_scene)

# Interruption and resume: SIGTERM, then --resume, gives the files of
# an uninterrupted run byte for byte; so does SIGKILL with the newest
# checkpoint damaged; --resume refuses what it cannot continue.
add_test(NAME cli.interrupt_and_resume
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/interrupt_resume.sh $<TARGET_FILE:swell>
          ${scenes}/channel_body_2d.json ${CMAKE_CURRENT_BINARY_DIR}/runs/interrupt_resume)
# One thread: two spinning OpenMP threads on a loaded 2-core machine make the
# small runs ten times slower, and the test compares bits, not speed.
set_tests_properties(cli.interrupt_and_resume PROPERTIES
  ENVIRONMENT "SWELL_PLUGIN_PATH=;OMP_NUM_THREADS=1" TIMEOUT 600)
swell_cli_test(resume_with_scene 2 "'swell run --resume DIR' takes the scene from DIR; found a scene file" -- run --resume somewhere ${valid})
swell_cli_test(resume_missing_folder 2 "cannot resume no_such_folder: expected a run folder, found no folder" -- run --resume no_such_folder)

# Sweeps: interrupted in the second member, the same command skips the first
# (its files untouched), resumes the second and runs the third, and every
# member ends as in an uninterrupted sweep.
add_test(NAME cli.sweep_interrupt_and_resume
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sweep_resume.sh $<TARGET_FILE:swell>
          ${scenes}/channel_body_2d.json ${CMAKE_CURRENT_BINARY_DIR}/runs/sweep_resume)
set_tests_properties(cli.sweep_interrupt_and_resume PROPERTIES
  ENVIRONMENT "SWELL_PLUGIN_PATH=;OMP_NUM_THREADS=1" TIMEOUT 600)
# "from": every member starts from one checkpoint, as swell run --from would.
add_test(NAME cli.sweep_from_a_checkpoint
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sweep_from.sh $<TARGET_FILE:swell>
          ${valid} ${CMAKE_CURRENT_BINARY_DIR}/runs/sweep_from)
set_tests_properties(cli.sweep_from_a_checkpoint PROPERTIES
  ENVIRONMENT "SWELL_PLUGIN_PATH=;OMP_NUM_THREADS=1" PASS_REGULAR_EXPRESSION "sweep from a checkpoint: ok")
# --jobs 2 against one after the other, --member K alone, --collect, and a
# member that fails without stopping the others.
add_test(NAME cli.sweep_jobs_member_collect
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sweep_jobs.sh $<TARGET_FILE:swell>
          ${scenes}/channel_body_2d.json ${CMAKE_CURRENT_BINARY_DIR}/runs/sweep_jobs)
set_tests_properties(cli.sweep_jobs_member_collect PROPERTIES
  ENVIRONMENT "SWELL_PLUGIN_PATH=" PASS_REGULAR_EXPRESSION "sweep jobs: ok" TIMEOUT 600)
# The paper's Table 1 at CI's size: quick scene, 2 mu x 2 theta~ x 1 Z~, --jobs 2,
# tools/table1.py's layout and numbers against the members' summaries.
if(SWELL_VALIDATION_TESTS)  # minutes of physics: not under the sanitizers
  add_test(NAME cli.table1_reduced_sweep
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/table1_reduced.sh $<TARGET_FILE:swell> ${PROJECT_SOURCE_DIR}
            ${CMAKE_CURRENT_BINARY_DIR}/runs/table1_reduced)
  set_tests_properties(cli.table1_reduced_sweep PROPERTIES
    ENVIRONMENT "SWELL_PLUGIN_PATH=" PASS_REGULAR_EXPRESSION "table 1 reduced: ok"
    TIMEOUT 900 LABELS "validation")
endif()
# A grid of 2 x 2: four members, each finished, in the order of the pointers (the last fastest).
set(sweeps "${PROJECT_SOURCE_DIR}/tests/sweeps")
add_test(NAME cli.sweep_grid_runs_every_member
  COMMAND bash -c "rm -rf '${CMAKE_CURRENT_BINARY_DIR}/runs/grid' && '$<TARGET_FILE:swell>' sweep '${sweeps}/small_grid.json' --out '${CMAKE_CURRENT_BINARY_DIR}/runs/grid' --quiet && cat '${CMAKE_CURRENT_BINARY_DIR}/runs/grid/sweep.json'")
set_tests_properties(cli.sweep_grid_runs_every_member PROPERTIES ENVIRONMENT "SWELL_PLUGIN_PATH=;OMP_NUM_THREADS=1"
  PASS_REGULAR_EXPRESSION "member_000.*\"/fluid/eos/c\": 20,[ \n]*\"/gravity/1\": -9.81.*finished.*member_001.*\"/fluid/eos/c\": 20,[ \n]*\"/gravity/1\": -5.*finished.*member_002.*\"/fluid/eos/c\": 25.*member_003.*\"/gravity/1\": -5.*finished")

# Broken sweep files: one message each, FILE:LINE:COL: /pointer: what was expected, found.
swell_cli_test(sweep.missing_file 2 "cannot read sweep no_such_sweep.json: no such file" -- sweep no_such_sweep.json)
swell_cli_test(sweep.with_set 2 "'swell sweep' takes its overrides from the sweep file" -- sweep ${sweeps}/small_grid.json --set /time/end=1)
function(swell_sweep_test name pattern)
  swell_cli_test(sweep.${name} 2 "${pattern}" -- sweep ${sweeps}/broken/${name}.json
                 --out ${CMAKE_CURRENT_BINARY_DIR}/runs/sweep_${name})
endfunction()
swell_sweep_test(unknown_key "unknown_key.json:3:3: /memebrs: unknown key 'memebrs'; valid keys: scene, from, set, members, grid$")
swell_sweep_test(no_scene "no_scene.json:1:1: /: missing required key 'scene'")
swell_sweep_test(members_and_grid "members_and_grid.json:1:1: /: expected exactly one of 'members' \\(a list\\) and 'grid' .*found both$")
swell_sweep_test(not_a_pointer "not_a_pointer.json:4:24: /members/1/set/time~1end: expected a JSON pointer into the scene such as /time/end, found 'time/end'$")
swell_sweep_test(from_not_a_file_name "from_not_a_file_name.json:3:11: /from: expected the checkpoint file every member starts from, found 3$")
swell_sweep_test(grid_value_not_a_list "grid_value_not_a_list.json:3:25: /grid/~1time~1end: expected a non-empty list of values, found 0.004$")
swell_sweep_test(duplicate_name "duplicate_name.json:4:24: /members/1/name: expected each member's name once, found 'a' again$")
swell_sweep_test(bad_name "bad_name.json:3:24: /members/0/name: expected a folder name of letters, digits, '_' and '-', found the string \"../outside\"$")
swell_sweep_test(member_scene_invalid "member_scene_invalid.json:4:15: /members/1 \\(member 'member_001'\\): --set /time/end: /time/end: expected a number in \\(0, inf\\), found the string \"soon\"")
# --slurm checks every member before it writes a script whose tasks would fail.
swell_cli_test(sweep.slurm_checks_members_first 2 "member_scene_invalid.json:4:15: /members/1 \\(member 'member_001'\\): --set /time/end"
               -- sweep ${sweeps}/broken/member_scene_invalid.json --slurm --out ${CMAKE_CURRENT_BINARY_DIR}/runs/sweep_slurm_invalid)
swell_sweep_test(not_json "not_json.json:3:45: not valid JSON: syntax error while parsing value")
swell_sweep_test(dotted_name "dotted_name.json:3:24: /members/0/name: expected a folder name of letters, digits, '_' and '-', found the string \"v1.2\"$")
swell_sweep_test(duplicate_key "duplicate_key.json:3:57: /members/0/set/~1time~1end: expected each key once in an object, found \"/time/end\" again \\(first at 3:37\\)$")
swell_sweep_test(nested_too_deep "nested_too_deep.json:3:100: /members/0/set/~1description(/0)+/?\\.\\.\\.: expected objects and arrays nested at most 64 levels deep, found level 65 here$")
swell_sweep_test(member_scene_too_large "member_scene_too_large.json:4:15: /members/1 \\(member 'huge'\\): --set /fluid/spacing: /fluid/spacing: expected a scene whose points fit in memory, found about 4.16e\\+12 points")

# Per-command help: every command's --help, and 'swell help COMMAND', print its usage and exit 0.
foreach(command run sweep bench validate plugins schema docs help)
  add_test(NAME cli.help.${command} COMMAND $<TARGET_FILE:swell> ${command} --help)
  set_tests_properties(cli.help.${command} PROPERTIES
    PASS_REGULAR_EXPRESSION "^usage: swell ${command}.*options:.*--help +this text")
endforeach()
add_test(NAME cli.help.as_a_command COMMAND $<TARGET_FILE:swell> help run)
set_tests_properties(cli.help.as_a_command PROPERTIES
  PASS_REGULAR_EXPRESSION "^usage: swell run SCENE .* swell run --resume DIR .*--quiet +print warnings and errors only")
add_test(NAME cli.help.overview_points_to_commands COMMAND $<TARGET_FILE:swell> --help)
set_tests_properties(cli.help.overview_points_to_commands PROPERTIES
  PASS_REGULAR_EXPRESSION "'swell COMMAND --help' \\(or 'swell help COMMAND'\\)")
swell_cli_test(help.unknown_command 2 "unknown command 'rnu'; commands: .*; did you mean 'run'\\?" -- help rnu)
swell_cli_test(option_of_another_command 2 "'swell validate' takes no option '--steps'; its options: --set, --print, --strict, --help$"
               -- validate ${valid} --steps 3)
swell_cli_test(option_typo 2 "unknown option '--qiet' for 'swell run'; its options: .*; did you mean '--quiet'\\?$"
               -- run ${valid} --qiet)
swell_cli_test(flag_with_a_value 2 "--print takes no value, found '--print=yes'" -- validate ${valid} --print=yes)

# --quiet: warnings and errors only (a wall reaching past a face warns), no info line.
add_test(NAME cli.quiet_prints_warnings_only
  COMMAND $<TARGET_FILE:swell> run ${valid} --set /walls/0/min=[0,-0.04] --set /time/end=0.0004 --quiet
          --out ${CMAKE_CURRENT_BINARY_DIR}/runs/quiet)
set_tests_properties(cli.quiet_prints_warnings_only PROPERTIES ENVIRONMENT "SWELL_PLUGIN_PATH="
  PASS_REGULAR_EXPRESSION "warning: .*valid_small_2d.json:[0-9]+:[0-9]+: /walls/0: 40 of its 80 points lie outside the domain"
  FAIL_REGULAR_EXPRESSION "info:")

# Hostile --set values and pointers: nesting and duplicate keys refused like a file's.
string(REPEAT "[" 70 open)
string(REPEAT "]" 70 close)
swell_cli_test(set_value_nested_too_deep 2 "bad --set /description: expected a value without nesting deeper than 64 levels, found nested deeper than 64 levels"
               -- validate ${valid} "--set=/description=${open}${close}")
swell_cli_test(set_value_duplicate_key 2 "bad --set /fluid/eos: expected a value without a key twice in one object, found the key \"c\" twice in one object"
               -- validate ${valid} "--set=/fluid/eos={\"type\":\"tait\",\"c\":20,\"c\":30}")
string(REPEAT "/a" 70 deep_pointer)
swell_cli_test(set_pointer_too_deep 2 "expected a pointer of at most 64 levels, found 70$"
               -- validate ${valid} --set ${deep_pointer}=1)

# A refused scene writes nothing: no run folder, none outside runs/ for a
# name that is a path, and an existing folder left as it was.
add_test(NAME cli.refused_scene_writes_nothing
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/refused_writes_nothing.sh $<TARGET_FILE:swell>
          ${scenes} ${CMAKE_CURRENT_BINARY_DIR}/runs/refused)
set_tests_properties(cli.refused_scene_writes_nothing PROPERTIES
  ENVIRONMENT "SWELL_PLUGIN_PATH=;OMP_NUM_THREADS=1" PASS_REGULAR_EXPRESSION "refused scenes write nothing: ok")

# A new run into a folder that held a longer run leaves only its own frames.
add_test(NAME cli.rerun_replaces_the_old_frames
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/rerun_replaces_frames.sh $<TARGET_FILE:swell>
          ${valid} ${CMAKE_CURRENT_BINARY_DIR}/runs/rerun_frames)
set_tests_properties(cli.rerun_replaces_the_old_frames PROPERTIES
  ENVIRONMENT "SWELL_PLUGIN_PATH=;OMP_NUM_THREADS=1" PASS_REGULAR_EXPRESSION "a new run replaces the old frames: ok")

# validate checks the time step as a run does before its first step: over the
# stability limits a warning (the scene is still valid), refused with --strict.
swell_cli_test(validate_warns_of_a_time_step_over_the_limits 0
               "^swell: warning: --set /time/step: /time/step: 0.005 s exceeds the stability limit 0.0005 s"
               -- validate ${valid} --set /time/step=0.005)
swell_cli_test(validate_strict_refuses_a_time_step_over_the_limits 2
               "exceeds the stability limit 0.0005 s .*; refused because of --strict \\(scene .*\\)$"
               -- validate ${valid} --set /time/step=0.005 --strict)

# OpenMP's threads wait passively unless the user says otherwise: swell starts
# itself again with OMP_WAIT_POLICY=passive (core/cli/main.cpp), and the log
# says which policy ran.
add_test(NAME cli.threads_wait_passively_unless_told
  COMMAND bash -c "rm -rf '${CMAKE_CURRENT_BINARY_DIR}/runs/wait' && env -u OMP_WAIT_POLICY '$<TARGET_FILE:swell>' run '${valid}' --out '${CMAKE_CURRENT_BINARY_DIR}/runs/wait/default' --quiet && grep -q 'OMP_WAIT_POLICY passive' '${CMAKE_CURRENT_BINARY_DIR}/runs/wait/default/log.txt' && OMP_WAIT_POLICY=active '$<TARGET_FILE:swell>' run '${valid}' --out '${CMAKE_CURRENT_BINARY_DIR}/runs/wait/active' --quiet && grep -q 'OMP_WAIT_POLICY active' '${CMAKE_CURRENT_BINARY_DIR}/runs/wait/active/log.txt' && echo 'wait policy: ok'")
set_tests_properties(cli.threads_wait_passively_unless_told PROPERTIES
  ENVIRONMENT "SWELL_PLUGIN_PATH=" PASS_REGULAR_EXPRESSION "wait policy: ok")

# Under mpirun (where the build has MPI): one rank gives the plain process's
# results; more are refused cleanly until a simulation can be split
# (docs/parallel.md).
if(MPI_CXX_FOUND AND MPIEXEC_EXECUTABLE)
  add_test(NAME mpi.one_rank_is_a_plain_run_and_more_are_refused
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mpi_ranks.sh ${MPIEXEC_EXECUTABLE} $<TARGET_FILE:swell> ${valid})
  set_tests_properties(mpi.one_rank_is_a_plain_run_and_more_are_refused PROPERTIES
    PASS_REGULAR_EXPRESSION "mpi_ranks: ok"
    ENVIRONMENT "SWELL_PLUGIN_PATH=")
endif()

# More threads than the process's CPUs (mpirun's default binding, taskset):
# said, as the threads would share the CPUs.
add_test(NAME cli.threads_beyond_the_cpu_affinity_are_warned
  COMMAND ${expect} 0 "^swell: warning: --threads 2, but this process may run on only 1 CPU\\(s\\)"
          -- taskset -c 0 $<TARGET_FILE:swell> bench ${valid} --threads 2 --steps 2 --warmup 1
  WORKING_DIRECTORY "${scenes}")
set_tests_properties(cli.threads_beyond_the_cpu_affinity_are_warned PROPERTIES ENVIRONMENT "SWELL_PLUGIN_PATH=")
