# Tests of the SL compiler and the compiled-program format.

add_executable(slvm_tests
  lexer_test.cpp
  parser_test.cpp
  typecheck_test.cpp
  codegen_test.cpp
  collection_test.cpp
  header_test.cpp
  slo_test.cpp
  suite_test.cpp
)
target_link_libraries(slvm_tests PRIVATE slvm_compiler GTest::gtest_main)
target_compile_definitions(slvm_tests PRIVATE
  SLVM_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  SLVM_COLLECTION_DIR="${CMAKE_SOURCE_DIR}/bench/slvm/collection"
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
    ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan_mcpp.supp;ASAN_OPTIONS=detect_leaks=1:new_delete_type_mismatch=0:intercept_tls_get_addr=0:suppressions=${CMAKE_CURRENT_SOURCE_DIR}/asan_mcpp.supp")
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

# -I and -D on the command line; -w silences warnings; several files into a directory.
set(slc_out ${CMAKE_CURRENT_BINARY_DIR}/slc_out)
file(MAKE_DIRECTORY ${slc_out})
add_test(NAME slc_flags_include_define COMMAND slc -I ${CMAKE_CURRENT_SOURCE_DIR}/valid/include -D KD=0.5
  -o ${slc_out}/flags.slo ${CMAKE_CURRENT_SOURCE_DIR}/cli/flags.sl)
add_test(NAME slc_flags_without_define COMMAND slc -I ${CMAKE_CURRENT_SOURCE_DIR}/valid/include
  -o ${slc_out}/flags_nodef.slo ${CMAKE_CURRENT_SOURCE_DIR}/cli/flags.sl)
set_tests_properties(slc_flags_without_define PROPERTIES PASS_REGULAR_EXPRESSION "flags.sl:9:[0-9]+: error: undeclared variable 'KD'")
add_test(NAME slc_flags_without_include COMMAND slc -D KD=0.5 -o ${slc_out}/flags_noinc.slo
  ${CMAKE_CURRENT_SOURCE_DIR}/cli/flags.sl)
set_tests_properties(slc_flags_without_include PROPERTIES PASS_REGULAR_EXPRESSION "flags.sl:4:[0-9]+: error: .*helpers.h")
add_test(NAME slc_warnings_shown COMMAND slc -o ${slc_out}/warn.slo ${CMAKE_CURRENT_SOURCE_DIR}/valid/warning_point_dot.sl)
set_tests_properties(slc_warnings_shown PROPERTIES PASS_REGULAR_EXPRESSION "warning_point_dot.sl:[0-9]+:[0-9]+: warning: ")
add_test(NAME slc_warnings_silenced COMMAND slc -w -o ${slc_out}/warn.slo ${CMAKE_CURRENT_SOURCE_DIR}/valid/warning_point_dot.sl)
set_tests_properties(slc_warnings_silenced PROPERTIES FAIL_REGULAR_EXPRESSION "warning")
add_test(NAME slc_several_files COMMAND slc -o ${slc_out} ${CMAKE_SOURCE_DIR}/shaders/matte.sl ${CMAKE_SOURCE_DIR}/shaders/pointlight.sl)
set_tests_properties(slc_several_files PROPERTIES FIXTURES_SETUP slc_several)
add_test(NAME slc_several_files_info COMMAND slc --info ${slc_out}/matte.slo ${slc_out}/pointlight.slo)
set_tests_properties(slc_several_files_info PROPERTIES FIXTURES_REQUIRED slc_several
  PASS_REGULAR_EXPRESSION "surface \"matte\".*light \"pointlight\".*point from = point \"shader\" \\(0, 0, 0\\)")

# --info lists the renderer extensions a shader calls (builtins.def flag R),
# each once and in the order first called, also from the .slo; a shader
# without any has no such line.
set(slc_services ${CMAKE_CURRENT_SOURCE_DIR}/cli/renderer_services.sl)
add_test(NAME slc_info_renderer_services COMMAND slc --info ${slc_services})
set_tests_properties(slc_info_renderer_services PROPERTIES PASS_REGULAR_EXPRESSION
  "globals written: Ci Oi\n  renderer services used: occlusion indirectdiffuse transmission\n")
add_test(NAME slc_compile_renderer_services COMMAND slc -w -o ${slc_out}/renderer_services.slo ${slc_services})
set_tests_properties(slc_compile_renderer_services PROPERTIES FIXTURES_SETUP slc_services)
add_test(NAME slc_info_renderer_services_slo COMMAND slc --info ${slc_out}/renderer_services.slo)
set_tests_properties(slc_info_renderer_services_slo PROPERTIES FIXTURES_REQUIRED slc_services
  PASS_REGULAR_EXPRESSION "renderer services used: occlusion indirectdiffuse transmission\n")
add_test(NAME slc_info_no_renderer_services COMMAND slc --info ${slc_shader})
set_tests_properties(slc_info_no_renderer_services PROPERTIES FAIL_REGULAR_EXPRESSION "renderer services")
