#include "model_file.hpp"

#include <charconv>
#include <cstdint>
#include <cstring>
#include <cmath>
#include <cstdlib>
#include <optional>
#include <string_view>

#include <nlohmann/json.hpp>

#include "errors.hpp"
#include "json_tree.hpp"

namespace gancnmp {

using nlohmann::json;

namespace {

const char* kFormat = "gan-cnmp-model";

// Shortest decimal that reads back as the same float, so files stay small and exact.
double shortest(float v) {
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  *res.ptr = '\0';
  return std::strtod(buf, nullptr);
}

// Weights are written as their float32 bytes, little-endian, in base64: exact, a third of the
// decimal text, and read without parsing a number each (the page loads a taught model while the
// person draws: the decimal file's 84,000 numbers were most of a 60-90 ms task there).
// read_floats reads both forms, so files written before load as they did.
constexpr char kBase64[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

json floats(const float* p, std::size_t n, WeightText as) {
  if (as == WeightText::numbers) {
    json a = json::array();
    for (std::size_t i = 0; i < n; ++i) a.push_back(shortest(p[i]));
    return a;
  }
  std::string bytes(4 * n, '\0');
  for (std::size_t i = 0; i < n; ++i) {
    std::uint32_t u;
    std::memcpy(&u, &p[i], 4);
    for (int b = 0; b < 4; ++b) bytes[4 * i + b] = static_cast<char>(u >> (8 * b) & 0xFF);
  }
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::size_t left = bytes.size() - i;
    std::uint32_t v = std::uint32_t(static_cast<unsigned char>(bytes[i])) << 16;
    if (left > 1) v |= std::uint32_t(static_cast<unsigned char>(bytes[i + 1])) << 8;
    if (left > 2) v |= std::uint32_t(static_cast<unsigned char>(bytes[i + 2]));
    out += kBase64[v >> 18 & 63];
    out += kBase64[v >> 12 & 63];
    out += left > 1 ? kBase64[v >> 6 & 63] : '=';
    out += left > 2 ? kBase64[v & 63] : '=';
  }
  return out;
}

json layers_json(const std::vector<float>& params, const std::vector<DenseLayout>& layers, WeightText as) {
  json out = json::array();
  for (const DenseLayout& l : layers) {
    const float* base = params.data() + l.offset;
    out.push_back({{"in", l.in}, {"out", l.out}, {"W", floats(base, std::size_t(l.in) * l.out, as)},
                   {"b", floats(base + std::size_t(l.in) * l.out, l.out, as)}});
  }
  return out;
}

std::vector<int> widths(const std::vector<DenseLayout>& layers) {
  std::vector<int> w{layers.front().in};
  for (const DenseLayout& l : layers) w.push_back(l.out);
  return w;
}

json adam_json(const Adam<float>& a, WeightText as) {
  return {{"t", a.t}, {"m", floats(a.m.data(), a.m.size(), as)}, {"v", floats(a.v.data(), a.v.size(), as)}};
}

json polyline_json(const Polyline& p) {
  json a = json::array();
  for (const Point2& q : p) a.push_back({q.x, q.y});
  return a;
}

json vocabulary_json(const Vocabulary& v) {
  json out = json::array();
  for (const ShapeSpec& s : v.shapes) {
    json outlines = json::array(), drawn = json::array();
    for (const Polyline& o : s.outlines) outlines.push_back(polyline_json(o));
    for (const DrawnStyle& d : s.drawn) {
      json strokes = json::array();
      for (const Polyline& st : d.strokes) strokes.push_back(polyline_json(st));
      drawn.push_back({{"outline", d.outline}, {"strokes", strokes}, {"clean", d.clean}});
      if (d.turn_deg) drawn.back()["turn_deg"] = *d.turn_deg;
    }
    out.push_back({{"name", s.name},
                   {"kind", s.closed ? "closed" : "open"},
                   {"outlines", outlines},
                   {"symmetry", s.symmetry},
                   {"turns", s.turns},
                   {"snap_deg", s.snap_deg},
                   {"drawn", drawn}});
    if (s.taught) out.back()["taught"] = true;  // absent: built in (files written before teaching existed)
    if (s.prior != 0) out.back()["prior"] = s.prior;  // absent: 0 (files written before priors existed)
    if (s.bends) out.back()["bends"] = true;          // absent: false (likewise)
    if (!s.max_aspect.empty()) out.back()["max_aspect"] = s.max_aspect;  // absent: any aspect
  }
  return out;
}

// ---- reading, with a path in every message ----
// Through JsonTree (json_tree.hpp), not nlohmann-json: parsing the 1 MB file was most of the
// command-line tools' start-up.

using Value = JsonTree::Value;

[[noreturn]] void fail(const std::string& where, const std::string& what) {
  throw ModelFileError("model file: " + where + ": " + what);
}

Value field(const Value& obj, const std::string& where, const char* key) {
  if (!obj.is_object()) fail(where, "must be an object");
  const std::optional<Value> v = obj.find(key);
  if (!v) fail(where, std::string("missing \"") + key + "\"");
  return *v;
}

long long integer(const Value& obj, const std::string& where, const char* key, long long lo, long long hi) {
  const Value v = field(obj, where, key);
  if (!v.is_integer()) fail(where + "." + key, "must be an integer");
  const long long x = v.as_int64();
  if (x < lo || x > hi) fail(where + "." + key, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return x;
}

// A bound of a number field for an error message, as printf's %g writes it (6 significant
// digits, trailing zeros dropped, an exponent below 1e-4 or from 1e6: "1e-09", "0.001", "360"),
// by hand: std::to_string(double) would link printf into the page's WASM module for this alone
// (and writes 1e-9 as "0.000000"). The bounds are the reader's own finite constants.
std::string bound_text(double v) {
  if (v == 0) return "0";
  const std::string sign = v < 0 ? "-" : "";
  const double a = std::fabs(v);
  int e = static_cast<int>(std::floor(std::log10(a)));
  long long digits = std::llround(a * std::pow(10.0, 5 - e));  // 6 significant digits
  if (digits >= 1000000) digits = std::llround(digits / 10.0), ++e;
  std::string d = std::to_string(digits);
  while (d.size() > 1 && d.back() == '0') d.pop_back();
  if (e < -4 || e >= 6) {
    const std::string exponent = std::to_string(std::abs(e));
    return sign + d.substr(0, 1) + (d.size() > 1 ? "." + d.substr(1) : "") + (e < 0 ? "e-" : "e+") +
           (exponent.size() < 2 ? "0" : "") + exponent;
  }
  if (e < 0) return sign + "0." + std::string(-e - 1, '0') + d;
  if (d.size() <= static_cast<std::size_t>(e) + 1) return sign + d + std::string(e + 1 - d.size(), '0');
  return sign + d.substr(0, e + 1) + "." + d.substr(e + 1);
}

// Training settings added after the first models, each written only when it is not 0 (so that a
// model trained without it is the file it was before) and read as 0 where absent.
struct OptionalSetting {
  const char* key;
  double TrainingInfo::*field;
  double hi;  // the largest value a file may give (the least is 0)
};
constexpr OptionalSetting kOptionalSettings[] = {{"instance_noise", &TrainingInfo::instance_noise, 1},
                                                 {"instance_noise_final", &TrainingInfo::instance_noise_final, 1},
                                                 {"gradient_penalty", &TrainingInfo::gradient_penalty, 1e3}};

double number(const Value& obj, const std::string& where, const char* key, double lo, double hi) {
  const Value v = field(obj, where, key);
  if (!v.is_number()) fail(where + "." + key, "must be a number");
  const double x = v.as_double();
  if (!std::isfinite(x) || x < lo || x > hi)
    fail(where + "." + key, "must be a finite number in [" + bound_text(lo) + ", " + bound_text(hi) + "]");
  return x;
}

bool boolean(const Value& v, const std::string& where) {
  if (!v.is_boolean()) fail(where, "must be true or false");
  return v.as_bool();
}

// The value of each base64 digit, -1 for a byte that is none.
struct Base64Digits {
  signed char value[256];
  constexpr Base64Digits() : value() {
    for (int c = 0; c < 256; ++c) value[c] = -1;
    for (int d = 0; d < 64; ++d) value[static_cast<unsigned char>(kBase64[d])] = static_cast<signed char>(d);
  }
};
constexpr Base64Digits kBase64Digits;

// `text` (base64 of n little-endian float32s, as `floats` writes them) into out.
void read_base64_floats(std::string_view text, const std::string& where, float* out, std::size_t n) {
  if (text.size() % 4 != 0) fail(where, "is not base64 (its length is not a multiple of 4)");
  const std::size_t pad = !text.empty() && text.back() == '=' ? (text.size() > 1 && text[text.size() - 2] == '=' ? 2 : 1) : 0;
  const std::size_t bytes = text.size() / 4 * 3 - pad;
  if (bytes != 4 * n)
    fail(where, "has " + std::to_string(bytes) + " bytes of weights, expected " + std::to_string(4 * n) + " (" +
                    std::to_string(n) + " float32)");
  std::vector<unsigned char> raw(text.size() / 4 * 3);
  for (std::size_t i = 0; i < text.size(); i += 4) {
    std::uint32_t v = 0;
    for (std::size_t k = 0; k < 4; ++k) {
      const char c = text[i + k];
      int d = kBase64Digits.value[static_cast<unsigned char>(c)];
      if (c == '=' && i + 4 == text.size() && k >= 4 - pad) d = 0;  // the padding, at the very end only
      if (d < 0) fail(where, "is not base64 (character " + std::to_string(i + k) + ")");
      v = v << 6 | std::uint32_t(d);
    }
    raw[i / 4 * 3] = v >> 16 & 0xFF, raw[i / 4 * 3 + 1] = v >> 8 & 0xFF, raw[i / 4 * 3 + 2] = v & 0xFF;
  }
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t u = std::uint32_t(raw[4 * i]) | std::uint32_t(raw[4 * i + 1]) << 8 |
                            std::uint32_t(raw[4 * i + 2]) << 16 | std::uint32_t(raw[4 * i + 3]) << 24;
    float x;
    std::memcpy(&x, &u, 4);
    if (!std::isfinite(x) || std::fabs(x) > 1e30f) fail(where + "[" + std::to_string(i) + "]", "is not a finite weight");
    out[i] = x;
  }
}

void read_floats(const Value& v, const std::string& where, float* out, std::size_t n) {
  if (v.is_string()) return read_base64_floats(v.as_string(), where, out, n);
  if (!v.is_array()) fail(where, "must be an array of numbers or their float32 bytes in base64");
  if (v.size() != n) fail(where, "has " + std::to_string(v.size()) + " values, expected " + std::to_string(n));
  std::size_t i = 0;
  for (const Value x : v) {
    if (!x.is_number()) fail(where + "[" + std::to_string(i) + "]", "is not a number");
    const double d = x.as_double();
    if (!std::isfinite(d) || std::fabs(d) > 1e30) fail(where + "[" + std::to_string(i) + "]", "is not a finite weight");
    out[i++] = static_cast<float>(d);
  }
}

void read_layers(const Value& arr, const std::string& where, std::vector<float>& params,
                 const std::vector<DenseLayout>& layers) {
  if (!arr.is_array()) fail(where, "must be an array of layers");
  if (arr.size() != layers.size())
    fail(where, "has " + std::to_string(arr.size()) + " layers, expected " + std::to_string(layers.size()));
  std::size_t k = 0;
  for (const Value layer : arr) {
    const std::string w = where + "[" + std::to_string(k) + "]";
    const DenseLayout& l = layers[k++];
    if (integer(layer, w, "in", 1, 1 << 16) != l.in || integer(layer, w, "out", 1, 1 << 16) != l.out)
      fail(w, "shape must be " + std::to_string(l.in) + " x " + std::to_string(l.out));
    read_floats(field(layer, w, "W"), w + ".W", params.data() + l.offset, std::size_t(l.in) * l.out);
    read_floats(field(layer, w, "b"), w + ".b", params.data() + l.offset + std::size_t(l.in) * l.out, l.out);
  }
}

void read_adam(const Value& v, const std::string& where, Adam<float>& a, std::size_t n) {
  a.t = integer(v, where, "t", 0, 1LL << 50);
  a.m.assign(n, 0.f);
  a.v.assign(n, 0.f);
  read_floats(field(v, where, "m"), where + ".m", a.m.data(), n);
  read_floats(field(v, where, "v"), where + ".v", a.v.data(), n);
  for (float x : a.v)
    if (x < 0) fail(where + ".v", "second moments must not be negative");
}

void expect_widths(const Value& v, const std::string& where, const std::vector<int>& expected) {
  if (!v.is_array() || v.size() != expected.size()) fail(where, "must list " + std::to_string(expected.size()) + " widths");
  std::size_t i = 0;
  for (const Value x : v)
    if (!x.is_integer() || x.as_int64() != expected[i++]) fail(where, "does not match the layer sizes of this architecture");
}

Polyline read_polyline(const Value& v, const std::string& where) {
  if (!v.is_array() || v.size() == 0) fail(where, "must be a non-empty array of [x, y] points");
  if (v.size() > kMaxOutlinePoints) fail(where, "has more than " + std::to_string(kMaxOutlinePoints) + " points");
  Polyline p;
  std::size_t i = 0;
  for (const Value q : v) {
    if (!q.is_array() || q.size() != 2 || !q[0].is_number() || !q[1].is_number())
      fail(where + "[" + std::to_string(i) + "]", "must be a point [x, y]");
    p.push_back({q[0].as_double(), q[1].as_double()});
    ++i;
  }
  return p;
}

Vocabulary read_vocabulary(const Value& v) {
  if (!v.is_array()) fail("vocabulary", "must be an array of shapes");
  if (v.size() > kMaxVocabulary) fail("vocabulary", "has more than " + std::to_string(kMaxVocabulary) + " shapes");
  Vocabulary out;
  std::size_t i = 0;
  for (const Value item : v) {
    const std::string w = "vocabulary[" + std::to_string(i++) + "]";
    ShapeSpec s;
    const Value name = field(item, w, "name");
    if (!name.is_string()) fail(w + ".name", "must be a string");
    s.name = std::string(name.as_string());
    const Value kind = field(item, w, "kind");
    if (!kind.is_string() || (kind.as_string() != "closed" && kind.as_string() != "open"))
      fail(w + ".kind", "unknown shape kind (must be \"closed\" or \"open\")");
    s.closed = kind.as_string() == "closed";
    const Value outlines = field(item, w, "outlines");
    if (!outlines.is_array()) fail(w + ".outlines", "must be an array of outlines");
    std::size_t k = 0;
    for (const Value o : outlines) {
      if (k == 16) break;
      s.outlines.push_back(read_polyline(o, w + ".outlines[" + std::to_string(k++) + "]"));
    }
    s.symmetry = static_cast<int>(integer(item, w, "symmetry", 1, 12));
    s.turns = boolean(field(item, w, "turns"), w + ".turns");
    s.snap_deg = number(item, w, "snap_deg", 1e-3, 360);
    if (item.contains("prior")) s.prior = number(item, w, "prior", -kMaxShapePrior, kMaxShapePrior);
    if (const auto bends = item.find("bends")) s.bends = boolean(*bends, w + ".bends");
    if (const auto taught = item.find("taught")) s.taught = boolean(*taught, w + ".taught");
    if (const auto aspect = item.find("max_aspect")) {
      if (!aspect->is_array() || aspect->size() > 16) fail(w + ".max_aspect", "must be an array of one number per outline");
      std::size_t ka = 0;
      for (const Value a : *aspect) {
        const std::string wa = w + ".max_aspect[" + std::to_string(ka++) + "]";
        if (!a.is_number() || !std::isfinite(a.as_double()) || !(a.as_double() > 0 && a.as_double() <= 1))
          fail(wa, "must be a number in (0, 1]");
        s.max_aspect.push_back(a.as_double());
      }
    }
    if (const auto drawn = item.find("drawn")) {
      if (!drawn->is_array() || drawn->size() > 64) fail(w + ".drawn", "must be an array of at most 64 styles");
      std::size_t kd = 0;
      for (const Value style : *drawn) {
        const std::string wd = w + ".drawn[" + std::to_string(kd++) + "]";
        DrawnStyle d;
        d.outline = static_cast<int>(integer(style, wd, "outline", 0, 15));
        if (const auto clean = style.find("clean")) d.clean = boolean(*clean, wd + ".clean");
        if (const auto turn = style.find("turn_deg")) {
          if (!turn->is_number()) fail(wd + ".turn_deg", "must be a number of degrees");
          d.turn_deg = turn->as_double();
        }
        const Value strokes = field(style, wd, "strokes");
        if (!strokes.is_array() || strokes.size() > 16) fail(wd + ".strokes", "must be an array of 1 to 16 strokes");
        std::size_t j = 0;
        for (const Value st : strokes) d.strokes.push_back(read_polyline(st, wd + ".strokes[" + std::to_string(j++) + "]"));
        s.drawn.push_back(std::move(d));
      }
    }
    out.shapes.push_back(std::move(s));
  }
  validate_vocabulary(out);
  return out;
}

}  // namespace

std::string model_to_json(const Model& m, const OptimizerState* checkpoint, WeightText as) {
  json j;
  j["format"] = kFormat;
  j["version"] = kModelFormatVersion;
  j["architecture"] = {{"timesteps", m.config.timesteps},
                       {"hidden", m.config.cnmp.hidden},
                       {"sigma_floor", m.config.cnmp.sigma_floor},
                       {"activation", activation_name(m.config.cnmp.activation)},
                       {"time_features", m.config.cnmp.time_features},
                       {"max_obs", m.config.max_obs},
                       {"half_window", m.config.half_window},
                       {"discriminator_input", discriminator_input_name(m.config.discriminator_input)},
                       {"encoder", widths(m.cnmp.encoder)},
                       {"decoder", widths(m.cnmp.decoder)},
                       {"discriminator", m.discriminator ? json(widths(m.discriminator->layers)) : json()}};
  j["normalisation"] = {
      {"closed", "overshoot trimmed, uniform in arc length, turned to the shape's best turn, bounding box mapped to "
                 "[-0.5, 0.5]^2 per axis (y up), clockwise, sampled by angle from straight up"},
      {"open", "uniform in arc length, turned along the main axis, scaled uniformly to u in [-0.5, 0.5], sampled as "
               "the upper envelope from the tail to the head and the lower one back"}};
  j["vocabulary"] = vocabulary_json(m.vocabulary);
  const TrainingInfo& t = m.training;
  j["training"] = {{"mode", t.mode},           {"steps", t.steps},
                   {"batch", t.batch},         {"seed", t.seed},
                   {"lr", t.lr},               {"lr_final", t.lr_final},
                   {"gan_weight", t.gan_weight}, {"curvature_weight", t.curvature_weight},
                   {"d_lr", t.d_lr}, {"partial_prob", t.partial_prob},
                   {"pool_per_class", t.pool_per_class}, {"max_roughness", t.max_roughness},
                   {"wall_seconds", t.wall_seconds}};
  for (const OptionalSetting& s : kOptionalSettings)
    if (t.*s.field > 0) j["training"][s.key] = t.*s.field;
  j["weights"] = {{"cnmp", {{"encoder", layers_json(m.cnmp.params, m.cnmp.encoder, as)},
                            {"decoder", layers_json(m.cnmp.params, m.cnmp.decoder, as)}}}};
  if (m.discriminator) j["weights"]["discriminator"] = layers_json(m.discriminator->params, m.discriminator->layers, as);
  if (checkpoint) {
    j["checkpoint"] = {{"step", checkpoint->step},
                       {"rng", {checkpoint->rng[0], checkpoint->rng[1], checkpoint->rng[2], checkpoint->rng[3]}},
                       {"generator_adam", adam_json(checkpoint->generator, as)}};
    if (m.discriminator) j["checkpoint"]["discriminator_adam"] = adam_json(checkpoint->discriminator, as);
  }
  return j.dump();
}

LoadedModel model_from_json(const std::string& text) {
  if (text.size() > kMaxModelFileBytes)
    throw ModelFileError("model file: too large (" + std::to_string(text.size()) + " bytes; the limit is " +
                         std::to_string(kMaxModelFileBytes) + ")");
  // A byte order mark is no JSON, but editors write one (nlohmann-json, which read these files
  // before, skipped it too).
  const std::string_view body = std::string_view(text).substr(text.rfind("\xEF\xBB\xBF", 0) == 0 ? 3 : 0);
  std::optional<JsonTree> tree;
  try {
    tree.emplace(body, "model file: not valid JSON: ");
  } catch (const InputError& e) {
    throw ModelFileError(e.what());
  }
  const Value j = tree->root();
  if (!j.is_object()) throw ModelFileError("model file: must be a JSON object");
  const Value format = field(j, "top level", "format");
  if (!format.is_string() || format.as_string() != kFormat)
    fail("format", std::string("must be \"") + kFormat + "\" (is this a GAN-CNMP model file?)");
  const long long version = integer(j, "top level", "version", 0, 1 << 20);
  if (version < 1 || version > kModelFormatVersion)
    fail("version", std::to_string(version) + " is not supported (this build reads version " +
                        std::to_string(kModelFormatVersion) + ")");

  LoadedModel out;
  Model& m = out.model;
  const Value a = field(j, "top level", "architecture");
  m.config.timesteps = static_cast<int>(integer(a, "architecture", "timesteps", 8, 1000));
  m.config.cnmp.hidden = static_cast<int>(integer(a, "architecture", "hidden", 1, 2048));
  m.config.cnmp.sigma_floor = number(a, "architecture", "sigma_floor", 1e-9, 1.0);
  // Added with the smooth networks: files without them have the paper's ReLU and raw t.
  if (const auto act = a.find("activation")) {
    const std::optional<Activation> known = act->is_string() ? activation_from_name(act->as_string()) : std::nullopt;
    if (!known) fail("architecture.activation", std::string("must be ") + kActivationNames);
    m.config.cnmp.activation = *known;
  }
  if (a.contains("time_features"))
    m.config.cnmp.time_features = static_cast<int>(integer(a, "architecture", "time_features", 0, kMaxTimeFeatures));
  m.config.max_obs = static_cast<int>(integer(a, "architecture", "max_obs", 1, 1000));
  m.config.half_window = static_cast<int>(integer(a, "architecture", "half_window", 0, 100));
  // Added with the outline discriminator: files without it have the paper's window one.
  if (const auto di = a.find("discriminator_input")) {
    const std::optional<DiscriminatorInput> known =
        di->is_string() ? discriminator_input_from_name(di->as_string()) : std::nullopt;
    if (!known) fail("architecture.discriminator_input", std::string("must be ") + kDiscriminatorInputNames);
    m.config.discriminator_input = *known;
  }
  // The CNMP has 5 matrices of about hidden x hidden weights, each weight at least two bytes
  // of JSON ("0,"): refuse a width the file cannot hold before allocating memory for it (a
  // 1 KB file claiming hidden 2048 would otherwise cost 200 MB and a second).
  const Value w = field(j, "top level", "weights");
  const std::size_t h = static_cast<std::size_t>(m.config.cnmp.hidden);
  if (text.size() / 2 < 5 * h * h)
    fail("architecture.hidden", std::to_string(h) + " needs more weights than a file of " + std::to_string(text.size()) +
                                    " bytes can hold");
  m.cnmp = Cnmp<float>(m.config.cnmp);
  expect_widths(field(a, "architecture", "encoder"), "architecture.encoder", widths(m.cnmp.encoder));
  expect_widths(field(a, "architecture", "decoder"), "architecture.decoder", widths(m.cnmp.decoder));

  const Value t = field(j, "top level", "training");
  const Value mode = field(t, "training", "mode");
  if (!mode.is_string() || (mode.as_string() != "gan" && mode.as_string() != "cnmp"))
    fail("training.mode", "must be \"gan\" or \"cnmp\"");
  m.training.mode = std::string(mode.as_string());
  m.training.steps = integer(t, "training", "steps", 0, 1LL << 40);
  m.training.batch = static_cast<int>(integer(t, "training", "batch", 1, 1 << 16));
  const Value seed = field(t, "training", "seed");
  if (!seed.is_integer() || seed.is_negative_integer()) fail("training.seed", "must be a non-negative integer");
  m.training.seed = seed.as_uint64();
  m.training.lr = number(t, "training", "lr", 0, 10);
  m.training.lr_final = number(t, "training", "lr_final", 0, 10);
  m.training.gan_weight = number(t, "training", "gan_weight", 0, 1e3);
  // Added after the first models were trained: optional, with the value they were trained with.
  m.training.d_lr = t.contains("d_lr") ? number(t, "training", "d_lr", 0, 10) : m.training.lr;
  if (t.contains("curvature_weight")) m.training.curvature_weight = number(t, "training", "curvature_weight", 0, 1e3);
  for (const OptionalSetting& s : kOptionalSettings)
    if (t.contains(s.key)) m.training.*s.field = number(t, "training", s.key, 0, s.hi);
  m.training.partial_prob = number(t, "training", "partial_prob", 0, 1);
  m.training.pool_per_class = static_cast<int>(integer(t, "training", "pool_per_class", 1, 1 << 20));
  m.training.max_roughness = number(t, "training", "max_roughness", 0, 10);
  m.training.wall_seconds = number(t, "training", "wall_seconds", 0, 1e12);

  const Value c = field(w, "weights", "cnmp");
  read_layers(field(c, "weights.cnmp", "encoder"), "weights.cnmp.encoder", m.cnmp.params, m.cnmp.encoder);
  read_layers(field(c, "weights.cnmp", "decoder"), "weights.cnmp.decoder", m.cnmp.params, m.cnmp.decoder);
  // Version 1 files knew the paper's four shapes and did not store them.
  m.vocabulary = version == 1 ? paper_vocabulary() : read_vocabulary(field(j, "top level", "vocabulary"));

  // After the vocabulary: an outline discriminator's input holds a one-hot over its shapes.
  const Value dwidths = field(a, "architecture", "discriminator");
  if (!dwidths.is_null()) {
    Discriminator<float> d(discriminator_shape(m.config, static_cast<int>(m.vocabulary.shapes.size())));
    expect_widths(dwidths, "architecture.discriminator", widths(d.layers));
    read_layers(field(w, "weights", "discriminator"), "weights.discriminator", d.params, d.layers);
    m.discriminator = std::move(d);
  }

  if (const auto checkpoint = j.find("checkpoint")) {
    const Value cp = *checkpoint;
    OptimizerState s;
    s.step = integer(cp, "checkpoint", "step", 0, 1LL << 40);
    const Value rng = field(cp, "checkpoint", "rng");
    if (!rng.is_array() || rng.size() != 4) fail("checkpoint.rng", "must hold 4 unsigned integers");
    int i = 0;
    for (const Value x : rng) {
      if (!x.is_integer()) fail("checkpoint.rng", "must hold 4 unsigned integers");
      s.rng[i++] = x.as_uint64();
    }
    read_adam(field(cp, "checkpoint", "generator_adam"), "checkpoint.generator_adam", s.generator, m.cnmp.params.size());
    if (m.discriminator)
      read_adam(field(cp, "checkpoint", "discriminator_adam"), "checkpoint.discriminator_adam", s.discriminator,
                m.discriminator->params.size());
    out.checkpoint = std::move(s);
  }
  prepare(m);
  // Weights within the bounds above can still overflow float arithmetic together; a model
  // whose output for its own clean shapes is not finite would hand NaN to every stroke.
  for (const auto& shape : m.templates)
    for (const Polyline& tpl : shape)
      for (const Point2& p : tpl)
        if (!std::isfinite(p.x) || !std::isfinite(p.y))
          throw ModelFileError("model file: weights: the network's output is not finite (damaged weights?)");
  return out;
}

}  // namespace gancnmp
