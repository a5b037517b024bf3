# Speed against error (not a test): renders each benchmark scene over a grid
# of ShadingRate x PixelSamples, compares with a converged reference.
add_library(speed_vs_error_scenes generated_scenes.cpp)

add_executable(make_bench_rib make_bench_rib.cpp)
target_link_libraries(make_bench_rib PRIVATE speed_vs_error_scenes)

add_executable(speed_vs_error speed_vs_error.cpp)
target_link_libraries(speed_vs_error PRIVATE speed_vs_error_scenes reyes_imgdiff CLI11::CLI11)
target_compile_definitions(speed_vs_error PRIVATE REYES_EXE="$<TARGET_FILE:reyes_cmd>"
                                                  REYES_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(speed_vs_error reyes_cmd)
