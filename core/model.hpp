// A trained GAN-CNMP (or plain CNMP) model: the networks plus everything needed to use them.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "cnmp.hpp"
#include "discriminator.hpp"
#include "geometry.hpp"
#include "ordered_match.hpp"
#include "pose.hpp"
#include "vocabulary.hpp"

namespace gancnmp {

// 2: the vocabulary is stored in the file (version 1 files are read with the paper's four shapes).
// 3: weights as base64 float32 bytes (arrays of numbers, as versions 1 and 2 wrote them, still read).
constexpr int kModelFormatVersion = 3;

struct ModelConfig {
  int timesteps = 100;  // M: every drawing is resampled to M points, t = j / (M - 1)
  int max_obs = 25;     // training: 1..max_obs observations per drawing
  int half_window = 5;  // training: target windows of 2 * half_window + 1 steps
  // What the GAN's discriminator judges: the paper's windows (the default: files without the
  // field are such models) or whole outlines given their class.
  DiscriminatorInput discriminator_input = DiscriminatorInput::window;
  CnmpShape cnmp;
};

// The discriminator a model of this config and a vocabulary of `classes` shapes trains with.
inline DiscriminatorShape discriminator_shape(const ModelConfig& c, int classes) {
  if (c.discriminator_input == DiscriminatorInput::outline) return {DiscriminatorInput::outline, c.timesteps, classes};
  return {DiscriminatorInput::window, 2 * c.half_window + 1, 0};
}

// How the model was trained (stored in the file so that a run can be reproduced).
struct TrainingInfo {
  std::string mode = "gan";  // "gan" (L_rec + L_D + L_G) or "cnmp" (L_rec only)
  long long steps = 0;
  int batch = 32;
  std::uint64_t seed = 1;
  double lr = 1e-3;
  double lr_final = 1e-5;
  double gan_weight = 1.0;
  double curvature_weight = 0;  // weight of curvature_loss (losses.hpp) added to L_rec; 0: the paper's
  // Instance noise: the standard deviation (model frame, whose box is [-0.5, 0.5]) of Gaussian
  // noise added to the points of every input of D, real and generated, in L_D and L_G. It goes
  // linearly from instance_noise at the first step to instance_noise_final at the last (equal:
  // constant). Blurring both distributions alike makes them overlap, so D cannot separate them
  // by detail finer than the noise, and its input gradient, which the generator follows, is
  // smoothed over that scale. 0 and 0: the paper's, none.
  double instance_noise = 0;
  double instance_noise_final = 0;
  // The R1 gradient penalty's gamma: (gamma / 2) * E_real ||d logit_D / d x||^2 over the points
  // of D's real inputs, added to L_D (gradient_penalty_forward, discriminator.hpp). It bounds
  // the input gradient the generator follows where the real outlines are. 0: the paper's, none.
  double gradient_penalty = 0;
  double d_lr = 1e-4;  // the discriminator's Adam rate, constant (the paper's); faster kills its ReLUs
  double partial_prob = 0.3;
  int pool_per_class = 1024;
  double max_roughness = 2.0;  // the pool's strokes have roughness U(0, max_roughness)
  double wall_seconds = 0;
};

struct Model {
  ModelConfig config;
  TrainingInfo training;
  Cnmp<float> cnmp;
  std::optional<Discriminator<float>> discriminator;  // kept in files so training can resume

  Vocabulary vocabulary;  // the shapes it knows (stored in the file)

  // Derived from the vocabulary and the weights by prepare() (not stored), per shape, per
  // outline: the clean outline in its canonical frame, and the model's own output for it
  // (its template: the decisive result of a correction, and what names a result's class).
  Targets targets;
  Targets templates;
  // The templates resampled uniformly in arc length (for fitting partial strokes, which are).
  Targets templates_by_arc;
  // Taught open marks' templates for the drawing-order match (ordered_match.hpp).
  OrderedTemplates ordered_templates;
  // The CNMP's weights as the WASM build's inference reads them (cnmp_inference.hpp), and
  // the native one on AVX-512 (cnmp_exact_inference.hpp); empty where inference is cnmp_forward's.
  std::vector<float> cnmp_rows;
};

// Computes the derived fields; call after the weights change (loading does it).
void prepare(Model& model);

}  // namespace gancnmp
