// Adam against a step computed by hand, and determinism of training for a given seed.
#include <gtest/gtest.h>

#include <cmath>

#include "adam.hpp"
#include "test_support.hpp"
#include "training.hpp"

namespace gancnmp {
namespace {

TEST(Adam, FirstTwoStepsMatchHandComputation) {
  Adam<double> adam;
  adam.lr = 0.1;
  std::vector<double> p{1.0, -2.0}, g{0.5, -4.0};
  adam.step(p, g);
  // Step 1: m = 0.1 g, v = 0.001 g^2, m_hat = g, v_hat = g^2 -> p -= lr * g / (|g| + eps)
  EXPECT_NEAR(p[0], 1.0 - 0.1 * 0.5 / (0.5 + 1e-8), 1e-12);
  EXPECT_NEAR(p[1], -2.0 + 0.1 * 4.0 / (4.0 + 1e-8), 1e-12);
  std::vector<double> g2{1.0, 0.0};
  adam.step(p, g2);
  // Step 2 for p[0]: m = 0.9*0.05 + 0.1*1 = 0.145, v = 0.999*0.00025 + 0.001*1 = 0.00124975
  const double m_hat = 0.145 / (1 - 0.81), v_hat = 0.00124975 / (1 - 0.998001);
  EXPECT_NEAR(p[0], 1.0 - 0.1 * 0.5 / (0.5 + 1e-8) - 0.1 * m_hat / (std::sqrt(v_hat) + 1e-8), 1e-12);
}

TEST(Training, SameSeedGivesTheSameLossesAndAnotherSeedDoesNot) {
  TrainingInfo info;
  info.steps = 20;
  info.pool_per_class = 4;
  ModelConfig config;
  Trainer a(config, info), b(config, info);
  info.seed = 2;
  Trainer c(config, info);
  double diff_ab = 0, diff_ac = 0;
  for (int i = 0; i < 20; ++i) {
    const StepLosses la = a.step(), lb = b.step(), lc = c.step();
    diff_ab += std::fabs(la.rec - lb.rec) + std::fabs(la.d - lb.d) + std::fabs(la.g - lb.g);
    diff_ac += std::fabs(la.rec - lc.rec);
  }
  EXPECT_EQ(diff_ab, 0.0);
  EXPECT_GT(diff_ac, 0.0);
}

TEST(Training, ReconstructionLossFallsInAFewHundredSteps) {
  TrainingInfo info;
  info.mode = "cnmp";
  info.steps = 400;
  info.pool_per_class = 16;
  Trainer t(ModelConfig{}, info);
  double first = 0, last = 0;
  for (int i = 0; i < 400; ++i) {
    const double rec = t.step().rec;
    if (i < 50) first += rec / 50;
    if (i >= 350) last += rec / 50;
  }
  EXPECT_LT(last, first - 0.5) << "first " << first << " last " << last;
}

TEST(Training, GanModeTrainsTheDiscriminatorToo) {
  TrainingInfo info;
  info.steps = 300;
  info.pool_per_class = 8;
  Trainer t(ModelConfig{}, info);
  StepLosses l;
  for (int i = 0; i < 300; ++i) l = t.step();
  EXPECT_TRUE(std::isfinite(l.d));
  EXPECT_TRUE(std::isfinite(l.g));
  EXPECT_GT(l.d, 0.0);
  const Model m = t.snapshot();
  ASSERT_TRUE(m.discriminator.has_value());
}

// Instance noise (TrainingInfo::instance_noise) must reach D's inputs: the first step's batch
// and generator output are the same with it or without (the noise is drawn after them), so
// L_rec is equal and L_D and L_G differ only because D saw blurred inputs. At 0 it is not
// drawn at all: the run is the noiseless one exactly.
TEST(Training, InstanceNoiseChangesDsLossesOnTheSameBatchAndNoneIsTheRunWithout) {
  TrainingInfo info;
  info.steps = 10;
  info.pool_per_class = 4;
  ModelConfig config;
  Trainer plain(config, info);
  TrainingInfo zero = info;
  zero.instance_noise = 0;
  zero.instance_noise_final = 0;
  Trainer none(config, zero);
  TrainingInfo noisy = info;
  noisy.instance_noise = 0.05;
  Trainer blurred(config, noisy);
  const StepLosses p = plain.step(), z = none.step(), b = blurred.step();
  EXPECT_EQ(b.rec, p.rec);
  EXPECT_NE(b.d, p.d);
  EXPECT_NE(b.g, p.g);
  EXPECT_EQ(z.d, p.d);
  EXPECT_EQ(z.g, p.g);
  testing_support::expect_the_same_run(plain, none, 4);
}

TEST(Training, InstanceNoiseGoesLinearlyToItsFinalValueOverTheRun) {
  TrainingInfo info;
  info.steps = 1000;
  info.instance_noise = 0.04;
  info.instance_noise_final = 0.01;
  EXPECT_DOUBLE_EQ(instance_noise_at(info, 0), 0.04);
  EXPECT_DOUBLE_EQ(instance_noise_at(info, 500), 0.025);
  EXPECT_DOUBLE_EQ(instance_noise_at(info, 1000), 0.01);
  EXPECT_DOUBLE_EQ(instance_noise_at(info, 5000), 0.01);  // a fine-tune past the planned steps
  info.instance_noise_final = 0.04;
  EXPECT_DOUBLE_EQ(instance_noise_at(info, 700), 0.04);
  EXPECT_DOUBLE_EQ(instance_noise_at(TrainingInfo{}, 3), 0.0);
}

// The points get noise of the asked spread; an outline discriminator's class one-hot after
// them does not (a blurred class would be another class's input).
TEST(Training, InstanceNoiseBlursThePointsAndLeavesTheClassExact) {
  const int rows = 400, points = 22, classes = 9;
  Mat<float> in = Mat<float>::Zero(rows, points + classes);
  for (int r = 0; r < rows; ++r) in(r, points + r % classes) = 1;
  const Mat<float> before = in;
  Rng rng(7);
  add_instance_noise(in, points, 0.1, rng);
  double sum = 0, sq = 0;
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < points; ++c) sum += in(r, c), sq += in(r, c) * in(r, c);
    for (int c = points; c < points + classes; ++c) EXPECT_EQ(in(r, c), before(r, c));
  }
  const double n = rows * points, mean = sum / n, sd = std::sqrt(sq / n - mean * mean);
  EXPECT_NEAR(mean, 0.0, 0.01);
  EXPECT_NEAR(sd, 0.1, 0.005);
}

