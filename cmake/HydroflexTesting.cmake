# Test registration, one line per test file beside the code (style.md §2.6):
#   hydroflex_add_test(wagner_model_test LABELS unit slamming)
# builds wagner_model_test.cpp of the current folder into its own GoogleTest program and registers
# it as a ctest test carrying the labels. Labels: unit, integration, validation, slow.
# The default suite (`make test`) runs everything not labelled `slow`.
function(hydroflex_add_test name)
  if(NOT HYDROFLEX_BUILD_TESTS)
    return()
  endif()
  cmake_parse_arguments(ARG "" "TIMEOUT" "LABELS;SOURCES;LIBS" ${ARGN})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  add_executable(${name} ${name}.cpp ${ARG_SOURCES})
  hydroflex_current_module_library(_module_lib)
  target_link_libraries(${name} PRIVATE ${_module_lib} GTest::gtest GTest::gtest_main hydroflex_warnings ${ARG_LIBS})
  target_compile_definitions(${name} PRIVATE
    HYDROFLEX_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    HYDROFLEX_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared"
    HYDROFLEX_TEST_BINARY_DIR="${CMAKE_CURRENT_BINARY_DIR}")
  # One ctest test per test program (gtest_discover_tests of CMake 3.25 cannot carry a list of
  # labels); GoogleTest prints each TEST's result, ctest --output-on-failure shows them on failure.
  add_test(NAME ${name} COMMAND ${name} --gtest_color=no WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(${name} PROPERTIES LABELS "${ARG_LABELS}" TIMEOUT ${ARG_TIMEOUT})
  # The optimised stage of `make test` builds and runs only the tests with another label than unit
  # (integration, validation, cli, python: target `heavy_tests`, test preset ci); the unit tests run
  # in the ASan/UBSan build (test preset dev), which also treats warnings as errors.
  set(_heavy FALSE)
  foreach(label ${ARG_LABELS})
    if(label MATCHES "^(integration|validation|cli|python)$")
      set(_heavy TRUE)
    endif()
  endforeach()
  if(_heavy)
    if(NOT TARGET heavy_tests)
      add_custom_target(heavy_tests)
    endif()
    add_dependencies(heavy_tests ${name})
  endif()
endfunction()

# Library sources of a module folder: hydroflex_add_sources(foo.cpp bar.cpp) adds them to
# hydroflex_<folder name> (created on first use; src/hydroflex/CMakeLists.txt links its deps).
function(hydroflex_add_sources)
  get_filename_component(_module ${CMAKE_CURRENT_SOURCE_DIR} NAME)
  if(NOT TARGET hydroflex_${_module})
    add_library(hydroflex_${_module} STATIC)
    target_link_libraries(hydroflex_${_module} PRIVATE hydroflex_warnings)
  endif()
  foreach(src ${ARGN})
    target_sources(hydroflex_${_module} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/${src})
  endforeach()
endfunction()

# The library a test or benchmark of the current folder links: the folder's module library when it
# has one (src/hydroflex/<module>/), else the umbrella `hydroflex` (tests/, bench/).
function(hydroflex_current_module_library out)
  get_filename_component(_module ${CMAKE_CURRENT_SOURCE_DIR} NAME)
  get_filename_component(_parent ${CMAKE_CURRENT_SOURCE_DIR} DIRECTORY)
  get_filename_component(_parent ${_parent} NAME)
  if(_parent STREQUAL "hydroflex" AND TARGET hydroflex_${_module})
    set(${out} hydroflex_${_module} PARENT_SCOPE)
  else()
    set(${out} hydroflex PARENT_SCOPE)
  endif()
endfunction()

# Google Benchmark programs beside the code: hydroflex_add_benchmark(wagner_model_benchmark)
# builds wagner_model_benchmark.cpp when HYDROFLEX_BUILD_BENCHMARKS is on; `make bench` (top-level
# Makefile) builds the `benchmarks` target and runs every program listed in HYDROFLEX_BENCHMARKS.
if(NOT TARGET benchmarks)
  add_custom_target(benchmarks)
endif()
function(hydroflex_add_benchmark name)
  if(NOT HYDROFLEX_BUILD_BENCHMARKS)
    return()
  endif()
  add_executable(${name} ${name}.cpp)
  hydroflex_current_module_library(_module_lib)
  target_link_libraries(${name} PRIVATE ${_module_lib} benchmark::benchmark benchmark::benchmark_main hydroflex_warnings)
  target_compile_definitions(${name} PRIVATE
    HYDROFLEX_SOURCE_DIR="${PROJECT_SOURCE_DIR}" HYDROFLEX_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
  add_dependencies(benchmarks ${name})
  set_property(GLOBAL APPEND PROPERTY HYDROFLEX_BENCHMARK_PROGRAMS $<TARGET_FILE:${name}>)
endfunction()
