# Reference images: closed-form references for the analytic scenes (and the
# bounds the renderer's sampling allows), and a convergence check of rendered
# references.
add_library(reyes_reference analytic_reference.cpp analytic_scenes.cpp)

add_executable(make_reference make_reference.cpp)
target_link_libraries(make_reference PRIVATE reyes_reference OpenImageIO::OpenImageIO)

add_executable(reference_test analytic_test.cpp converged_test.cpp)
target_link_libraries(reference_test PRIVATE reyes_reference reyes_imgdiff GTest::gtest_main)
target_compile_definitions(reference_test PRIVATE REYES_EXE="$<TARGET_FILE:reyes_cmd>"
                                                  REYES_SHADER_DIR="${CMAKE_SOURCE_DIR}/shaders"
                                                  REYES_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(reference_test reyes_cmd)
gtest_discover_tests(reference_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
