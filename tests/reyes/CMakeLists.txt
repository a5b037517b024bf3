add_executable(reyes_core_test
  bound3_test.cpp
  matrix4_test.cpp
)
target_link_libraries(reyes_core_test PRIVATE reyes_core GTest::gtest_main)
gtest_discover_tests(reyes_core_test DISCOVERY_TIMEOUT 60)

add_executable(reyes_state_test
  request_builder.cpp
  camera_test.cpp
  context_robustness_test.cpp
  context_test.cpp
  options_test.cpp
  rib_integration_test.cpp
  shader_params_test.cpp
  later_releases_test.cpp
  not_rendered_test.cpp
  unknown_options_test.cpp
)
target_link_libraries(reyes_state_test PRIVATE reyes_state slvm_compiler GTest::gtest_main)
# The random-request test makes maps (Make*) through the OpenImageIO module;
# loaded into this process (which also links libmcpp) it makes clang 14's
# LeakSanitizer crash at exit scanning a dynamic TLS block ("Tracer caught
# signal 11"). The graphics state needs no module: without one, Make* is an
# error that names it, which is what the robustness test exercises.
gtest_discover_tests(reyes_state_test DISCOVERY_TIMEOUT 60
                     PROPERTIES ENVIRONMENT "REYES_OIIO_MODULE=${CMAKE_CURRENT_BINARY_DIR}/no_oiio_module.so")
