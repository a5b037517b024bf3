# The primitive families: bound, split and dice into reyes::Grid.
add_library(primitives
  basis.cpp
  curves.cpp
  nurbs.cpp
  nurbs_basis.cpp
  parametric.cpp
  patches.cpp
  points.cpp
  polygons.cpp
  primitive.cpp
  primvars.cpp
  quadrics.cpp
  subdivision.cpp
  triangulate.cpp
  trim.cpp
)
target_link_libraries(primitives PUBLIC reyes_core rib)
# SubdivisionMesh through OpenSubdiv's Far (the CPU library holds it).
target_include_directories(primitives PRIVATE ${OPENSUBDIV_INCLUDE_DIR})
target_link_libraries(primitives PRIVATE ${OPENSUBDIV_CPU_LIBRARY})

if(REYES_FUZZ)
  # Coverage feedback for the renderer's fuzz target (tests/pipeline/fuzz_render.cpp).
  target_compile_options(primitives PRIVATE -fsanitize=fuzzer-no-link)
endif()
