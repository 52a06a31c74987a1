find_package(GTest REQUIRED)
include(GoogleTest)

# helpers shared by the tests, compiled once
add_library(swarmbuild_test_support STATIC support/test_support.cpp)
target_compile_options(swarmbuild_test_support PRIVATE ${SWARMBUILD_WARNINGS})
target_include_directories(swarmbuild_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(swarmbuild_test_support PUBLIC swarmbuild::core)

# One line per test file: swarmbuild_test(<module>/<name>_test.cpp)
function(swarmbuild_test file)
  get_filename_component(name ${file} NAME_WE)
  get_filename_component(dir ${file} DIRECTORY)
  set(target ${dir}_${name})
  add_executable(${target} ${file})
  target_compile_options(${target} PRIVATE ${SWARMBUILD_WARNINGS})
  target_link_libraries(${target} PRIVATE swarmbuild_test_support GTest::gtest GTest::gtest_main)
  target_compile_definitions(${target} PRIVATE
    SWARMBUILD_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SWARMBUILD_BINARY="$<TARGET_FILE:swarmbuild>")
  add_dependencies(${target} swarmbuild)
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

file(GLOB_RECURSE SWARMBUILD_TEST_FILES RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(f ${SWARMBUILD_TEST_FILES})
  swarmbuild_test(${f})
endforeach()
