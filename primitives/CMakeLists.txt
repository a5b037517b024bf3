# The primitive families: bound, split and dice into reyes::Grid.
add_library(primitives
  basis.cpp
  parametric.cpp
  patches.cpp
  polygons.cpp
  primitive.cpp
  primvars.cpp
  quadrics.cpp
  triangulate.cpp
)
target_link_libraries(primitives PUBLIC reyes_core rib)

if(REYES_FUZZ)
  # Coverage feedback for the renderer's fuzz target (tests/pipeline/fuzz_render.cpp).
  target_compile_options(primitives PRIVATE -fsanitize=fuzzer-no-link)
endif()
