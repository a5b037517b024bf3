# Numerical stability on hard cases (README.md here): degenerate points,
# grazing views, scale, the eye plane, displacement, non-finite shading,
# sub-pixel primitives and tiny shading rates, rendered in-process.
add_executable(stability_test
  degenerate_test.cpp
  nonfinite_test.cpp
  scale_test.cpp
  eyeplane_test.cpp
  displacement_test.cpp
  subpixel_test.cpp
)
target_link_libraries(stability_test PRIVATE pipeline_test_render primitives GTest::gtest_main)
gtest_discover_tests(stability_test DISCOVERY_TIMEOUT 60)
