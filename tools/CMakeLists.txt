add_executable(gancnmp
  main.cpp
  atomic_file.cpp
  cmd_train.cpp
  cmd_shapes.cpp
  cmd_eval.cpp
  cmd_bench.cpp
  cmd_figure.cpp
  cmd_scaling.cpp
  cmd_realeval.cpp
  cmd_measure.cpp
  cmd_report.cpp
  cmd_teach.cpp
  cmd_fewshot.cpp
)
target_link_libraries(gancnmp PRIVATE gancnmp_core)
target_compile_options(gancnmp PRIVATE -Wall -Wextra)
