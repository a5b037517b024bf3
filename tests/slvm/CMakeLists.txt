# Tests of the SL compiler and the compiled-program format.

add_executable(slvm_tests
  lexer_test.cpp
  parser_test.cpp
  typecheck_test.cpp
  codegen_test.cpp
  slo_test.cpp
  suite_test.cpp
)
target_link_libraries(slvm_tests PRIVATE slvm_compiler GTest::gtest_main)
target_compile_definitions(slvm_tests PRIVATE
  SLVM_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  SLVM_SHADER_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../shaders")
gtest_discover_tests(slvm_tests DISCOVERY_TIMEOUT 60)

# The SL compiler fuzz target. With REYES_FUZZ (clang) it is a libFuzzer
# binary run for a bounded time on the seed corpus; otherwise a replay main
# compiles every corpus file once.
if(REYES_FUZZ)
  add_executable(fuzz_slc fuzz_slc.cpp)
  target_compile_options(fuzz_slc PRIVATE -fsanitize=fuzzer)
  target_link_libraries(fuzz_slc PRIVATE slvm_compiler -fsanitize=fuzzer)
  add_test(NAME fuzz_slc
    COMMAND fuzz_slc -max_total_time=30 -timeout=5 -rss_limit_mb=2048
            ${CMAKE_CURRENT_BINARY_DIR}/fuzz_corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
  file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/fuzz_corpus)
  set_tests_properties(fuzz_slc PROPERTIES
    ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan_mcpp.supp")
else()
  add_executable(fuzz_slc fuzz_slc.cpp fuzz_replay_main.cpp)
  target_link_libraries(fuzz_slc PRIVATE slvm_compiler)
  add_test(NAME fuzz_slc_replay COMMAND fuzz_slc ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
  set_tests_properties(fuzz_slc_replay PROPERTIES
    ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan_mcpp.supp")
endif()

# The slc command line: compile to .slo, describe it, fail on errors.
set(slc_shader ${CMAKE_CURRENT_SOURCE_DIR}/corpus/plastic.sl)
add_test(NAME slc_compile COMMAND slc -w -o ${CMAKE_CURRENT_BINARY_DIR}/plastic.slo ${slc_shader})
set_tests_properties(slc_compile PROPERTIES FIXTURES_SETUP slc_plastic)
add_test(NAME slc_info_slo COMMAND slc --info ${CMAKE_CURRENT_BINARY_DIR}/plastic.slo)
set_tests_properties(slc_info_slo PROPERTIES FIXTURES_REQUIRED slc_plastic
  PASS_REGULAR_EXPRESSION "surface \"plastic\".*uniform float Ka = 1.*uniform color specularcolor = \\(1, 1, 1\\).*globals written: Ci Oi")
add_test(NAME slc_info_sl COMMAND slc --info ${slc_shader})
set_tests_properties(slc_info_sl PROPERTIES PASS_REGULAR_EXPRESSION "uniform float roughness = 0.1")
add_test(NAME slc_rejects_errors COMMAND slc -o ${CMAKE_CURRENT_BINARY_DIR}/errors.slo
  ${CMAKE_CURRENT_SOURCE_DIR}/corpus/errors.sl)
set_tests_properties(slc_rejects_errors PROPERTIES WILL_FAIL TRUE)
add_test(NAME slc_info_defaults COMMAND slc --info ${CMAKE_CURRENT_SOURCE_DIR}/valid/parameter_defaults.sl)
set_tests_properties(slc_info_defaults PROPERTIES PASS_REGULAR_EXPRESSION
  "float angle = 0.523599\n.*point origin = point \"world\" \\(0, 0, 0\\).*float twice = angle \\* 2 \\(computed at run time\\)\n.*color tint = \\(2, 1, 0.5\\)\n.*string map = \"grid.tx\"\n.*float weights\\[2\\] = {1, 0}\n.*vector up = vector \"object\" \\(0, 1, 0\\)")
