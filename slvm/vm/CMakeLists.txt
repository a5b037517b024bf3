# slvm/vm: the SIMD shading interpreter, its built-in library and slshade.
# Depends only on the compiled-program format (and the compiler for slshade).

add_library(slvm_vm STATIC
  builtins_color.cpp
  builtins_derivatives.cpp
  builtins_geometry.cpp
  builtins_math.cpp
  builtins_noise.cpp
  builtins_query.cpp
  builtins_shading.cpp
  builtins_string.cpp
  builtins_texture.cpp
  derivatives.cpp
  interpreter.cpp
  lights.cpp
  noise.cpp
  profile.cpp
  renderer_services.cpp
  shader.cpp
  shading_grid.cpp
  vmmath.cpp
)
target_include_directories(slvm_vm PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(slvm_vm PUBLIC slvm_program)

# slshade: run one shader on a synthetic grid.
add_executable(slshade_vm slshade.cpp)
set_target_properties(slshade_vm PROPERTIES OUTPUT_NAME slshade)
target_link_libraries(slshade_vm PRIVATE slvm_vm slvm_texture slvm_compiler CLI11::CLI11)
