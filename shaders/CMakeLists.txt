# The standard shaders: each NAME.sl is compiled to NAME.slo by the slc of
# this build, and both are installed, so an installed renderer reads the
# .slo (the shader search path takes NAME.slo before NAME.sl). slc runs in
# this folder on the bare file name, so the .slo names its source as
# "NAME.sl", not as a path of the build machine. The build tree's commands
# read the .sl files here, as before.
file(GLOB _standard RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.sl)
# libmcpp leaks small blocks inside its own calls: a sanitized slc must not
# fail the build for them (the tests suppress only those, tests/slvm/lsan_mcpp.supp).
set(_env ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=0)
set(_compiled "")
foreach(_sl IN LISTS _standard)
  get_filename_component(_name ${_sl} NAME_WE)
  set(_slo ${CMAKE_CURRENT_BINARY_DIR}/${_name}.slo)
  add_custom_command(OUTPUT ${_slo}
    COMMAND ${_env} $<TARGET_FILE:slc> -o ${_slo} ${_sl}
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
    DEPENDS slc ${CMAKE_CURRENT_SOURCE_DIR}/${_sl}
    COMMENT "slc ${_sl}"
    VERBATIM)
  list(APPEND _compiled ${_slo})
endforeach()
add_custom_target(standard_shaders ALL DEPENDS ${_compiled})
install(FILES ${_standard} ${_compiled} DESTINATION ${REYES_INSTALL_SHADER_DIR})
