# libFuzzer targets, one per input parser (see README "Limits, sanitizers and fuzzing"). Built
# only with CB_BUILD_FUZZERS (the `fuzz` preset: clang, -fsanitize=fuzzer-no-link,address,
# undefined on everything, -fsanitize=fuzzer on the link of these executables).
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "CB_BUILD_FUZZERS needs clang (libFuzzer); use the `fuzz` preset")
endif()

# Building strategies on a parsed scene and checking them against brute force, shared by all
# targets; the parity check itself is the test suite's (tests/support/parity.cpp).
add_library(cb_fuzz_support STATIC exercise.cpp ${PROJECT_SOURCE_DIR}/tests/support/parity.cpp)
target_include_directories(cb_fuzz_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
  ${PROJECT_SOURCE_DIR}/tests/support)
target_link_libraries(cb_fuzz_support PUBLIC cullbench_lib)

file(GLOB CB_FUZZ_TARGETS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
foreach(src ${CB_FUZZ_TARGETS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE cb_fuzz_support)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
endforeach()
