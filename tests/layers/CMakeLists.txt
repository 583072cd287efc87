# The layer lines hold (see cb_layer in the top CMakeLists.txt): one #include line compiles in a
# target that may use the header's layer and fails with "No such file" in one that may not.
# Each probe is a one-line file built by the `layers` test only, never by the default build.
set(CB_LAYER_PROBES "")

# A probe: a file that includes the first header of `header_layer`, compiled with the include
# directories and definitions that the sources of `target` get (or, with AS_USER, that a target
# linking `target` gets), which is `allowed` or `forbidden` to see that header.
function(cb_layer_probe target header_layer expect)
  cmake_parse_arguments(PARSE_ARGV 3 arg "AS_USER" "" "")
  set(farm ${PROJECT_BINARY_DIR}/layers/${header_layer})
  file(GLOB headers RELATIVE ${farm} ${farm}/${header_layer}/*.hpp)
  list(SORT headers)
  list(GET headers 0 header)
  set(name layer_probe_${target}_${expect}_${header_layer})
  if(arg_AS_USER)
    set(name layer_probe_user_of_${target}_${expect}_${header_layer})
  endif()
  set(source ${CMAKE_CURRENT_BINARY_DIR}/${name}.cpp)
  file(CONFIGURE OUTPUT ${source} CONTENT "#include \"${header}\"\n")
  add_library(${name} OBJECT EXCLUDE_FROM_ALL ${source})
  if(arg_AS_USER)
    target_link_libraries(${name} PRIVATE ${target})
  else()
    target_include_directories(${name} PRIVATE $<TARGET_PROPERTY:${target},INCLUDE_DIRECTORIES>)
    target_compile_definitions(${name} PRIVATE $<TARGET_PROPERTY:${target},COMPILE_DEFINITIONS>)
  endif()
  list(APPEND CB_LAYER_PROBES "${name}:${expect}:${header}")
  set(CB_LAYER_PROBES ${CB_LAYER_PROBES} PARENT_SCOPE)
endfunction()

cb_layer_probe(cullbench_core scene forbidden)
cb_layer_probe(cullbench_core render forbidden)
cb_layer_probe(cullbench_scene accel forbidden)
cb_layer_probe(cullbench_accel io forbidden)
cb_layer_probe(cullbench_accel render forbidden)
cb_layer_probe(cullbench_io gen forbidden)
cb_layer_probe(cullbench_gen io forbidden)
cb_layer_probe(cullbench_render io forbidden)
cb_layer_probe(cullbench_render harness forbidden)
cb_layer_probe(cullbench_harness cli forbidden)
# Radiosity sits on the renderer: the renderer does not see it.
cb_layer_probe(cullbench_render radiosity forbidden)
cb_layer_probe(cullbench_radiosity render allowed)
# What the image module sees: its own C interface, nothing of the renderer that loads it.
cb_layer_probe(cullbench_image_io render forbidden)
# A layer's PRIVATE dependencies stay its own: a user of the harness does not see gen.
cb_layer_probe(cullbench_harness gen allowed)
cb_layer_probe(cullbench_harness gen forbidden AS_USER)
cb_layer_probe(cullbench_gen scene allowed)

# The check keeps the build going past the forbidden probes' failures with ninja's -k 0.
if(NOT CMAKE_GENERATOR MATCHES "Ninja")
  message(STATUS "cullbench: the layers test needs the Ninja generator; not added")
  return()
endif()
add_test(NAME layers COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
  "-DPROBES=${CB_LAYER_PROBES}" -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layer_probes.cmake)
set_tests_properties(layers PROPERTIES LABELS smoke TIMEOUT 120)
