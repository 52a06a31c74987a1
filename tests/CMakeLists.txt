find_package(GTest REQUIRED)
include(GoogleTest)

# options for the tests' own code only, after the build type's: the sanitizer stage gives -O0
# (scripts/test-sanitizers.sh), which halves what their compilation costs there; the library
# under test keeps the build's flags
set(SWARMBUILD_TEST_COMPILE_OPTIONS "" CACHE STRING "Extra compile options for the test executables' own code")

# helpers shared by the tests, compiled once
add_library(swarmbuild_test_support STATIC support/test_support.cpp)
target_compile_options(swarmbuild_test_support PRIVATE ${SWARMBUILD_WARNINGS} ${SWARMBUILD_TEST_COMPILE_OPTIONS})
target_include_directories(swarmbuild_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
find_package(PkgConfig REQUIRED)
pkg_check_modules(TEST_CAIRO REQUIRED IMPORTED_TARGET cairo)
target_link_libraries(swarmbuild_test_support PUBLIC swarmbuild::render fmt::fmt PNG::PNG PkgConfig::TEST_CAIRO)

# test plug-ins (tests/algorithms/plugins/): good ones in test-plugins/good, each a built-in rule
# under another name, and broken ones in test-plugins/broken, one a way to be refused
set(SWARMBUILD_TEST_PLUGIN_DIR ${CMAKE_BINARY_DIR}/test-plugins)
set(SWARMBUILD_TEST_PLUGINS "")
foreach(inner inert communicative)
  swarmbuild_add_plugin(plugin_${inner} algorithms/plugins/forwarding_plugin.cpp)
  target_compile_definitions(plugin_${inner} PRIVATE SWARMBUILD_TEST_PLUGIN_NAME="plugin-${inner}"
                                                     SWARMBUILD_TEST_PLUGIN_INNER="${inner}")
  set_target_properties(plugin_${inner} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${SWARMBUILD_TEST_PLUGIN_DIR}/good)
  list(APPEND SWARMBUILD_TEST_PLUGINS plugin_${inner})
endforeach()
set(kind 0)
foreach(broken wrong_abi no_entry clash throws aborts empty)
  math(EXPR kind "${kind} + 1")
  swarmbuild_add_plugin(broken_${broken} algorithms/plugins/broken_plugin.cpp)
  target_compile_definitions(broken_${broken} PRIVATE SWARMBUILD_TEST_BROKEN=${kind})
  set_target_properties(broken_${broken} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${SWARMBUILD_TEST_PLUGIN_DIR}/broken)
  list(APPEND SWARMBUILD_TEST_PLUGINS broken_${broken})
endforeach()
# examples/plugin's hesitant rule, built in the tree too, so its tests run under the sanitizers
swarmbuild_add_plugin(example_hesitant ${PROJECT_SOURCE_DIR}/examples/plugin/hesitant.cpp)
set_target_properties(example_hesitant PROPERTIES OUTPUT_NAME hesitant LIBRARY_OUTPUT_DIRECTORY
                                                  ${SWARMBUILD_TEST_PLUGIN_DIR}/example)
list(APPEND SWARMBUILD_TEST_PLUGINS example_hesitant)
foreach(plugin ${SWARMBUILD_TEST_PLUGINS})
  target_compile_options(${plugin} PRIVATE ${SWARMBUILD_WARNINGS} ${SWARMBUILD_TEST_COMPILE_OPTIONS})
endforeach()

# One line per test file: swarmbuild_test(<module>/<name>_test.cpp)
function(swarmbuild_test file)
  get_filename_component(name ${file} NAME_WE)
  get_filename_component(dir ${file} DIRECTORY)
  set(target ${dir}_${name})
  add_executable(${target} ${file})
  target_compile_options(${target} PRIVATE ${SWARMBUILD_WARNINGS} ${SWARMBUILD_TEST_COMPILE_OPTIONS})
  target_link_libraries(${target} PRIVATE swarmbuild_test_support GTest::gtest GTest::gtest_main)
  target_compile_definitions(${target} PRIVATE
    SWARMBUILD_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SWARMBUILD_BINARY="$<TARGET_FILE:swarmbuild>"
    SWARMBUILD_TEST_PLUGIN_DIR="${SWARMBUILD_TEST_PLUGIN_DIR}")
  add_dependencies(${target} swarmbuild)
  # plug-in tests load the test plug-ins, in the test itself or through the CLI
  if(name MATCHES "plugin")
    add_dependencies(${target} ${SWARMBUILD_TEST_PLUGINS})
    swarmbuild_export_core(${target})
  endif()
  # the command line's tests may also parse in-process, with the program's own Cli
  if(dir STREQUAL "apps")
    target_link_libraries(${target} PRIVATE swarmbuild_cli)
  endif()
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

file(GLOB_RECURSE SWARMBUILD_TEST_FILES RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(f ${SWARMBUILD_TEST_FILES})
  if(NOT SWARMBUILD_TEST_CLI AND f MATCHES "^apps/")
    continue()
  endif()
  swarmbuild_test(${f})
endforeach()

# --- render: the HTML replay in Debian's headless Chromium (tests/browser) ---------------------
# run.sh installs playwright-core from tests/browser/package-lock.json into the build folder (npm ci,
# once) and fails with a clear message when node, npm or /usr/bin/chromium is missing.
# Screenshots and measurements land in <build>/browser/artifacts.
add_test(NAME render_browser_replay
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/browser/run.sh $<TARGET_FILE:swarmbuild> ${CMAKE_BINARY_DIR}/browser)
set_tests_properties(render_browser_replay PROPERTIES TIMEOUT 600 LABELS browser)
# --- end render ---------------------------------------------------------------------------------

# --- the CMake package: install, build examples/library against it, compare with the CLI -----
add_test(NAME library_downstream_example
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/library/run.sh ${CMAKE_BINARY_DIR} ${CMAKE_BINARY_DIR}/library-example)
set_tests_properties(library_downstream_example PROPERTIES TIMEOUT 900 LABELS library)
# a plug-in project of its own (tests/library/plugin) against the installed package, loaded by the installed CLI
add_test(NAME library_plugin_project
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/library/plugin.sh ${CMAKE_BINARY_DIR} ${CMAKE_BINARY_DIR}/library-plugin)
set_tests_properties(library_plugin_project PROPERTIES TIMEOUT 900 LABELS library)
# examples/plugin (the hesitant rule) built against the installed package, its sweep run and plotted
add_test(NAME library_example_plugin
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/library/example_plugin.sh ${CMAKE_BINARY_DIR} ${CMAKE_BINARY_DIR}/library-example-plugin)
set_tests_properties(library_example_plugin PROPERTIES TIMEOUT 900 LABELS library)
# `pip install .` of the Python module into a fresh virtual environment, from a copy of the tree
# (pyproject.toml, setup.py; docs/python.md); imported from outside the tree
if(SWARMBUILD_WITH_PYTHON)
  add_test(NAME library_pip_install
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/library/pip_install.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/library-pip)
  set_tests_properties(library_pip_install PROPERTIES TIMEOUT 1800 LABELS library)
endif()

# --- lint: the layers of docs/architecture.md, and the tree formatted with .clang-format ------
add_test(NAME lint_layers COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/check-layers.py)
add_test(NAME lint_format COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check-format.sh)
set_tests_properties(lint_layers lint_format PROPERTIES LABELS lint)

# --- scripts: Fig. 8's input (plot_reproduce.py) at the n it draws equals the statistics of every row
add_test(NAME scripts_plot_reproduce COMMAND /usr/bin/python3 -m unittest plot_reproduce_test
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/scripts)
set_tests_properties(scripts_plot_reproduce PROPERTIES TIMEOUT 120 LABELS scripts
  ENVIRONMENT "MPLBACKEND=Agg;PYTHONDONTWRITEBYTECODE=1")

# --- docs/results: the committed reproduction's CSVs, regenerated and checked by checksum ------
add_test(NAME results_reproduction_checksums
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/results/check.sh $<TARGET_FILE:swarmbuild> ${CMAKE_BINARY_DIR}/results-check --sweep)
set_tests_properties(results_reproduction_checksums PROPERTIES TIMEOUT 1800 LABELS results)

# --- python: the module (docs/python.md), its docs' examples and examples/python/fig10.py -------
if(SWARMBUILD_WITH_PYTHON)
  # one test a file: tests/python/test_NAME.py is the test python_NAME (test_swarmbuild.py keeps
  # its name, python_module)
  file(GLOB SWARMBUILD_PYTHON_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
  foreach(file IN LISTS SWARMBUILD_PYTHON_TESTS)
    get_filename_component(module ${file} NAME_WE)
    string(REGEX REPLACE "^test_" "python_" name ${module})
    if(name STREQUAL "python_swarmbuild")
      set(name python_module)
    endif()
    add_test(NAME ${name}
             COMMAND ${Python_EXECUTABLE} -m unittest -v ${module}
             WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/python)
    set_tests_properties(${name} PROPERTIES TIMEOUT 600 LABELS python
      ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;SWARMBUILD_BINARY=$<TARGET_FILE:swarmbuild>;SWARMBUILD_SOURCE_DIR=${PROJECT_SOURCE_DIR};SWARMBUILD_BUILD_DIR=${PROJECT_BINARY_DIR};MPLBACKEND=Agg;PYTHONDONTWRITEBYTECODE=1")
  endforeach()
endif()

# --- cluster: a real MPI job (mpirun --oversubscribe -n 2) and the Slurm scripts (docs/cluster.md)
# Label `mpi`: the sanitizer stage skips it (OpenMPI's MPI_Init leaves allocations LeakSanitizer
# reports); the shard and merge tests (tests/apps/shard_test.cpp) need no MPI and run there too.
if(SWARMBUILD_WITH_MPI)
  add_test(NAME cluster_mpi_sweep
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cluster/run.sh $<TARGET_FILE:swarmbuild> ${MPIEXEC_EXECUTABLE}
                   ${CMAKE_BINARY_DIR}/cluster-check ${SWARMBUILD_TEST_PLUGIN_DIR}/good/plugin_inert.so)
  set_tests_properties(cluster_mpi_sweep PROPERTIES TIMEOUT 300 LABELS mpi)
endif()