// The gradient penalty is added to D's step only: the first step's L_rec and L_D are those of
// the run without it (D's losses are taken before its update), its penalty is positive, and
// D's weights after the step differ. At 0 it is not computed: the run is the one without.
TEST(Training, GradientPenaltyChangesDsStepOnTheSameBatchAndZeroIsTheRunWithout) {
  for (const DiscriminatorInput input : {DiscriminatorInput::window, DiscriminatorInput::outline}) {
    TrainingInfo info;
    info.steps = 10;
    info.pool_per_class = 4;
    ModelConfig config;
    config.discriminator_input = input;
    Trainer plain(config, info);
    TrainingInfo zero = info;
    zero.gradient_penalty = 0;
    Trainer none(config, zero);
    TrainingInfo penalised = info;
    penalised.gradient_penalty = 10;
    Trainer r1(config, penalised);
    const StepLosses p = plain.step(), z = none.step(), q = r1.step();
    EXPECT_EQ(q.rec, p.rec);
    EXPECT_EQ(q.d, p.d);
    EXPECT_GT(q.penalty, 0.0);
    EXPECT_EQ(p.penalty, 0.0);
    EXPECT_NE(r1.snapshot().discriminator->params, plain.snapshot().discriminator->params);
    EXPECT_NE(r1.step().g, plain.step().g);
    none.step();
    testing_support::expect_the_same_run(plain, none, 3);
  }
}

}  // namespace
}  // namespace gancnmp
