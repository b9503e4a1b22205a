# Warning flags for every hydroflex target (style.md §2.6): errors in the dev and ci presets.
add_library(hydroflex_warnings INTERFACE)
target_compile_options(hydroflex_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wsign-conversion -Wnon-virtual-dtor
  -Wold-style-cast -Woverloaded-virtual -Wdouble-promotion
  # (-Wnull-dereference is left out: with inlining it fires inside Eigen's headers.)
  # designated initialisers that rely on default member values are idiomatic C++20; GCC 12 warns on them
  -Wno-missing-field-initializers)
if(HYDROFLEX_WERROR)
  target_compile_options(hydroflex_warnings INTERFACE -Werror)
endif()
if(HYDROFLEX_SANITIZERS AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # With the sanitizers' instrumentation GCC 12 reports false maybe-uninitialized warnings inside
  # libstdc++ (std::regex's std::function); the optimised build keeps the warning.
  target_compile_options(hydroflex_warnings INTERFACE -Wno-maybe-uninitialized)
endif()
