# Google Benchmark micro-benchmarks (experiments/micro/*.cpp, one executable each).
file(GLOB CB_MICRO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/micro/*.cpp)
foreach(src ${CB_MICRO_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(micro_${name} ${src})
  target_link_libraries(micro_${name} PRIVATE cullbench_lib benchmark::benchmark)
endforeach()
