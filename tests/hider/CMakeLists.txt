add_executable(hider_test
  blur_test.cpp
  composite_test.cpp
  coverage_test.cpp
  display_test.cpp
  fast_paths_test.cpp
  filter_test.cpp
  frame_test.cpp
  image_files.cpp
  points_test.cpp
  quantize_test.cpp
  reference_hider_test.cpp
  resolve_exact_test.cpp
  sampler_test.cpp
  test_scenes.cpp
  watertight_test.cpp
)
target_link_libraries(hider_test PRIVATE hider OpenImageIO::OpenImageIO OpenEXR::OpenEXR GTest::gtest_main)
gtest_discover_tests(hider_test DISCOVERY_TIMEOUT 60)

# From RIB through the pipeline to files read back with OpenImageIO.
add_executable(hider_render_test aov_render_test.cpp image_files.cpp)
target_link_libraries(hider_render_test PRIVATE reyes_pipeline reyes_state rib TBB::tbb
                      OpenImageIO::OpenImageIO GTest::gtest_main)
target_compile_definitions(hider_render_test PRIVATE REYES_SHADER_DIR="${CMAKE_SOURCE_DIR}/shaders")
gtest_discover_tests(hider_render_test DISCOVERY_TIMEOUT 60)

# Ctrl-C (SIGINT) during a render of the reyes command.
add_test(NAME hider.interrupt
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/interrupt.sh $<TARGET_FILE:reyes_cmd> oiiotool)
