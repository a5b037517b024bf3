# Command-line tests of the `reyes` executable.
add_test(NAME cli.check_cases COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_cases.sh $<TARGET_FILE:reyes_cmd>)
add_test(NAME cli.catrib_roundtrip
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/catrib_roundtrip.sh $<TARGET_FILE:reyes_cmd> ${CMAKE_SOURCE_DIR})
add_test(NAME cli.misc COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/misc.sh $<TARGET_FILE:reyes_cmd> ${CMAKE_SOURCE_DIR})
add_test(NAME cli.slshade COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slshade.sh $<TARGET_FILE:slshade_vm> ${CMAKE_SOURCE_DIR})
add_test(NAME cli.oiio_module COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/oiio_module.sh $<TARGET_FILE:reyes_cmd>)
add_test(NAME cli.shader_params
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/shader_params.sh $<TARGET_FILE:reyes_cmd> $<TARGET_FILE:slc>)
add_test(NAME cli.progress COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/progress.sh $<TARGET_FILE:reyes_cmd>)
add_test(NAME cli.install
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install.sh ${CMAKE_COMMAND} ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR}
                 $<TARGET_FILE:reyes_cmd>)
# Under the sanitizers (renders about 6x slower) two of the five filter and
# tiling cases run: the merge's code is the same for every case.
if(REYES_SANITIZE)
  set(TILES_MERGE_CASES quick)
endif()
add_test(NAME cli.tiles_merge COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tiles_merge.sh $<TARGET_FILE:reyes_cmd>
                                      $<TARGET_FILE:reyes_merge> ${CMAKE_SOURCE_DIR} ${TILES_MERGE_CASES})
add_test(NAME cli.later_releases
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/later_releases.sh $<TARGET_FILE:reyes_cmd> $<TARGET_FILE:imgdiff>)
