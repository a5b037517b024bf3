# Image comparison: a library (used by tests and bench/speed_vs_error) and
# the imgdiff command.
add_library(reyes_imgdiff imgdiff.cpp)
target_link_libraries(reyes_imgdiff PUBLIC OpenImageIO::OpenImageIO)

add_executable(imgdiff main.cpp)
target_link_libraries(imgdiff PRIVATE reyes_imgdiff CLI11::CLI11)
