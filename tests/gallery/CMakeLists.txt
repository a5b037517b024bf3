# The displacement/bump gallery (scenes/gallery): its shaders compile, and
# true displacement and bump mapping do what they should to coverage,
# shading and the displacement bound.
add_test(NAME gallery.shaders_compile
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/compile.sh $<TARGET_FILE:slc> ${CMAKE_SOURCE_DIR})
add_test(NAME gallery.displace_vs_bump
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/displace_vs_bump.sh $<TARGET_FILE:reyes_cmd> ${CMAKE_SOURCE_DIR})
add_test(NAME gallery.bound
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bound.sh $<TARGET_FILE:reyes_cmd> ${CMAKE_SOURCE_DIR})
add_test(NAME gallery.default_scene
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/default_scene.sh $<TARGET_FILE:reyes_cmd> ${CMAKE_SOURCE_DIR})
