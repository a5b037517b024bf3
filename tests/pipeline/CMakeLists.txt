# In-process rendering (RIB string -> image buffer), shared with tests/stability.
add_library(pipeline_test_render STATIC render_rib.cpp)
target_link_libraries(pipeline_test_render PUBLIC reyes_pipeline reyes_state rib TBB::tbb GTest::gtest)
target_compile_definitions(pipeline_test_render PRIVATE REYES_SHADER_DIR="${CMAKE_SOURCE_DIR}/shaders")

add_executable(pipeline_test pipeline_test.cpp)
target_link_libraries(pipeline_test PRIVATE pipeline_test_render GTest::gtest_main)
gtest_discover_tests(pipeline_test DISCOVERY_TIMEOUT 60)

add_executable(pipeline_eye_plane_test eye_plane_test.cpp)
target_link_libraries(pipeline_eye_plane_test PRIVATE pipeline_test_render GTest::gtest_main)
gtest_discover_tests(pipeline_eye_plane_test DISCOVERY_TIMEOUT 60)

add_executable(pipeline_extreme_numbers_test extreme_numbers_test.cpp)
target_link_libraries(pipeline_extreme_numbers_test PRIVATE pipeline_test_render GTest::gtest_main)
gtest_discover_tests(pipeline_extreme_numbers_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

add_executable(pipeline_shading_test shading_test.cpp)
target_link_libraries(pipeline_shading_test PRIVATE pipeline_test_render GTest::gtest_main)
gtest_discover_tests(pipeline_shading_test DISCOVERY_TIMEOUT 60)

add_executable(pipeline_subdivision_test subdivision_test.cpp)
target_link_libraries(pipeline_subdivision_test PRIVATE pipeline_test_render GTest::gtest_main)
gtest_discover_tests(pipeline_subdivision_test DISCOVERY_TIMEOUT 60)

add_executable(pipeline_curves_points_test curves_points_test.cpp)
target_link_libraries(pipeline_curves_points_test PRIVATE pipeline_test_render GTest::gtest_main)
gtest_discover_tests(pipeline_curves_points_test DISCOVERY_TIMEOUT 60)
add_executable(pipeline_nurbs_test nurbs_test.cpp)
target_link_libraries(pipeline_nurbs_test PRIVATE pipeline_test_render GTest::gtest_main)
gtest_discover_tests(pipeline_nurbs_test DISCOVERY_TIMEOUT 60)

add_executable(pipeline_motion_test motion_test.cpp)
target_link_libraries(pipeline_motion_test PRIVATE pipeline_test_render GTest::gtest_main)
gtest_discover_tests(pipeline_motion_test DISCOVERY_TIMEOUT 60)

add_executable(pipeline_tiles_test tiles_test.cpp)
target_link_libraries(pipeline_tiles_test PRIVATE pipeline_test_render GTest::gtest_main)
target_compile_definitions(pipeline_tiles_test PRIVATE REYES_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(pipeline_tiles_test DISCOVERY_TIMEOUT 60)

add_executable(pipeline_occlusion_test occlusion_test.cpp)
target_link_libraries(pipeline_occlusion_test PRIVATE pipeline_test_render GTest::gtest_main)
gtest_discover_tests(pipeline_occlusion_test DISCOVERY_TIMEOUT 60)

add_test(NAME pipeline.stats_profile
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/stats_profile.sh $<TARGET_FILE:reyes_cmd> ${CMAKE_SOURCE_DIR})
add_test(NAME pipeline.profile_hints_scene
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/profile_hints_scene.sh $<TARGET_FILE:reyes_cmd> $<TARGET_FILE:slc>
                 $<TARGET_FILE:imgdiff> ${CMAKE_SOURCE_DIR})
# The HTML profile report in headless Chromium (fails when chromium is missing).
add_test(NAME pipeline.profile_report
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/profile_report.sh $<TARGET_FILE:reyes_cmd> ${CMAKE_SOURCE_DIR})
set_tests_properties(pipeline.profile_report PROPERTIES TIMEOUT 300)

# OpenImageIO is loaded only by renders that need it. Links no OpenImageIO
# itself (libtiff and libpng read the TIFF and PNG back), so that
# /proc/self/maps shows what the renderer loaded.
add_executable(oiio_module_test oiio_module_test.cpp)
target_link_libraries(oiio_module_test PRIVATE pipeline_test_render reyes_oiio_loader TIFF::TIFF PNG::PNG
                      GTest::gtest_main)
gtest_discover_tests(oiio_module_test DISCOVERY_TIMEOUT 60)

# The renderer's fuzz target: RIB parsed and rendered (small images, nothing
# written). The time limit is per input; a render that ends is slow under an
# unoptimised sanitizer build (the seed corpus' spiked patch takes ~5 s
# there, 0.07 s in a release build), a hang never ends. A libFuzzer binary with REYES_FUZZ (clang), otherwise the same
# source with the replay main of tests/rib, run over the seed corpus.
set(RENDER_CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/render_corpus)
if(REYES_FUZZ)
  add_executable(fuzz_render fuzz_render.cpp)
  target_compile_options(fuzz_render PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_render PRIVATE -fsanitize=fuzzer)
  set(RENDER_FUZZ_WORK ${CMAKE_CURRENT_BINARY_DIR}/fuzz_render_corpus)
  file(MAKE_DIRECTORY ${RENDER_FUZZ_WORK})
  add_test(NAME fuzz_render
    COMMAND fuzz_render -max_total_time=90 -rss_limit_mb=2048 -timeout=60
            -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/ ${RENDER_FUZZ_WORK} ${RENDER_CORPUS})
else()
  add_executable(fuzz_render fuzz_render.cpp ${CMAKE_SOURCE_DIR}/tests/rib/fuzz_replay_main.cpp)
  add_test(NAME fuzz_render_replay COMMAND fuzz_render ${RENDER_CORPUS})
  set_tests_properties(fuzz_render_replay PROPERTIES TIMEOUT 120)
endif()
target_link_libraries(fuzz_render PRIVATE reyes_pipeline reyes_state rib TBB::tbb)
target_compile_definitions(fuzz_render PRIVATE REYES_SHADER_DIR="${CMAKE_SOURCE_DIR}/shaders")
