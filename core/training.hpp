// Training GAN-CNMP: data pool, batch sampling, one optimisation step, checkpoint state.
//
// Each drawing in the pool is a human-like drawing of one shape of the vocabulary (shapes.hpp),
// put into that shape's canonical frame at its best turn (pose.hpp, exactly as a user's stroke
// is at inference); its target is the clean canonical outline it was meant to be, so the CNMP
// learns to map sloppy observations to clean, decisive shapes (a denoising CNMP).
// One step, as in the paper (and the PyTorch reference in shared/peers):
//   1. B drawings, n_b ~ U{1..max_obs} observations each (with probability partial_prob taken
//      from one contiguous stretch of the loop, so that auto-complete is in distribution),
//      and an 11-step target window per drawing (wrapping round the closed loop);
//   2. L_rec = Gaussian NLL of the clean target under (mu, sigma);
//   3. gan mode: D is stepped on L_D (generated means vs real windows), then the generator
//      on L_rec + gan_weight * L_G through D (D's own gradients from that pass are dropped).
//      With instance noise (TrainingInfo::instance_noise) both D's generated and its real
//      inputs get Gaussian noise first, drawn from the trainer's Rng after the batch (so a
//      checkpoint resumes exactly); the same noisy generated inputs go through L_D and L_G.
//      With a gradient penalty (TrainingInfo::gradient_penalty) D's step is on L_D + R1, the
//      penalty on its real inputs' gradient (no random numbers: it resumes as the run without).
// With an outline discriminator (ModelConfig::discriminator_input) the queries of step 1 are
// all M timesteps of each drawing instead of a window, and D judges the whole generated
// outline against the drawing's clean target, each given the drawing's class: the real
// examples are exactly what L_rec pulls towards, paired with the same sloppy observations.
#pragma once

#include <functional>
#include <vector>

#include "adam.hpp"
#include "model.hpp"
#include "rng.hpp"

namespace gancnmp {

struct StepLosses {
  double rec = 0, d = 0, g = 0;
  double penalty = 0;  // the R1 gradient penalty added to L_D (not in d), 0 without it
};

// Everything that changes during training, beyond the weights (for exact resume).
struct OptimizerState {
  Adam<float> generator, discriminator;
  std::uint64_t rng[4] = {0, 0, 0, 0};
  long long step = 0;
};

// One drawing of a training pool: its canonical observation (M points, as
// canonical_observation gives it) and the shape and outline of the vocabulary it was meant to be.
struct PoolDrawing {
  Polyline obs;
  int shape = 0, outline = 0;
};

class Trainer {
 public:
  // training.mode, steps, batch, seed, lr, lr_final, gan_weight, partial_prob, pool_per_class
  Trainer(const ModelConfig& config, const TrainingInfo& training, const Vocabulary& vocabulary = builtin_vocabulary());
  // Fine-tuning (teach.hpp): from a trained model's weights (and its discriminator, in gan mode;
  // a fresh one if it has none) on a given pool of drawings of the model's vocabulary, with
  // Adam started afresh and the learning rate decayed from training.lr over training.steps.
  Trainer(const Model& start, const TrainingInfo& training, std::vector<PoolDrawing> pool);

  StepLosses step();
  long long step_count() const { return state_.step; }
  double current_lr() const;

  // The model as it is now (prepared, with the discriminator for resuming).
  Model snapshot() const;
  const OptimizerState& optimizer_state() const;
  // Continue from a checkpoint written by an earlier run with the same settings.
  void restore(const Model& model, const OptimizerState& state);

  const Cnmp<float>& generator() const { return G_; }

 private:
  void sample_batch();
  int queries_per_drawing() const;  // T: the window's 2 * half_window + 1, or all M timesteps

  ModelConfig config_;
  TrainingInfo training_;
  Cnmp<float> G_;
  Discriminator<float> D_;
  mutable OptimizerState state_;
  Rng rng_;

  std::vector<Polyline> pool_obs_;  // canonical human-like strokes, M points each
  std::vector<const Polyline*> pool_target_;  // the clean canonical outline each was meant to be
  std::vector<int> pool_shape_;               // and its shape (an outline discriminator's class)
  Vocabulary vocabulary_;
  Targets targets_;

  // Reused buffers: once their sizes are set, a step allocates nothing (freeing and taking
  // back a few MB per step made glibc hand the memory to the kernel and fault it back in,
  // more than half of a step's time).
  CnmpBatch<float> batch_;
  Mat<float> target_;  // [B*T, 2]
  CnmpCache<float> gcache_;
  DiscriminatorCache<float> dcache_;
  GradientPenaltyCache<float> pcache_;
  Mat<float> d_mu_, d_sigma_;           // dL/dmu, dL/dsigma [B*T, 2]
  Mat<float> d_curv_;                   // dL_curv/dmu [B*T, 2], with a curvature weight
  Mat<float> fake_, real_;              // D's inputs [B, 2T (+ classes)] of generated means and of targets
  Mat<float> d_logits_, d_windows_;     // dL/dlogits [B, 1], dL/dinputs [B, 2T (+ classes)]
  std::vector<int> batch_shape_;        // [B] each drawing's shape
  std::vector<int> scratch_counts_, scratch_drawings_, scratch_idx_;  // sample_batch's
};

// A drawing of `shape` (its outline `outline`) in that shape's canonical frame at its best turn,
// as inference sees it: what the training pool holds.
Polyline canonical_observation(const Vocabulary& vocabulary, const Targets& targets, const Polyline& line, bool y_down,
                               int shape, int outline, int M);

// A model with freshly initialised (untrained) weights, e.g. for tests, fuzzers and
// benchmarks that need a model of the right shape but not a good one.
Model untrained_model(std::uint64_t seed = 1);

// Windows [B*T, 2] -> discriminator input [B, 2*T] as [x0, y0, x1, y1, ...].
Mat<float> to_windows(const Mat<float>& points, int T);

// The instance noise's standard deviation at `step` of a run of training.steps: linear from
// training.instance_noise to training.instance_noise_final, as current_lr() runs over the steps.
double instance_noise_at(const TrainingInfo& training, long long step);
// Adds N(0, sd^2) noise from rng to the first `point_columns` columns of each row of D's inputs
// (the points; an outline discriminator's class one-hot after them stays exact), row by row.
void add_instance_noise(Mat<float>& inputs, int point_columns, double sd, Rng& rng);

}  // namespace gancnmp
