# The WebAssembly module for the web page (Emscripten only; the top-level CMakeLists adds
# this directory when EMSCRIPTEN is set). Output:
#   build/wasm/gancnmp_wasm.js + gancnmp_wasm.wasm   ES module factory createGanCnmpModule
#   build/wasm/gancnmp_teach_wasm.js + .wasm          the same with teach/forget (a Web Worker's)
#   web/wasm/{gancnmp_wasm.*, gancnmp_teach_wasm.*, gancnmp.js}   copied after each build
# Build: cmake --preset wasm && cmake --build build/wasm     (needs NODE_PATH, see below)

option(GANCNMP_WASM_SIMD "Use WASM SIMD (Eigen's SSE2 path over Emscripten's SSE emulation)" ON)
# C++ exceptions. Measured (wasm/README.md): no difference in correct()/complete() latency
# (nothing throws on the hot path); size of .wasm + .js: off 238 KB (but a bad stroke would
# abort the module), wasm 277 KB, js 331 KB. Default wasm: native WASM exception handling
# (Chrome 95, Firefox 100, Safari 15.2) - no stricter than the SIMD requirement in practice.
set(GANCNMP_WASM_EH "wasm" CACHE STRING
    "C++ exceptions in the WASM build: wasm (-fwasm-exceptions), js (-fexceptions, JS-based), off (throw aborts)")
set_property(CACHE GANCNMP_WASM_EH PROPERTY STRINGS js wasm off)

# emcc 3.1.6 (Debian) runs its JS optimiser with node and needs acorn from here.
if(NOT DEFINED ENV{NODE_PATH} AND EXISTS /usr/share/nodejs)
  message(STATUS "gancnmp wasm: NODE_PATH is not set; emcc may need NODE_PATH=/usr/share/nodejs")
endif()

# --- SIMD: applies to every target that uses Eigen (core and this module alike) -------------
# so that all translation units see the same Eigen configuration (packet types, alignment).
# Why -msse2 rather than Eigen's scalar code + -msimd128 auto-vectorisation, and why the
# compat header: see wasm/compat/eigen_wasm_simd.hpp and wasm/bench/run_simd_bench.sh.
if(GANCNMP_WASM_SIMD)
  target_compile_options(eigen_headers INTERFACE
    -msimd128 -msse2
    "SHELL:-include ${CMAKE_CURRENT_SOURCE_DIR}/compat/eigen_wasm_simd.hpp")
  # <mmintrin.h> stand-in (Emscripten has none; Eigen includes it). BEFORE: ahead of clang's.
  target_include_directories(eigen_headers BEFORE INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/compat/mmx_shim)
endif()

# --- Exceptions: the core reports bad input by throwing gancnmp::Error; the adapters catch
# it and hand the message to JS. Compile AND link flags must agree, for every object.
if(GANCNMP_WASM_EH STREQUAL "js")
  set(_gancnmp_eh -fexceptions)
elseif(GANCNMP_WASM_EH STREQUAL "wasm")
  set(_gancnmp_eh -fwasm-exceptions)
elseif(GANCNMP_WASM_EH STREQUAL "off")
  set(_gancnmp_eh "")  # Emscripten's default: throw compiles but aborts; nothing is caught
else()
  message(FATAL_ERROR "GANCNMP_WASM_EH must be js, wasm or off")
endif()
target_compile_options(gancnmp_core PUBLIC ${_gancnmp_eh})
# Code that runs once per model or per drawing, not per network step, compiled for size: the
# page's module stays under its 420 KB budget (the network and the pose search stay -O3; the
# whole core at -Os made auto-correct ten times slower in node; open_fit, the lines' and arrows'
# bent outlines, at -Os made correct() on an arrow 1.6 times slower: wasm/README.md, Size).
set(_gancnmp_for_size model_file vocabulary shapes stroke_json json_reader json_tree json_writer grouping classify
    smoothness teach training ordered_match missing_side clean_outline denoise sharp_corners)
list(TRANSFORM _gancnmp_for_size REPLACE "(.+)" "${PROJECT_SOURCE_DIR}/core/\\1.cpp")
set_source_files_properties(${_gancnmp_for_size} DIRECTORY ${PROJECT_SOURCE_DIR}/core PROPERTIES COMPILE_OPTIONS -Os)

# libc++ 13 (Emscripten 3.1.6) has no std::to_chars(float), used by core/model_file.cpp
# when writing models. See wasm/compat/libcxx_float_to_chars.hpp (a no-op on newer libc++).
target_compile_options(gancnmp_core PRIVATE
  "SHELL:-include ${CMAKE_CURRENT_SOURCE_DIR}/compat/libcxx_float_to_chars.hpp")

# Two modules from the same adapters: the page's (gancnmp_wasm: correct, complete, groups)
# and the teaching one (gancnmp_teach_wasm: the same plus teach/forget, for the Teach panel's
# Web Worker). Training is most of a module's size; the page's module stays under 420 KB
# without it.
# --- strtod through fast_float: musl's strtod is most of loadModel's time in WASM (~220 of
# ~250 ms for the shipped model's 84k weights; fast_float: ~8 ms, same values). See
# compat/fast_strtod.cpp. Needs Debian's libfast-float-dev (header only); off without it.
option(GANCNMP_WASM_FAST_STRTOD "strtod/strtof via fast_float (libfast-float-dev) in the WASM build" ON)
find_path(GANCNMP_FAST_FLOAT_DIR fast_float/fast_float.h PATHS /usr/include NO_CMAKE_FIND_ROOT_PATH)
if(GANCNMP_WASM_FAST_STRTOD AND GANCNMP_FAST_FLOAT_DIR)
  # A directory holding only a `fast_float` link (as for nlohmann): /usr/include itself must
  # never shadow Emscripten's sysroot.
  set(_gancnmp_ff_shim ${CMAKE_BINARY_DIR}/fast_float_shim)
  file(MAKE_DIRECTORY ${_gancnmp_ff_shim})
  if(NOT EXISTS ${_gancnmp_ff_shim}/fast_float)
    file(CREATE_LINK ${GANCNMP_FAST_FLOAT_DIR}/fast_float ${_gancnmp_ff_shim}/fast_float SYMBOLIC)
  endif()
  set_source_files_properties(compat/fast_strtod.cpp PROPERTIES INCLUDE_DIRECTORIES ${_gancnmp_ff_shim})
  message(STATUS "gancnmp wasm: strtod/strtof via fast_float (${GANCNMP_FAST_FLOAT_DIR})")
