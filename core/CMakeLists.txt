# The GAN-CNMP core: numerics, stroke geometry, model files. No file or console I/O.
add_library(gancnmp_core STATIC
  geometry.cpp
  denoise.cpp
  canonical.cpp
  vocabulary.cpp
  pose.cpp
  missing_side.cpp
  open_fit.cpp
  sharp_corners.cpp
  shapes.cpp
  cnmp.cpp
  cnmp_inference.cpp
  sparse_product.cpp
  cnmp_exact_inference.cpp
  exact_sparse_product.cpp
  discriminator.cpp
  training.cpp
  model.cpp
  model_file.cpp
  ordered_match.cpp
  shape_ops.cpp
  completion_fit.cpp
  grouping.cpp
  json_reader.cpp
  json_tree.cpp
  json_writer.cpp
  stroke_json.cpp
  classify.cpp
  smoothness.cpp
  clean_outline.cpp
  teach.cpp
)
target_include_directories(gancnmp_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gancnmp_core PUBLIC eigen_headers nlohmann_headers)
target_compile_options(gancnmp_core PRIVATE -Wall -Wextra)
