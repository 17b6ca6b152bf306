cmake_minimum_required(VERSION 3.25)
project(swell VERSION 0.3.0 DESCRIPTION "Coupled fluid-rigid-body SPH" LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SWELL_BUILD_TESTS "Build the tests" ON)
option(SWELL_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SWELL_WERROR "Treat warnings as errors" OFF)
option(SWELL_FUZZ "Build the libFuzzer harnesses too (clang only; see tools/fuzz.sh)" OFF)
option(SWELL_NATIVE "Compile the core's hot loops for this machine's CPU (-march=native)" ON)
set(SWELL_HOT_LOOP_FLAGS "" CACHE STRING "More compiler options for the hot-loop files, with SWELL_NATIVE (for measuring code generation choices)")
option(SWELL_VALIDATION_TESTS "Build the validation tests (physics at full scale; the sanitizer builds skip them)" ON)
option(SWELL_BUILD_BENCHMARKS "Build the Google Benchmark micro-benchmarks when the library is there" ON)
option(SWELL_MPI "Build with MPI where it is installed (docs/parallel.md)" ON)
option(SWELL_TSAN "Build with ThreadSanitizer for the threaded tests (clang and its libomp; ctest -L threaded)" OFF)

include(GNUInstallDirs)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.2 REQUIRED)
find_package(spdlog REQUIRED)
find_package(OpenMP COMPONENTS CXX)
# MPI where present (Debian: libopenmpi-dev, tools/bootstrap.sh --mpi); a
# build without it runs one rank, as before. Only the core links it: plugins
# never see MPI.
if(SWELL_MPI)
  set(MPI_CXX_SKIP_MPICXX ON)  # the C interface from C++; not the removed C++ bindings
  find_package(MPI COMPONENTS CXX)
endif()
if(MPI_CXX_FOUND)
  message(STATUS "swell: MPI ${MPI_CXX_VERSION} found (docs/parallel.md)")
elseif(SWELL_MPI)
  message(STATUS "swell: no MPI (tools/bootstrap.sh --mpi installs it); one rank per run")
else()
  message(STATUS "swell: built without MPI (SWELL_MPI=OFF); one rank per run")
endif()

add_compile_options(-Wall -Wextra)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  # GCC 12 at -O2/-O3 warns falsely on chains of std::string operator+ inside
  # libstdc++'s own headers (GCC bugs 105329, 105651); fixed in GCC 13.
  add_compile_options(-Wno-restrict)
endif()
if(SWELL_WERROR)
  add_compile_options(-Werror)
endif()
if(SWELL_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SWELL_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(SWELL_SANITIZE)
  # -O1 keeps the instrumented build quick to compile and fast enough to run.
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined -O1)
  add_link_options(-fsanitize=address,undefined)
  # A store column is a std::vector that may hold more than it uses (a sort
  # swaps in a reused buffer): without libstdc++'s container annotations a
  # write past size() but within capacity lands in the vector's own memory
  # and AddressSanitizer cannot see it. With them it reports a
  # container-overflow. Every one of our translation units is built with the
  # same definition, so no vector is grown by code that does not annotate it.
  add_compile_definitions(_GLIBCXX_SANITIZE_VECTOR)
endif()
if(SWELL_TSAN)
  if(SWELL_SANITIZE OR SWELL_FUZZ)
    message(FATAL_ERROR "SWELL_TSAN cannot be combined with SWELL_SANITIZE or SWELL_FUZZ: "
                        "ThreadSanitizer and AddressSanitizer cannot share one build")
  endif()
  # GCC's libgomp is not instrumented, and TSan then reports races on the
  # runtime's own barriers and reductions that are not there. LLVM's libomp
  # is not instrumented either, but its Archer tool tells TSan about every
  # OpenMP synchronisation (docs/decisions.md, "ThreadSanitizer over the threaded tests"); tests/CMakeLists.txt
  # links it into the test executables.
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SWELL_TSAN needs clang and its OpenMP runtime (libomp-dev): "
                        "-DCMAKE_CXX_COMPILER=clang++")
  endif()
  string(REGEX MATCH "^[0-9]+" swell_clang_major "${CMAKE_CXX_COMPILER_VERSION}")
  find_library(SWELL_ARCHER_LIBRARY NAMES archer HINTS "/usr/lib/llvm-${swell_clang_major}/lib")
  if(NOT SWELL_ARCHER_LIBRARY)
    message(FATAL_ERROR "SWELL_TSAN needs libarcher.so, LLVM's OpenMP tool for "
                        "ThreadSanitizer (Debian: libomp-${swell_clang_major}-dev)")
  endif()
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer -O1 -gline-tables-only)
  add_link_options(-fsanitize=thread)
endif()

# The build tree has the layout of an installation: bin/swell, lib/libswell-core.so,
# lib/swell/plugins/*, so the executable finds its plugins the same way in both.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")
set(SWELL_PLUGIN_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib/swell/plugins")
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

add_subdirectory(core)
include(cmake/SwellPlugin.cmake)
add_subdirectory(plugins)

# What a first run needs, and nothing else: the program and the shipped
# plugins (the README's first command builds this target; `cmake --build
# build` builds everything, the tests and micro-benchmarks too).
add_custom_target(swell_and_plugins DEPENDS swell kernels eos boundaries rigid controllers)

if(SWELL_BUILD_TESTS)
  enable_testing()
  # GoogleTest comes with `tools/bootstrap.sh --tests`; a machine set up for
  # running scenes only (`tools/bootstrap.sh`) has none. The program and the
  # plugins build either way; without it, ctest runs one test that fails and
  # says why, rather than pass on no tests at all.
  find_package(GTest QUIET)
  if(GTest_FOUND)
    add_subdirectory(tests)
  else()
    message(STATUS "GoogleTest not found: the tests are not built (tools/bootstrap.sh --tests installs it)")
    add_test(NAME tests.need_googletest
      COMMAND ${CMAKE_COMMAND} -E echo "GoogleTest not found when build/ was configured: run tools/bootstrap.sh --tests, then cmake -S . -B build again")
    set_tests_properties(tests.need_googletest PROPERTIES WILL_FAIL TRUE)
  endif()
endif()

# Micro-benchmarks (Google Benchmark), when the library is there.
if(SWELL_BUILD_BENCHMARKS)
  find_package(benchmark QUIET)
endif()
if(SWELL_BUILD_BENCHMARKS AND benchmark_FOUND)
  add_subdirectory(tools/microbench)
endif()

# The SDK package for out-of-tree plugins: find_package(swell) + swell_add_plugin().
include(CMakePackageConfigHelpers)
install(DIRECTORY sdk/include/swell DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT swellTargets NAMESPACE swell:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/swell)
configure_package_config_file(cmake/swellConfig.cmake.in "${CMAKE_BINARY_DIR}/swellConfig.cmake"
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/swell)
write_basic_package_version_file("${CMAKE_BINARY_DIR}/swellConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES "${CMAKE_BINARY_DIR}/swellConfig.cmake" "${CMAKE_BINARY_DIR}/swellConfigVersion.cmake"
  cmake/SwellPlugin.cmake DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/swell)
