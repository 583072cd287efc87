# One library holds everything but the command-line front end, so that tests, benchmarks and
# the CLI link the same code. accel/ adds its sources to it (see accel/CMakeLists.txt).
file(GLOB_RECURSE CB_LIB_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/core/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/scene/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/io/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/gen/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/render/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/harness/*.cpp)

add_library(cullbench_lib STATIC ${CB_LIB_SOURCES})
target_include_directories(cullbench_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/accel)
target_link_libraries(cullbench_lib PUBLIC
  glm::glm nlohmann_json::nlohmann_json PkgConfig::OIIO TBB::tbb
  tinyobjloader::tinyobjloader Threads::Threads CLI11::CLI11)
target_compile_definitions(cullbench_lib PUBLIC GLM_FORCE_XYZW_ONLY
  CB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

file(GLOB CB_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(cullbench ${CB_CLI_SOURCES})
target_link_libraries(cullbench PRIVATE cullbench_lib)
set_target_properties(cullbench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
