# The stochastic hider: sampling, visibility, pixel filters, displays.
add_library(hider
  bucket.cpp
  bucket_blur.cpp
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

# The bucket's sampling and filtering loops at -O3 in optimised builds
# (inlining and unrolling there: the hider's sampling benchmarks 7-15%
# faster); FP semantics as at -O2 (no -ffast-math, no -march), so images
# are bit-identical.
set_source_files_properties(bucket.cpp bucket_blur.cpp PROPERTIES
  COMPILE_OPTIONS "$<$<OR:$<CONFIG:Release>,$<CONFIG:RelWithDebInfo>>:-O3>")
