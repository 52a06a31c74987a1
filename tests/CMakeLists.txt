find_package(GTest REQUIRED)
include(GoogleTest)

# One line per test file: swarmbuild_test(<module>/<name>_test.cpp)
function(swarmbuild_test file)
  get_filename_component(name ${file} NAME_WE)
  get_filename_component(dir ${file} DIRECTORY)
  set(target ${dir}_${name})
  add_executable(${target} ${file} support/test_support.cpp)
  target_compile_options(${target} PRIVATE ${SWARMBUILD_WARNINGS})
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${target} PRIVATE swarmbuild::core GTest::gtest GTest::gtest_main)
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
