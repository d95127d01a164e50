#include "training.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include "canonical.hpp"
#include "errors.hpp"
#include "pose.hpp"
#include "shapes.hpp"
#include "losses.hpp"

namespace gancnmp {

namespace {
// A training step still allocates inside Eigen: a matrix product packs its left operand into a
// buffer of up to ~200 KB, taken from the heap above Eigen's 128 KB stack limit and freed at
// once. glibc hands such freed memory back to the kernel (trimming the heap, or unmapping
// it) and takes it back with page faults on the next product: that was over half of a step's
// time. Keeping freed memory in the process makes the next product's buffer a free-list hit.
void keep_freed_memory() {
#if defined(__GLIBC__)
  static const bool once = [] {
    mallopt(M_MMAP_THRESHOLD, 32 << 20);  // glibc's largest (64-bit)
    mallopt(M_TRIM_THRESHOLD, 256 << 20);
    return true;
  }();
  (void)once;
#endif
}

// Windows [B*T, 2] -> [B, 2T] into a kept buffer (as to_windows), followed by each drawing's
// class as a one-hot over `classes` columns when classes > 0 (an outline discriminator's input).
void to_windows_into(const Mat<float>& points, int T, Mat<float>& w, int classes = 0,
                     const std::vector<int>* shape = nullptr) {
  const int B = static_cast<int>(points.rows()) / T;
  w.resize(B, 2 * T + classes);
  for (int b = 0; b < B; ++b) {
    for (int j = 0; j < T; ++j) {
      w(b, 2 * j) = points(b * T + j, 0);
      w(b, 2 * j + 1) = points(b * T + j, 1);
    }
    for (int c = 0; c < classes; ++c) w(b, 2 * T + c) = (*shape)[b] == c ? 1.0f : 0.0f;
  }
}
// Adds dL/dwindows [B, 2T (+ classes)] into dL/dpoints [B*T, 2] (the inverse of to_windows;
// a class's column has no point to go to).
void add_from_windows(const Mat<float>& d_windows, int T, Mat<float>& d_points) {
  for (Eigen::Index b = 0; b < d_windows.rows(); ++b)
    for (int j = 0; j < T; ++j) {
      d_points(b * T + j, 0) += d_windows(b, 2 * j);
      d_points(b * T + j, 1) += d_windows(b, 2 * j + 1);
    }
}
}  // namespace

Mat<float> to_windows(const Mat<float>& points, int T) {
  Mat<float> w;
  to_windows_into(points, T, w);
  return w;
}

double instance_noise_at(const TrainingInfo& training, long long step) {
  const double total = std::max<long long>(training.steps, 1);
  const double p = std::min(1.0, static_cast<double>(step) / total);
  return training.instance_noise + (training.instance_noise_final - training.instance_noise) * p;
}

void add_instance_noise(Mat<float>& inputs, int point_columns, double sd, Rng& rng) {
  for (Eigen::Index r = 0; r < inputs.rows(); ++r)
    for (int c = 0; c < point_columns; ++c) inputs(r, c) += static_cast<float>(sd * rng.normal());
}

Polyline canonical_observation(const Vocabulary& vocabulary, const Targets& targets, const Polyline& line, bool y_down,
                               int shape, int outline, int M) {
  const StrokePoser poser(line, y_down);
  for (const Pose& p : poser.fit(vocabulary, targets, M))
    if (p.shape == shape && p.outline == outline)
      return poser.snapped(p, vocabulary.shapes[shape], targets[shape][outline]).loop.points;
  return {};  // unreachable: fit() gives a pose for every outline
}

Trainer::Trainer(const ModelConfig& config, const TrainingInfo& training, const Vocabulary& vocabulary)
    : config_(config),
      training_(training),
      G_(config.cnmp),
      D_(discriminator_shape(config, static_cast<int>(vocabulary.shapes.size()))),
      rng_(training.seed),
      vocabulary_(vocabulary) {
  validate_vocabulary(vocabulary_);
  keep_freed_memory();
  Rng init_rng(training.seed * 7919 + 1);
  G_.init(init_rng);
  D_.init(init_rng);
  state_.generator.lr = training.lr;
  state_.discriminator.lr = training.d_lr;

  // The data pool, deterministic from the seed.
  const int M = config.timesteps;
  targets_ = canonical_targets(vocabulary_, M);
  Rng data_rng(training.seed * 104729 + 3);
  pool_obs_.reserve(static_cast<std::size_t>(training.pool_per_class) * vocabulary_.shapes.size());
  for (int i = 0; i < training.pool_per_class; ++i)
    for (int s = 0; s < static_cast<int>(vocabulary_.shapes.size()); ++s) {
      HumanStrokeOptions o;
      o.roughness = data_rng.uniform(0.0, training.max_roughness);
      o.y_down = data_rng.uniform() < 0.5;
      const HumanDrawing h = human_like_drawing(vocabulary_, s, data_rng, o);
      pool_obs_.push_back(canonical_observation(vocabulary_, targets_, positions(h.joined()), o.y_down, s, h.outline, M));
      pool_target_.push_back(&targets_[s][h.outline]);
      pool_shape_.push_back(s);
    }
}

Trainer::Trainer(const Model& start, const TrainingInfo& training, std::vector<PoolDrawing> pool)
    : config_(start.config),
      training_(training),
      G_(start.cnmp),
      D_(discriminator_shape(start.config, static_cast<int>(start.vocabulary.shapes.size()))),
      rng_(training.seed),
      vocabulary_(start.vocabulary) {
  validate_vocabulary(vocabulary_);
  keep_freed_memory();
  if (pool.empty()) throw Error("fine-tuning needs at least one drawing");
  // An outline discriminator of a smaller vocabulary (a shape just taught) has no input for
  // the new class: it starts afresh, as for a model without one.
  if (start.discriminator && start.discriminator->params.size() == D_.params.size()) {
    D_ = *start.discriminator;
  } else {
    Rng init_rng(training.seed * 7919 + 1);
    D_.init(init_rng);
  }
  state_.generator.lr = training.lr;
  state_.discriminator.lr = training.d_lr;
  targets_ = canonical_targets(vocabulary_, config_.timesteps);
  for (PoolDrawing& d : pool) {
    if (d.shape < 0 || d.shape >= static_cast<int>(targets_.size()) || d.outline < 0 ||
        d.outline >= static_cast<int>(targets_[d.shape].size()) || static_cast<int>(d.obs.size()) != config_.timesteps)
      throw Error("fine-tuning: a pool drawing names no outline of the vocabulary or has the wrong length");
    pool_obs_.push_back(std::move(d.obs));
    pool_target_.push_back(&targets_[d.shape][d.outline]);
    pool_shape_.push_back(d.shape);
  }
}

double Trainer::current_lr() const {
  // Cosine decay from lr to lr_final over the planned steps.
  const double total = std::max<long long>(training_.steps, 1);
  const double p = std::min(1.0, static_cast<double>(state_.step) / total);
  return training_.lr_final + 0.5 * (training_.lr - training_.lr_final) * (1 + std::cos(3.14159265358979 * p));
}

int Trainer::queries_per_drawing() const {
  return config_.discriminator_input == DiscriminatorInput::outline ? config_.timesteps : 2 * config_.half_window + 1;
}

void Trainer::sample_batch() {
  const int B = training_.batch, M = config_.timesteps, w = config_.half_window, T = queries_per_drawing();
  const bool outline = config_.discriminator_input == DiscriminatorInput::outline;
  batch_shape_.resize(B);
  batch_.obs_count.assign(B, 0);
  batch_.queries_per_drawing = T;
  batch_.query_t.resize(B * T, 1);
  target_.resize(B * T, 2);
  std::vector<int>& counts = scratch_counts_;
  std::vector<int>& drawings = scratch_drawings_;
  counts.resize(B);
  drawings.resize(B);
  int total = 0;
  for (int b = 0; b < B; ++b) {
    drawings[b] = rng_.integer(0, static_cast<int>(pool_obs_.size()) - 1);
    counts[b] = rng_.integer(1, config_.max_obs);
    total += counts[b];
  }
  batch_.obs.resize(total, 3);
  std::vector<int>& idx = scratch_idx_;
  idx.resize(M - 1);  // the last timestep repeats the first: draw from 0..M-2
  int row = 0;
  for (int b = 0; b < B; ++b) {
    const Polyline& obs = pool_obs_[drawings[b]];
    const int n = counts[b];
    if (rng_.uniform() < training_.partial_prob) {
      // A contiguous stretch of the loop: what auto-complete sees.
      const int len = std::max(n, static_cast<int>(rng_.uniform(0.25, 0.95) * (M - 1)));
      const int start = rng_.integer(0, M - 2);
      for (int k = 0; k < n; ++k) idx[k] = (start + rng_.integer(0, len - 1)) % (M - 1);
    } else {
      std::iota(idx.begin(), idx.end(), 0);
      for (int k = 0; k < n; ++k) std::swap(idx[k], idx[rng_.integer(k, M - 2)]);  // partial Fisher-Yates
    }
    for (int k = 0; k < n; ++k) {
      const int j = idx[k];
      batch_.obs(row, 0) = static_cast<float>(j) / (M - 1);
      batch_.obs(row, 1) = static_cast<float>(obs[j].x);
      batch_.obs(row, 2) = static_cast<float>(obs[j].y);
      ++row;
    }
    batch_.obs_count[b] = n;
    batch_shape_[b] = pool_shape_[drawings[b]];
    const Polyline& target = *pool_target_[drawings[b]];
    if (outline) {
      // Every timestep, the last (the first again) included: D sees whether the ends meet.
      for (int j = 0; j < M; ++j) {
        batch_.query_t(b * T + j, 0) = static_cast<float>(j) / (M - 1);
        target_(b * T + j, 0) = static_cast<float>(target[j].x);
        target_(b * T + j, 1) = static_cast<float>(target[j].y);
      }
      continue;
    }
    // The loops are closed (timestep M-1 is timestep 0), so windows wrap round instead of
    // being clamped at the ends: the seam at the top is judged like any other stretch.
    const int c = rng_.integer(0, M - 2);
    for (int k = 0; k < T; ++k) {
      const int j = ((c - w + k) % (M - 1) + (M - 1)) % (M - 1);
      batch_.query_t(b * T + k, 0) = static_cast<float>(j) / (M - 1);
      target_(b * T + k, 0) = static_cast<float>(target[j].x);
      target_(b * T + k, 1) = static_cast<float>(target[j].y);
    }
  }
}

StepLosses Trainer::step() {
  const int T = queries_per_drawing();
  const double lr = current_lr();
  state_.generator.lr = lr;
  state_.discriminator.lr = training_.d_lr;
  sample_batch();
  cnmp_forward(G_, batch_, gcache_);

  StepLosses losses;
  Mat<float>& d_mu = d_mu_;
  losses.rec = gaussian_nll(target_, gcache_.mu, gcache_.sigma, &d_mu, &d_sigma_);
  if (training_.curvature_weight > 0) {
    // In units of 0.01 of the model frame: a kink of about 20 degrees at a step of 3% costs 1.
    // Its gradient is scaled into d_curv_ first, so that the weight applies to it alone.
    d_curv_.setZero(d_mu.rows(), d_mu.cols());
    losses.rec += training_.curvature_weight * curvature_loss(target_, gcache_.mu, T, 0.01f, &d_curv_);
    d_mu += static_cast<float>(training_.curvature_weight) * d_curv_;
  }

  if (training_.mode == "gan") {
    const int classes = D_.shape.classes;
    to_windows_into(gcache_.mu, T, fake_, classes, &batch_shape_);
    to_windows_into(target_, T, real_, classes, &batch_shape_);
    // No draw at all without noise: a run without it takes the Rng's numbers as before.
    // Noise on a generated input leaves its gradient as it is (d(x + n)/dx = 1).
    if (const double sd = instance_noise_at(training_, state_.step); sd > 0) {
      add_instance_noise(fake_, 2 * T, sd, rng_);
      add_instance_noise(real_, 2 * T, sd, rng_);
    }
    // Discriminator step on L_D = BCE(D(fake), 0) + BCE(D(real), 1); fake is treated as constant.
    D_.zero_grad();
    discriminator_forward(D_, fake_, dcache_);
    losses.d = bce_with_logits(dcache_.logits(), 0.0f, &d_logits_);
    discriminator_backward(D_, fake_, dcache_, d_logits_, static_cast<Mat<float>*>(nullptr));
    discriminator_forward(D_, real_, dcache_);
    losses.d += bce_with_logits(dcache_.logits(), 1.0f, &d_logits_);
    discriminator_backward(D_, real_, dcache_, d_logits_, static_cast<Mat<float>*>(nullptr));
    if (const auto gamma = static_cast<float>(training_.gradient_penalty); gamma > 0) {
      losses.penalty = gradient_penalty_forward(D_, real_, 2 * T, gamma, pcache_);
      gradient_penalty_backward(D_, 2 * T, gamma, pcache_);
    }
    state_.discriminator.step(D_.params, D_.grads);

    // Generator: L_G = BCE(D(fake), 1) through the updated D, into dL/dmu.
    discriminator_forward(D_, fake_, dcache_);
    losses.g = bce_with_logits(dcache_.logits(), 1.0f, &d_logits_);
    d_logits_ *= static_cast<float>(training_.gan_weight);
    discriminator_backward(D_, fake_, dcache_, d_logits_, &d_windows_);
    D_.zero_grad();  // those were the generator's gradients, not D's
    add_from_windows(d_windows_, T, d_mu);
  }
  G_.zero_grad();
  cnmp_backward(G_, batch_, gcache_, d_mu, d_sigma_);
  state_.generator.step(G_.params, G_.grads);
  ++state_.step;
  return losses;
}

Model untrained_model(std::uint64_t seed) {
  TrainingInfo info;
  info.steps = 1;
  info.seed = seed;
  info.pool_per_class = 1;
  return Trainer(ModelConfig{}, info).snapshot();
}

Model Trainer::snapshot() const {
  Model m;
  m.config = config_;
  m.training = training_;
  m.vocabulary = vocabulary_;
  m.cnmp = G_;
  if (training_.mode == "gan") m.discriminator = D_;
  prepare(m);
  return m;
}

const OptimizerState& Trainer::optimizer_state() const {
  std::copy(rng_.state(), rng_.state() + 4, state_.rng);
  return state_;
}

void Trainer::restore(const Model& model, const OptimizerState& state) {
  G_ = model.cnmp;
  if (model.discriminator) D_ = *model.discriminator;
  state_ = state;
  rng_.set_state(state.rng);
}

}  // namespace gancnmp
