# Core math and types shared by primitives/, hider/ and the pipeline.
add_library(reyes_core
  core/bound3.cpp
  core/matrix4.cpp
  core/space_table.cpp
)
target_link_libraries(reyes_core PUBLIC glm::glm)

# The graphics state: options, attributes, camera, scene records, Context.
add_library(reyes_state
  attributes.cpp
  camera.cpp
  conditional.cpp
  context.cpp
  known_options.cpp
  make_texture.cpp
  options.cpp
  scene.cpp
  shader_params.cpp
  user_params.cpp
)
target_link_libraries(reyes_state PUBLIC reyes_core rib PRIVATE primitives slvm_texture slvm_compiler)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/pipeline/CMakeLists.txt)
  add_subdirectory(pipeline)
endif()

add_executable(reyes_cmd main.cpp)
set_target_properties(reyes_cmd PROPERTIES OUTPUT_NAME reyes)
target_link_libraries(reyes_cmd PRIVATE reyes_state rib slvm_compiler CLI11::CLI11 TBB::tbb)
if(TARGET reyes_pipeline)
  target_link_libraries(reyes_cmd PRIVATE reyes_pipeline)
  target_compile_definitions(reyes_cmd PRIVATE REYES_HAVE_PIPELINE=1)
endif()
target_compile_definitions(reyes_cmd PRIVATE REYES_VERSION="${PROJECT_VERSION}")

if(REYES_FUZZ)
  # Coverage feedback for the renderer's fuzz target (tests/pipeline/fuzz_render.cpp).
  target_compile_options(reyes_state PRIVATE -fsanitize=fuzzer-no-link)
endif()
