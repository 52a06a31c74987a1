# libFuzzer targets (SWARMBUILD_FUZZ=ON, clang; docs/testing.md): one executable a parser, linked
# against the library targets the program itself uses, with libFuzzer's main. Seeds are in
# examples/ and fuzz/corpus/; scripts/test-sanitizers.sh runs each briefly.
function(swarmbuild_fuzzer name)
  add_executable(${name} ${name}.cpp)
  target_compile_options(${name} PRIVATE ${SWARMBUILD_WARNINGS})
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

swarmbuild_fuzzer(shape_file_fuzz swarmbuild::io)
swarmbuild_fuzzer(sweep_config_fuzz swarmbuild::experiments)
swarmbuild_fuzzer(trace_fuzz swarmbuild::render)
swarmbuild_fuzzer(cli_fuzz swarmbuild_cli)
swarmbuild_fuzzer(run_fuzz swarmbuild::render)
add_custom_target(fuzzers DEPENDS shape_file_fuzz sweep_config_fuzz trace_fuzz cli_fuzz run_fuzz)
