# The layers of src/, bottom up (accel/, between scene and render, is in accel/CMakeLists.txt).
# Each links the layers whose headers it includes and no others; see cb_layer in the top
# CMakeLists.txt for how the compiler holds every layer to its line.
set(dir ${CMAKE_CURRENT_SOURCE_DIR})

# Math on GLM, rays, bounds, random numbers, counters.
cb_layer(core ${dir}/core)
target_link_libraries(cullbench_core PUBLIC glm::glm nlohmann_json::nlohmann_json)
target_compile_definitions(cullbench_core PUBLIC GLM_FORCE_XYZW_ONLY)

# The scene model and the exact ray/primitive tests.
cb_layer(scene ${dir}/scene)
target_link_libraries(cullbench_scene PUBLIC cullbench_core)

# Scene files: NFF, JSON, OBJ.
cb_layer(io ${dir}/io)
target_link_libraries(cullbench_io PUBLIC cullbench_core cullbench_scene
  PRIVATE tinyobjloader::tinyobjloader)

# Procedural scenes.
cb_layer(gen ${dir}/gen)
target_link_libraries(cullbench_gen PUBLIC cullbench_scene PRIVATE cullbench_core)

# The image module: OpenImageIO behind the C interface of image_io/image_codec.hpp, loaded by
# render/image.cpp on the first image read or written. Linked into every binary, OpenImageIO's
# few hundred libraries would slow the start of each process in the dynamic loader, also of
# the many that never touch an image (sweeps, checks, tests). cullbench_image_codec is that
# interface alone, for render to include.
add_library(cullbench_image_codec INTERFACE)
cb_layer_headers(cullbench_image_codec image_io ${dir}/image_io INTERFACE)
file(GLOB_RECURSE CB_IMAGE_IO_SOURCES CONFIGURE_DEPENDS ${dir}/image_io/*.cpp)
add_library(cullbench_image_io MODULE ${CB_IMAGE_IO_SOURCES})
target_link_libraries(cullbench_image_io PRIVATE cullbench_image_codec PkgConfig::OIIO)
set_target_properties(cullbench_image_io PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}
  CXX_VISIBILITY_PRESET hidden)

# Integrators, the effects plan, images.
cb_layer(render ${dir}/render)
target_link_libraries(cullbench_render PUBLIC cullbench_accel cullbench_core cullbench_scene
  PRIVATE cullbench_image_codec TBB::tbb ${CMAKE_DL_LIBS})
set_source_files_properties(${dir}/render/image.cpp PROPERTIES
  COMPILE_DEFINITIONS "CB_IMAGE_MODULE=\"$<TARGET_FILE:cullbench_image_io>\"")
add_dependencies(cullbench_render cullbench_image_io)

# Radiosity: meshing, form factors through the strategies, solvers, saved solutions, and the
# radiance field the second pass renders from.
cb_layer(radiosity ${dir}/radiosity)
target_link_libraries(cullbench_radiosity PUBLIC cullbench_accel cullbench_core cullbench_render
  cullbench_scene PRIVATE cullbench_io TBB::tbb)

# Experiments, sweeps, golden counts; every sweep cell is a Google Benchmark at run time.
cb_layer(harness ${dir}/harness)
target_link_libraries(cullbench_harness PUBLIC cullbench_accel cullbench_core cullbench_render
  cullbench_scene PRIVATE cullbench_radiosity cullbench_gen cullbench_io TBB::tbb Threads::Threads benchmark::benchmark)
target_compile_definitions(cullbench_harness PUBLIC CB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# Results files record the flags they were built with (harness/run_context.cpp only, so that a
# flag change rebuilds one file).
string(TOUPPER "${CMAKE_BUILD_TYPE}" CB_BUILD_TYPE_UPPER)
set_source_files_properties(${dir}/harness/run_context.cpp PROPERTIES
  COMPILE_DEFINITIONS "CB_CXX_FLAGS=\"${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${CB_BUILD_TYPE_UPPER}} -march=${CB_MARCH} -Wall -Wextra -ffp-contract=off\"")

# The command line, the top floor: nothing links it.
file(GLOB_RECURSE CB_CLI_SOURCES CONFIGURE_DEPENDS ${dir}/cli/*.cpp)
add_executable(cullbench ${CB_CLI_SOURCES})
cb_layer_headers(cullbench cli ${dir}/cli PRIVATE)
target_link_libraries(cullbench PRIVATE cullbench_accel cullbench_core cullbench_gen
  cullbench_harness cullbench_io cullbench_radiosity cullbench_render CLI11::CLI11 TBB::tbb)
set_target_properties(cullbench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# Every layer but the command line, for the tests, micro-benchmarks and fuzzers.
add_library(cullbench_lib INTERFACE)
target_link_libraries(cullbench_lib INTERFACE cullbench_core cullbench_scene cullbench_accel
  cullbench_io cullbench_gen cullbench_render cullbench_radiosity cullbench_harness)