elseif(GANCNMP_WASM_FAST_STRTOD)
  message(STATUS "gancnmp wasm: no fast_float headers (apt-get install libfast-float-dev): "
                 "musl strtod, model loading ~220 ms slower")
endif()

# Option (OFF for side builds, e.g. measuring other flags, that must not replace the page's copy).
option(GANCNMP_WASM_COPY_TO_WEB "Copy the built module and gancnmp.js into web/wasm/" ON)
set(GANCNMP_WEB_WASM_DIR ${PROJECT_SOURCE_DIR}/web/wasm)

function(gancnmp_wasm_module name)
  add_executable(${name} adapters.cpp bindings.cpp)
  # The bindings convert a call's arguments and results once per call: for size, as the core's
  # once-per-drawing code.
  set_source_files_properties(adapters.cpp bindings.cpp PROPERTIES COMPILE_OPTIONS -Os)
  target_link_libraries(${name} PRIVATE gancnmp_core)
  if(GANCNMP_WASM_FAST_STRTOD AND GANCNMP_FAST_FLOAT_DIR)
    target_sources(${name} PRIVATE compat/fast_strtod.cpp)
    target_link_options(${name} PRIVATE -Wl,--wrap=strtod -Wl,--wrap=strtof)
  endif()
  target_compile_options(${name} PRIVATE -Wall -Wextra)
  set_target_properties(${name} PROPERTIES
    SUFFIX ".js"
    RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
  target_link_options(${name} PRIVATE
    ${_gancnmp_eh}
    --bind
    # binaryen at -Os: the code is compiled at -O3 already; -Os at link keeps the page's module
    # under its 420 KB budget (2.6 KB less than -O3) at no cost measured in node.
    -Os
    "SHELL:-s MODULARIZE=1"
    "SHELL:-s EXPORT_ES6=1"
    "SHELL:-s EXPORT_NAME=createGanCnmpModule"
    "SHELL:-s ALLOW_MEMORY_GROWTH=1"
    "SHELL:-s ENVIRONMENT=web,worker"   # node works too when given opts.wasmBinary (tests do)
    "SHELL:-s FILESYSTEM=0"             # the core does no file I/O; models come in as text
    "SHELL:-s INCOMING_MODULE_JS_API=[wasmBinary,locateFile,instantiateWasm,print,printErr,onAbort]"
  )
  if(GANCNMP_WASM_SIMD)
    target_link_options(${name} PRIVATE -msimd128)
  endif()
  # Copy the module and the JS wrapper next to the page (web/wasm/ is a build output), and
  # gancnmp.js beside the build output too, so that build/wasm/ is a complete module
  # directory on its own (the node tests and benchmark import it from there).
  add_custom_command(TARGET ${name} POST_BUILD
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/gancnmp.js ${CMAKE_BINARY_DIR}
    COMMENT "Copying gancnmp.js beside ${name}")
  if(GANCNMP_WASM_COPY_TO_WEB)
    add_custom_command(TARGET ${name} POST_BUILD
      COMMAND ${CMAKE_COMMAND} -E make_directory ${GANCNMP_WEB_WASM_DIR}
      COMMAND ${CMAKE_COMMAND} -E copy_if_different
              ${CMAKE_BINARY_DIR}/${name}.js ${CMAKE_BINARY_DIR}/${name}.wasm
              ${CMAKE_CURRENT_SOURCE_DIR}/gancnmp.js ${GANCNMP_WEB_WASM_DIR}
      COMMENT "Copying ${name} and gancnmp.js to web/wasm/")
  endif()
  # Re-run the copy when only the wrapper changed.
  set_property(TARGET ${name} APPEND PROPERTY LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gancnmp.js)
endfunction()

gancnmp_wasm_module(gancnmp_wasm)
gancnmp_wasm_module(gancnmp_teach_wasm)
target_compile_definitions(gancnmp_teach_wasm PRIVATE GANCNMP_WASM_TEACH)

# Node tests and benchmark of this build:  cmake --build build/wasm --target wasm_tests
find_program(GANCNMP_NODE node)
if(GANCNMP_NODE)
  add_custom_target(wasm_tests
    COMMAND ${CMAKE_COMMAND} -E env GANCNMP_WASM_DIR=${CMAKE_BINARY_DIR}
            ${GANCNMP_NODE} --test ${CMAKE_CURRENT_SOURCE_DIR}/tests/
    DEPENDS gancnmp_wasm gancnmp_teach_wasm
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    USES_TERMINAL
    COMMENT "node --test wasm/tests/ against ${CMAKE_BINARY_DIR}")
  add_custom_target(wasm_bench
    COMMAND ${CMAKE_COMMAND} -E env GANCNMP_WASM_DIR=${CMAKE_BINARY_DIR}
            ${GANCNMP_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/bench/correct_latency.mjs
    DEPENDS gancnmp_wasm gancnmp_teach_wasm
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    USES_TERMINAL
    COMMENT "correct() latency of ${CMAKE_BINARY_DIR}")
endif()
