# Farm tiles into one image: a library (tested in-process) and the
# reyes-merge command the farm's merge jobs run.
add_library(reyes_merge_lib merge.cpp)
target_link_libraries(reyes_merge_lib PUBLIC OpenImageIO::OpenImageIO PRIVATE hider)

add_executable(reyes_merge main.cpp)
target_link_libraries(reyes_merge PRIVATE reyes_merge_lib CLI11::CLI11)
set_target_properties(reyes_merge PROPERTIES OUTPUT_NAME reyes-merge)
