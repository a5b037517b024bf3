# The stochastic hider: sampling, visibility, pixel filters, displays.
add_library(hider
  bucket.cpp
  display.cpp
  filter.cpp
  frame.cpp
  hider.cpp
  png_file.cpp
  sampler.cpp
  shaded_grid.cpp
  tiff_file.cpp
)
target_link_libraries(hider
  PUBLIC reyes_core
  PRIVATE OpenEXR::OpenEXR Imath::Imath TIFF::TIFF PNG::PNG TBB::tbb)


if(REYES_FUZZ)
  # Coverage feedback for the renderer's fuzz target (tests/pipeline/fuzz_render.cpp).
  target_compile_options(hider PRIVATE -fsanitize=fuzzer-no-link)
endif()
