cmake_minimum_required(VERSION 3.20)
project(gancnmp VERSION 0.1.0 LANGUAGES CXX)

# One tree, two targets: natively we build the training tools and the unit tests;
# under Emscripten (EMSCRIPTEN is set by emcmake / the `wasm` preset) we build the
# WebAssembly module for the web page. The numerics in core/ are shared by both.

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(GANCNMP_NATIVE_ARCH "Tune native builds for this machine's CPU (-march=native)" ON)
option(GANCNMP_BUILD_TESTS "Build the GoogleTest unit tests (native only)" ON)
option(GANCNMP_FUZZ "Build the libFuzzer targets (needs clang)" OFF)

if(EMSCRIPTEN)
  # Debian's Eigen lives in /usr/include/eigen3, which Emscripten's sysroot does not search.
  set(EIGEN3_INCLUDE_DIR /usr/include/eigen3 CACHE PATH "Eigen headers")
  # nlohmann-json: a directory holding only a `nlohmann` link, so that /usr/include itself
  # (glibc headers) never shadows Emscripten's sysroot.
  set(GANCNMP_NLOHMANN_SHIM ${CMAKE_BINARY_DIR}/nlohmann_shim)
  file(MAKE_DIRECTORY ${GANCNMP_NLOHMANN_SHIM})
  if(NOT EXISTS ${GANCNMP_NLOHMANN_SHIM}/nlohmann)
    file(CREATE_LINK /usr/include/nlohmann ${GANCNMP_NLOHMANN_SHIM}/nlohmann SYMBOLIC)
  endif()
  add_library(eigen_headers INTERFACE)
  target_include_directories(eigen_headers SYSTEM INTERFACE ${EIGEN3_INCLUDE_DIR})
  add_library(nlohmann_headers INTERFACE)
  target_include_directories(nlohmann_headers SYSTEM INTERFACE ${GANCNMP_NLOHMANN_SHIM})
else()
  find_package(Eigen3 3.3 REQUIRED NO_MODULE)
  find_package(nlohmann_json 3.2 REQUIRED)
  add_library(eigen_headers INTERFACE)
  target_link_libraries(eigen_headers INTERFACE Eigen3::Eigen)
  add_library(nlohmann_headers INTERFACE)
  target_link_libraries(nlohmann_headers INTERFACE nlohmann_json::nlohmann_json)
  if(GANCNMP_NATIVE_ARCH AND NOT GANCNMP_FUZZ)
    include(CheckCXXCompilerFlag)
    check_cxx_compiler_flag(-march=native GANCNMP_HAS_MARCH_NATIVE)
    if(GANCNMP_HAS_MARCH_NATIVE)
      add_compile_options(-march=native)
    endif()
  endif()
endif()

# GCC 12 reports "may be used uninitialized" inside its own AVX-512 intrinsics headers when
# Eigen uses them: noise that would bury real warnings.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_compile_options(-Wno-maybe-uninitialized)
endif()

add_subdirectory(core)

if(EMSCRIPTEN)
  add_subdirectory(wasm)
else()
  add_subdirectory(tools)
  if(GANCNMP_BUILD_TESTS)
    enable_testing()
    add_subdirectory(native_tests)
  endif()
  if(GANCNMP_FUZZ)
    add_subdirectory(native_tests/fuzz)
  endif()
endif()
