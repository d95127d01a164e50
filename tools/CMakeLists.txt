# The results pipeline's parts that the tests check directly.
add_library(gancnmp_results STATIC
  perturbations.cpp
  perturbed_eval.cpp
  written_marks.cpp
)
target_link_libraries(gancnmp_results PUBLIC gancnmp_core nlohmann_headers)
target_include_directories(gancnmp_results PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(gancnmp_results PRIVATE -Wall -Wextra)

add_executable(gancnmp
  main.cpp
  atomic_file.cpp
  cmd_train.cpp
  cmd_shapes.cpp
  answer_lines.cpp
  cmd_eval.cpp
  cmd_bench.cpp
  cmd_figure.cpp
  cmd_scaling.cpp
  cmd_realeval.cpp
  cmd_measure.cpp
  cmd_report.cpp
  cmd_teach.cpp
  cmd_fewshot.cpp
  child_process.cpp
  torch_reference.cpp
)
find_package(Threads REQUIRED)  # gancnmp correct|complete|group|latent --jobs
target_link_libraries(gancnmp PRIVATE gancnmp_results gancnmp_core Threads::Threads)
target_compile_options(gancnmp PRIVATE -Wall -Wextra)

# The PyTorch reference's bench script (gancnmp bench --torch), carried inside the binary so that
# the bench runs from any build directory; edits to the script re-run this step.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/torch_reference_bench.py GANCNMP_TORCH_BENCH_PY)
configure_file(torch_reference_bench.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/torch_reference_bench.hpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS torch_reference_bench.py)
target_include_directories(gancnmp PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
