find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(gancnmp_tests
  gradient_test.cpp
  cnmp_inference_test.cpp
  exact_inference_test.cpp
  optimizer_test.cpp
  geometry_test.cpp
  ordered_match_test.cpp
  vocabulary_test.cpp
  pose_test.cpp
  missing_side_test.cpp
  open_fit_test.cpp
  smoothness_test.cpp
  clean_outline_test.cpp
  sharp_corners_test.cpp
  model_file_test.cpp
  bad_input_test.cpp
  json_lines_test.cpp
  json_tree_test.cpp
  grouping_test.cpp
  trained_model_test.cpp
  limits_test.cpp
  train_resume_test.cpp
  teach_test.cpp
  fuzz_regression_test.cpp
  perturbations_test.cpp
  written_marks_test.cpp
  fuzz/targets.cpp
)
target_link_libraries(gancnmp_tests PRIVATE gancnmp_results gancnmp_core GTest::gtest GTest::gtest_main)
target_include_directories(gancnmp_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(gancnmp_tests PRIVATE GANCNMP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                 GANCNMP_CLI="$<TARGET_FILE:gancnmp>")
add_dependencies(gancnmp_tests gancnmp)  # limits_test and train_resume_test run the CLI
gtest_discover_tests(gancnmp_tests DISCOVERY_TIMEOUT 60)
