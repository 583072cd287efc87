# Strategies: every folder is one family; all are compiled into cullbench_lib.
file(GLOB_RECURSE CB_ACCEL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
target_sources(cullbench_lib PRIVATE ${CB_ACCEL_SOURCES})
