# swell_add_plugin(NAME SOURCES file... PROVIDES category:type... [OUTPUT_DIRECTORY dir] [NO_INSTALL])
#
# Builds a swell plugin library NAME from SOURCES and writes its manifest
# NAME.swell-plugin next to it, listing the types the library registers (the
# core reads manifests to load only the libraries a scene needs, and checks the
# library registers exactly what its manifest says).
#
# The library goes to OUTPUT_DIRECTORY, else ${SWELL_PLUGIN_OUTPUT_DIRECTORY},
# else ${CMAKE_BINARY_DIR}/swell-plugins; point SWELL_PLUGIN_PATH (or a scene's
# "plugin_paths") at that folder. `cmake --install` puts both files in
# ${CMAKE_INSTALL_LIBDIR}/swell/plugins unless NO_INSTALL is given.
include_guard(GLOBAL)
include(GNUInstallDirs)

function(swell_add_plugin name)
  cmake_parse_arguments(PARSE_ARGV 1 ARG "NO_INSTALL" "OUTPUT_DIRECTORY" "SOURCES;PROVIDES")
  if(NOT ARG_SOURCES)
    message(FATAL_ERROR "swell_add_plugin(${name}): SOURCES is empty")
  endif()
  if(NOT ARG_PROVIDES)
    message(FATAL_ERROR "swell_add_plugin(${name}): PROVIDES is empty; list category:type for every registered type")
  endif()
  set(out "${ARG_OUTPUT_DIRECTORY}")
  if(NOT out)
    set(out "${SWELL_PLUGIN_OUTPUT_DIRECTORY}")
  endif()
  if(NOT out)
    set(out "${CMAKE_BINARY_DIR}/swell-plugins")
  endif()

  add_library(${name} MODULE ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE swell::core)
  # An undefined symbol (an Eigen member used without its header, say) fails
  # the link here rather than the dlopen at run time. Not in swell's fuzzing
  # and ThreadSanitizer builds: clang puts the sanitizer and coverage runtimes
  # in the executable only, and plugins find them there when loaded.
  if(NOT SWELL_FUZZ AND NOT SWELL_TSAN)
    target_link_options(${name} PRIVATE -Wl,--no-undefined)
  endif()
  set_target_properties(${name} PROPERTIES
    PREFIX ""
    LIBRARY_OUTPUT_DIRECTORY "${out}"
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON)

  # {"library": "NAME.so", "provides": {"kernel": ["a", "b"], ...}}
  set(categories "")
  foreach(entry IN LISTS ARG_PROVIDES)
    string(REPLACE ":" ";" parts "${entry}")
    list(LENGTH parts n)
    if(NOT n EQUAL 2)
      message(FATAL_ERROR "swell_add_plugin(${name}): '${entry}' is not category:type")
    endif()
    list(GET parts 0 category)
    list(GET parts 1 type)
    list(APPEND categories ${category})
    list(APPEND types_${category} "\"${type}\"")
  endforeach()
  list(REMOVE_DUPLICATES categories)
  set(provides "")
  foreach(category IN LISTS categories)
    list(JOIN types_${category} ", " joined)
    if(provides)
      string(APPEND provides ", ")
    endif()
    string(APPEND provides "\"${category}\": [${joined}]")
  endforeach()
  file(GENERATE OUTPUT "${out}/${name}.swell-plugin"
       CONTENT "{\"library\": \"$<TARGET_FILE_NAME:${name}>\", \"provides\": {${provides}}}\n")

  if(NOT ARG_NO_INSTALL)
    install(TARGETS ${name} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/swell/plugins)
    install(FILES "${out}/${name}.swell-plugin" DESTINATION ${CMAKE_INSTALL_LIBDIR}/swell/plugins)
  endif()
endfunction()
