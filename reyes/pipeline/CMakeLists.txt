# The Reyes pipeline: bound, cull, split, dice, shade, and bucketed hiding.
add_library(reyes_pipeline
  aov.cpp
  dicing.cpp
  frame_setup.cpp
  grid_cull.cpp
  pipeline.cpp
  shade.cpp
  shading.cpp
)
target_link_libraries(reyes_pipeline PUBLIC reyes_state reyes_core primitives hider rib slvm_vm slvm_texture
                      PRIVATE slvm_compiler TBB::tbb)

if(REYES_FUZZ)
  # Coverage feedback for the renderer's fuzz target (tests/pipeline/fuzz_render.cpp).
  target_compile_options(reyes_pipeline PRIVATE -fsanitize=fuzzer-no-link)
endif()
