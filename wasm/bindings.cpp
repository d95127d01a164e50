// Embind registrations only; the code lives in adapters.cpp. The names here are internal:
// the page uses wasm/gancnmp.js, which wraps them (and throws Error for {error: ...}).
#include <emscripten/bind.h>

#include "adapters.hpp"

EMSCRIPTEN_BINDINGS(gancnmp) {
  using namespace emscripten;
  using gancnmp::wasm::WasmModel;

  const auto& model = class_<WasmModel>("WasmModel")
      .constructor<>()
      .function("load", &WasmModel::load)
      .function("loaded", &WasmModel::loaded)
      .function("correct", &WasmModel::correct)
      .function("complete", &WasmModel::complete)
      .function("correctGroup", &WasmModel::correct_group)
      .function("completeGroup", &WasmModel::complete_group)
      .function("latent", &WasmModel::latent)
      .function("vocabulary", &WasmModel::vocabulary)
      .function("observations", &WasmModel::observations)  // diagnostics (web/bench/)
      .function("decode", &WasmModel::decode);
#ifdef GANCNMP_WASM_TEACH
  // Only in the teaching module (gancnmp_teach_wasm, for a Web Worker): training and writing
  // model files are most of a module's size, and the page's module stays small without them.
  model.function("teach", &WasmModel::teach).function("forget", &WasmModel::forget).function("toJson", &WasmModel::to_json);
#else
  (void)model;
#endif

  function("continuesGroup", &gancnmp::wasm::continues_group);
  function("groupIsClosed", &gancnmp::wasm::group_is_closed);
  function("crossedLines", &gancnmp::wasm::crossed_lines);
  function("lineOnDrawings", &gancnmp::wasm::line_on_drawings);
  function("buildInfo", &gancnmp::wasm::build_info);
  function("loadProfile", &gancnmp::wasm::load_profile);  // diagnostics (web/bench/)
}
