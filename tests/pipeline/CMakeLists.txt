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

add_executable(pipeline_shading_test shading_test.cpp)
target_link_libraries(pipeline_shading_test PRIVATE pipeline_test_render GTest::gtest_main)
gtest_discover_tests(pipeline_shading_test DISCOVERY_TIMEOUT 60)

add_executable(pipeline_occlusion_test occlusion_test.cpp)
target_link_libraries(pipeline_occlusion_test PRIVATE pipeline_test_render GTest::gtest_main)
gtest_discover_tests(pipeline_occlusion_test DISCOVERY_TIMEOUT 60)

add_test(NAME pipeline.stats_profile
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/stats_profile.sh $<TARGET_FILE:reyes_cmd> ${CMAKE_SOURCE_DIR})

# OpenImageIO is loaded only by renders that need it. Links no OpenImageIO
# itself, so that /proc/self/maps shows what the renderer loaded.
add_executable(oiio_module_test oiio_module_test.cpp)
target_link_libraries(oiio_module_test PRIVATE pipeline_test_render reyes_oiio_loader GTest::gtest_main)
gtest_discover_tests(oiio_module_test DISCOVERY_TIMEOUT 60)
