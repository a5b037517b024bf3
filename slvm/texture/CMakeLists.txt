# slvm/texture: texture, environment and shadow lookups and the making of
# texture files, through the OpenImageIO module (oiio/), loaded on first use.
# Depends on the interpreter's RendererServices interface only.
add_library(slvm_texture STATIC
  make_texture.cpp
  texture_system.cpp
)
target_include_directories(slvm_texture PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(slvm_texture PUBLIC slvm_vm PRIVATE reyes_oiio_loader)
