find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(gancnmp_tests
  gradient_test.cpp
  optimizer_test.cpp
  geometry_test.cpp
  model_file_test.cpp
  bad_input_test.cpp
  grouping_test.cpp
  trained_model_test.cpp
)
target_link_libraries(gancnmp_tests PRIVATE gancnmp_core GTest::gtest GTest::gtest_main)
target_compile_definitions(gancnmp_tests PRIVATE GANCNMP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(gancnmp_tests DISCOVERY_TIMEOUT 60)
