# libFuzzer targets of the readers (issue #11): the case reader, every hull format, CSV number
# tables and CalculiX results. Built only by the `fuzz` preset (clang; -DHYDROFLEX_FUZZ=ON), which
# compiles just the modules the readers need (core, geometry, structure, io); run with `make fuzz`
# (FUZZ_SECONDS per target, default 600) — see docs/validation.md, "Robustness".
#
# In the other builds with tests (dev: ASan/UBSan, ci) the same targets are linked with
# fuzz_smoke_main.cpp instead of libFuzzer and run as ctest `fuzz_smoke_<target>` (labels unit, fuzz):
# the seeds once, then FUZZ_SMOKE_SECONDS of repeatable mutations, in `make test`.
set(HYDROFLEX_FUZZ_TARGETS case_reader stl gdf hst vtk offsets number_table frd modes_csv)
set(FUZZ_SMOKE_SECONDS 3 CACHE STRING "Seconds of mutations per fuzz_smoke_<target> test")
foreach(target ${HYDROFLEX_FUZZ_TARGETS})
  if(target STREQUAL "case_reader")
    set(_source fuzz_case_reader.cpp)
    set(_libs hydroflex_io)
  elseif(target STREQUAL "number_table")
    set(_source fuzz_number_table.cpp)
    set(_libs hydroflex_core)
  elseif(target STREQUAL "frd" OR target STREQUAL "modes_csv")
    set(_source fuzz_calculix.cpp)
    set(_libs hydroflex_structure)
  else()
    set(_source fuzz_hull_reader.cpp)
    set(_libs hydroflex_geometry)
  endif()
  if(HYDROFLEX_FUZZ)
    add_executable(fuzz_${target} ${_source} fuzz_file.hpp)
    target_compile_definitions(fuzz_${target} PRIVATE HYDROFLEX_FUZZ_FORMAT="${target}")
    target_link_libraries(fuzz_${target} PRIVATE ${_libs} hydroflex_warnings)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  else()
    # The seeds of scripts/run-fuzz: the target's folder; the case files for the case reader; the
    # reference CSVs of ../shared for tables when present.
    set(_seeds ${CMAKE_CURRENT_SOURCE_DIR}/seeds/${target})
    if(target STREQUAL "case_reader")
      list(APPEND _seeds ${PROJECT_SOURCE_DIR}/examples ${PROJECT_SOURCE_DIR}/validation)
    elseif(target STREQUAL "number_table" AND EXISTS ${PROJECT_SOURCE_DIR}/../shared/validation)
      list(APPEND _seeds ${PROJECT_SOURCE_DIR}/../shared/validation)
    endif()
    add_executable(fuzz_smoke_${target} ${_source} fuzz_file.hpp fuzz_smoke_main.cpp)
    target_compile_definitions(fuzz_smoke_${target} PRIVATE HYDROFLEX_FUZZ_FORMAT="${target}")
    target_link_libraries(fuzz_smoke_${target} PRIVATE ${_libs} hydroflex_warnings)
    add_test(NAME fuzz_smoke_${target} COMMAND fuzz_smoke_${target} --seconds ${FUZZ_SMOKE_SECONDS} ${_seeds}
             WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(fuzz_smoke_${target} PROPERTIES LABELS "unit;fuzz" TIMEOUT 120)
  endif()
endforeach()
if(HYDROFLEX_FUZZ)
  list(TRANSFORM HYDROFLEX_FUZZ_TARGETS PREPEND fuzz_ OUTPUT_VARIABLE _all)
  add_custom_target(fuzz_targets DEPENDS ${_all})
endif()
