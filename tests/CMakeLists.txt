# GoogleTest suites, mirroring the source tree (tests/<dir>/.../<file>_test.cpp). Each top
# folder is one executable and one CTest test (starting a process per GoogleTest case would
# cost more than most cases take); CTest labels: `smoke` (fast, run while working), `full`
# (parity and stability), `golden` (count regression). Run one case with the executable's
# --gtest_filter.

# The support every test program links, compiled once (an object library, so that the global
# test environment tbb_workers_joined.cpp registers is in every program). Tests of the command
# line run the real binary (run_cli.cpp).
add_library(cb_test_support OBJECT support/test_support.cpp support/parity.cpp support/run_cli.cpp
  support/tbb_workers_joined.cpp)
target_include_directories(cb_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(cb_test_support PUBLIC cullbench_lib TBB::tbb GTest::gtest)
target_compile_definitions(cb_test_support PUBLIC CB_CLI_PATH="$<TARGET_FILE:cullbench>")
add_dependencies(cb_test_support cullbench)

function(cb_test_dir dir label)
  file(GLOB_RECURSE srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*_test.cpp)
  if(NOT srcs)
    return()
  endif()
  string(REPLACE "/" "_" name ${dir})
  add_executable(test_${name} ${srcs})
  target_link_libraries(test_${name} PRIVATE cb_test_support GTest::gtest_main)
  add_test(NAME ${name} COMMAND test_${name} --gtest_brief=1)
  set_tests_properties(${name} PROPERTIES LABELS ${label} TIMEOUT 600)
endfunction()

cb_test_dir(core smoke)
cb_test_dir(scene smoke)
cb_test_dir(io smoke)
cb_test_dir(gen smoke)
cb_test_dir(render smoke)
# The image tests read the written files back with OpenImageIO itself, not through the module.
target_link_libraries(test_render PRIVATE PkgConfig::OIIO)
cb_test_dir(radiosity smoke)
cb_test_dir(accel smoke)
cb_test_dir(cli smoke)
# The render summary's formatting is tested on its own: the command line's stats code, built in.
target_sources(test_cli PRIVATE ${PROJECT_SOURCE_DIR}/src/cli/run_stats.cpp
  ${PROJECT_SOURCE_DIR}/src/cli/render_options.cpp)
target_include_directories(test_cli PRIVATE ${PROJECT_SOURCE_DIR}/src/cli)
target_link_libraries(test_cli PRIVATE CLI11::CLI11)
cb_test_dir(harness smoke)
cb_test_dir(parity full)
cb_test_dir(stability full)
cb_test_dir(regression golden)
# The layer lines the build enforces, probed (label smoke).
add_subdirectory(layers)

# The result scripts' own tests (unittest; python3 is one of scripts/setup's packages).
# The scripts run under Debian's interpreter, the one scripts/setup installs numpy, scipy and
# matplotlib for (their shebang and results_manifest.json name /usr/bin/python3); an interpreter
# found first on PATH (pyenv, a virtualenv) would lack those packages.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME scripts COMMAND Python3::Interpreter -m unittest discover -s ${CMAKE_CURRENT_SOURCE_DIR}/scripts -p "*_test.py")
set_tests_properties(scripts PROPERTIES LABELS smoke TIMEOUT 120)

# The workflow tests orchestrate real sweeps of quick.json; a sanitizer build would run them
# many times slower and check nothing the harness tests do not (the shard and merge code runs
# in test_harness), so they exist in unsanitized builds only.
string(TOUPPER "${CMAKE_BUILD_TYPE}" cb_build_type)
if(NOT "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${cb_build_type}}" MATCHES "-fsanitize")
  # The Snakemake workflow (scripts/workflow/Snakefile) on experiments/quick.json with local
  # execution, killed mid-run and restarted, its merged counts against a plain sweep's (label
  # `workflow`; skipped, exit 77, when snakemake is absent).
  add_test(NAME workflow COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/workflow/workflow_test.py
    $<TARGET_FILE:cullbench> ${PROJECT_SOURCE_DIR})
  set_tests_properties(workflow PROPERTIES LABELS workflow TIMEOUT 900 SKIP_RETURN_CODE 77)

  # The same through the workflow's SLURM profile (scripts/workflow/profiles/slurm), jobs
  # submitted with sbatch and found again in sacct (label `slurm`; skipped, exit 77, unless a
  # cluster answers: scripts/slurm-local start makes one on this machine).
  add_test(NAME workflow_slurm COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/workflow/workflow_test.py
    $<TARGET_FILE:cullbench> ${PROJECT_SOURCE_DIR} --profile scripts/workflow/profiles/slurm)
  set_tests_properties(workflow_slurm PROPERTIES LABELS slurm TIMEOUT 1200 SKIP_RETURN_CODE 77)
endif()
