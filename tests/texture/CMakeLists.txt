add_executable(texture_tests texture_test.cpp ${CMAKE_SOURCE_DIR}/tests/hider/image_files.cpp)
target_link_libraries(texture_tests PRIVATE slvm_texture slvm_vm slvm_compiler OpenImageIO::OpenImageIO
                      OpenImageIO::OpenImageIO_Util GTest::gtest_main)
target_compile_definitions(texture_tests PRIVATE REYES_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(texture_tests DISCOVERY_TIMEOUT 60)

add_executable(texture_render_tests render_test.cpp ${CMAKE_SOURCE_DIR}/tests/hider/image_files.cpp)
target_link_libraries(texture_render_tests PRIVATE pipeline_test_render OpenImageIO::OpenImageIO
                      OpenImageIO::OpenImageIO_Util GTest::gtest_main)
target_compile_definitions(texture_render_tests PRIVATE REYES_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(texture_render_tests DISCOVERY_TIMEOUT 60)
