cmake_minimum_required(VERSION 3.25)
project(reyes VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()

option(REYES_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(REYES_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
option(REYES_BUILD_TESTS "Build the tests" ON)
option(REYES_BUILD_BENCH "Build the benchmarks" ON)

add_compile_options(-Wall -Wextra)
if(REYES_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)
find_package(ZLIB REQUIRED)
find_package(TBB REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(glm CONFIG REQUIRED)
find_package(Imath CONFIG REQUIRED)
find_package(OpenEXR CONFIG REQUIRED)
find_package(TIFF REQUIRED)  # the TIFF displays (hider/)
find_package(PNG REQUIRED)   # the PNG displays (hider/)
find_package(OpenImageIO CONFIG REQUIRED)
# Debian's OpenImageIO package names /usr/include/opencv4 among its include
# directories without depending on OpenCV; drop include directories that do
# not exist so that the generate step does not fail.
get_target_property(_oiioIncludes OpenImageIO::OpenImageIO INTERFACE_INCLUDE_DIRECTORIES)
if(_oiioIncludes)
  set(_oiioExisting "")
  foreach(_dir IN LISTS _oiioIncludes)
    if(EXISTS "${_dir}")
      list(APPEND _oiioExisting "${_dir}")
    endif()
  endforeach()
  set_property(TARGET OpenImageIO::OpenImageIO PROPERTY INTERFACE_INCLUDE_DIRECTORIES "${_oiioExisting}")
endif()
find_path(MCPP_INCLUDE_DIR mcpp_lib.h REQUIRED)
find_library(MCPP_LIBRARY mcpp REQUIRED)
find_path(OPENSUBDIV_INCLUDE_DIR opensubdiv/version.h REQUIRED)
find_library(OPENSUBDIV_CPU_LIBRARY osdCPU REQUIRED)

# Every target sees the tree root, so includes read "rib/lexer.h".
include_directories(${CMAKE_SOURCE_DIR})

# The installed tree (cmake --install build --prefix DIR): the commands in
# DIR/bin, the OpenImageIO module in DIR/lib/reyes, the standard shaders (.sl
# and compiled .slo) in DIR/share/reyes/shaders. The commands find the
# module and the shaders relative to their own location, so the tree may be
# moved; without them (in the build tree) they use the build's paths.
set(REYES_INSTALL_BIN_DIR bin)
set(REYES_INSTALL_MODULE_DIR lib/reyes)
set(REYES_INSTALL_SHADER_DIR share/reyes/shaders)
file(RELATIVE_PATH REYES_MODULE_FROM_BIN /${REYES_INSTALL_BIN_DIR} /${REYES_INSTALL_MODULE_DIR})
file(RELATIVE_PATH REYES_SHADERS_FROM_BIN /${REYES_INSTALL_BIN_DIR} /${REYES_INSTALL_SHADER_DIR})

add_subdirectory(rib)
add_subdirectory(slvm)
# The SIMD interpreter has its own folder and CMake file.
if(EXISTS ${CMAKE_SOURCE_DIR}/slvm/vm/CMakeLists.txt)
  add_subdirectory(slvm/vm)
endif()
# OpenImageIO, in a module loaded on first use (oiio/module.h).
add_subdirectory(oiio)
# Texture, environment and shadow maps through OpenImageIO.
add_subdirectory(slvm/texture)
add_subdirectory(reyes)
add_subdirectory(primitives)
add_subdirectory(hider)
add_subdirectory(tools/imgdiff)
add_subdirectory(tools/merge)
# The standard shaders, compiled by the slc just built, for the install.
add_subdirectory(shaders)

install(TARGETS reyes_cmd slc slshade_vm imgdiff reyes_merge RUNTIME DESTINATION ${REYES_INSTALL_BIN_DIR})
# reyes-farm (Python) finds reyes and reyes-merge next to itself: copied into
# build/bin (again whenever it changes) and installed beside them.
configure_file(scripts/reyes-farm ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/reyes-farm COPYONLY)
install(PROGRAMS scripts/reyes-farm DESTINATION ${REYES_INSTALL_BIN_DIR})
install(TARGETS reyes_oiio LIBRARY DESTINATION ${REYES_INSTALL_MODULE_DIR})

if(REYES_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(REYES_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
