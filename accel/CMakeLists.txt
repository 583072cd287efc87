# Strategies: every folder is one family; all are compiled into cullbench_lib. Embree, the
# industrial reference, is optional: used when Debian's libembree-dev is installed.
file(GLOB_RECURSE CB_ACCEL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER CB_ACCEL_SOURCES EXCLUDE REGEX "/embree/")
target_sources(cullbench_lib PRIVATE ${CB_ACCEL_SOURCES})

option(CB_WITH_EMBREE "build the embree reference strategy when Embree 3 is found" ON)
if(CB_WITH_EMBREE)
  find_package(embree 3 QUIET)
endif()
if(CB_WITH_EMBREE AND embree_FOUND)
  file(GLOB CB_EMBREE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/embree/*.cpp)
  target_sources(cullbench_lib PRIVATE ${CB_EMBREE_SOURCES})
  target_link_libraries(cullbench_lib PUBLIC embree)
  target_compile_definitions(cullbench_lib PUBLIC CB_HAVE_EMBREE=1)
  message(STATUS "cullbench: Embree ${embree_VERSION} found, strategy 'embree' enabled")
else()
  message(STATUS "cullbench: Embree not found, strategy 'embree' disabled")
endif()
