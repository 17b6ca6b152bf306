# Builds a plugin project against the installed SDK and runs a scene with it.
add_test(NAME out_of_tree.plugin
  COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/run_test.sh" "${CMAKE_BINARY_DIR}" "${CMAKE_CURRENT_BINARY_DIR}/work"
          "${CMAKE_CXX_COMPILER}" "${CMAKE_GENERATOR}")
set_tests_properties(out_of_tree.plugin PROPERTIES ENVIRONMENT "SWELL_PLUGIN_PATH=" TIMEOUT 600)
