# Unit tests of the RIB front end, and its fuzz target.
add_executable(rib_tests
  lexer_test.cpp
  declarations_test.cpp
  parser_test.cpp
  counts_test.cpp
  archive_test.cpp
  writer_test.cpp
  later_types_test.cpp
)
target_link_libraries(rib_tests PRIVATE rib GTest::gtest_main ZLIB::ZLIB)
target_compile_definitions(rib_tests PRIVATE REYES_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(rib_tests DISCOVERY_TIMEOUT 60)

# The fuzz target: a libFuzzer binary with REYES_FUZZ (clang), otherwise the
# same source with a replay main that runs every file of the seed corpus.
set(RIB_CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
if(REYES_FUZZ)
  add_executable(fuzz_rib fuzz_rib.cpp)
  target_compile_options(fuzz_rib PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_rib PRIVATE -fsanitize=fuzzer)
  target_link_libraries(fuzz_rib PRIVATE rib)
  # New inputs go to the first (build-tree) directory, never into the sources.
  set(RIB_FUZZ_WORK ${CMAKE_CURRENT_BINARY_DIR}/fuzz_corpus)
  file(MAKE_DIRECTORY ${RIB_FUZZ_WORK})
  add_test(NAME fuzz_rib
    COMMAND fuzz_rib -max_total_time=30 -rss_limit_mb=2048 -timeout=5
            -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/ ${RIB_FUZZ_WORK} ${RIB_CORPUS})
else()
  add_executable(fuzz_rib fuzz_rib.cpp fuzz_replay_main.cpp)
  target_link_libraries(fuzz_rib PRIVATE rib)
  add_test(NAME fuzz_rib_replay COMMAND fuzz_rib ${RIB_CORPUS})
endif()
