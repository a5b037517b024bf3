# OpenImageIO, loaded on demand. The module reyes_oiio holds every use of
# OpenImageIO by the renderer (oiio/module.h); it is written beside the
# executables, and reyes_oiio_loader opens it the first time a render needs
# it, so that neither the renderer nor the libraries the tests link depend
# on OpenImageIO's ~250 shared libraries.
add_library(reyes_oiio MODULE
  make_texture.cpp
  module.cpp
  texture_cache.cpp
)
set_target_properties(reyes_oiio PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
target_link_libraries(reyes_oiio PRIVATE OpenImageIO::OpenImageIO OpenImageIO::OpenImageIO_Util)

add_library(reyes_oiio_loader STATIC loader.cpp)
target_compile_definitions(reyes_oiio_loader PRIVATE
  REYES_OIIO_MODULE_FILE="$<TARGET_FILE_NAME:reyes_oiio>"
  REYES_MODULE_FROM_BIN="${REYES_MODULE_FROM_BIN}"
  REYES_OIIO_MODULE_BUILD_PATH="$<TARGET_FILE:reyes_oiio>")
target_link_libraries(reyes_oiio_loader PRIVATE ${CMAKE_DL_LIBS})
# Whatever links the loader gets the module built too.
add_dependencies(reyes_oiio_loader reyes_oiio)
