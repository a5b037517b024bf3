# Unit tests of the primitive families and the grid.
add_executable(primitives_tests
  curves_points_test.cpp
  grid_test.cpp
  nurbs_test.cpp
  quadrics_test.cpp
  patches_test.cpp
  polygons_test.cpp
  primvars_test.cpp
  subdivision_test.cpp
)
target_link_libraries(primitives_tests PRIVATE primitives GTest::gtest_main)
gtest_discover_tests(primitives_tests DISCOVERY_TIMEOUT 60)
