# Plugins that are broken on purpose, each in its own folder so that a test can
# put exactly one of them on SWELL_PLUGIN_PATH.
set(broken_root "${CMAKE_BINARY_DIR}/tests/broken_plugins")
set(SWELL_BROKEN_PLUGIN_ROOT "${broken_root}" PARENT_SCOPE)

function(broken_plugin name provides)
  swell_add_plugin(broken_${name} SOURCES ${name}.cpp PROVIDES ${provides}
    OUTPUT_DIRECTORY "${broken_root}/${name}" NO_INSTALL)
endfunction()

broken_plugin(missing_entry_point eos:no_entry)
broken_plugin(wrong_abi_version eos:old_abi)
broken_plugin(wrong_fingerprint eos:other_build)
broken_plugin(duplicate_type kernel:cubic_spline)
broken_plugin(throwing_factory eos:throwing)
broken_plugin(throwing_registration eos:never)
broken_plugin(registers_twice eos:twice)
broken_plugin(manifest_mismatch eos:promised)

# A manifest that names a file which is not a shared library at all.
file(MAKE_DIRECTORY "${broken_root}/not_a_library")
file(WRITE "${broken_root}/not_a_library/not_a_library.so" "this is text, not an ELF file\n")
file(WRITE "${broken_root}/not_a_library/not_a_library.swell-plugin"
  "{\"library\": \"not_a_library.so\", \"provides\": {\"eos\": [\"text\"]}}\n")

# Plugins that fail at run time: the core reports each fault with
# the type, the library and the phase (tests/cli), and the sanitizer build
# catches the one no check can see (the write past the end of a column).
broken_plugin(throwing_controller "controller:throws_mid_run;controller:throws_on_save")
broken_plugin(non_std_exception boundary:throws_non_std)
broken_plugin(nan_controller controller:nan_forces)
broken_plugin(nan_models "kernel:nan_kernel;eos:nan_above_rest;rigid_integrator:nan_state")
broken_plugin(out_of_bounds boundary:writes_past_end)
