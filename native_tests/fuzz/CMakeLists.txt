# libFuzzer targets (preset `fuzz`: clang, GANCNMP_FUZZ=ON; the whole tree is compiled with
# -fsanitize=fuzzer-no-link,address,undefined there). Run them with run_fuzzers.sh.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "GANCNMP_FUZZ needs clang++ (libFuzzer): use `cmake --preset fuzz`")
endif()

add_library(gancnmp_fuzz_targets STATIC targets.cpp)
target_link_libraries(gancnmp_fuzz_targets PUBLIC gancnmp_core)
target_compile_options(gancnmp_fuzz_targets PRIVATE -Wall -Wextra)

set(GANCNMP_FUZZERS stroke_json stroke_floats model_file)
add_custom_target(fuzzers)
foreach(name ${GANCNMP_FUZZERS})
  add_executable(fuzz_${name} fuzz_main.cpp)
  target_compile_definitions(fuzz_${name} PRIVATE GANCNMP_FUZZ_TARGET=${name})
  target_link_libraries(fuzz_${name} PRIVATE gancnmp_fuzz_targets)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  add_dependencies(fuzzers fuzz_${name})
endforeach()

# Writes tiny valid model files (hidden width 2) for the model_file seed corpus.
add_executable(make_model_seeds make_model_seeds.cpp)
target_link_libraries(make_model_seeds PRIVATE gancnmp_core)
add_dependencies(fuzzers make_model_seeds)
