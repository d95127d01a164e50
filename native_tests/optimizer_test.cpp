// Adam against a step computed by hand, and determinism of training for a given seed.
#include <gtest/gtest.h>

#include <cmath>

#include "adam.hpp"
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

}  // namespace
}  // namespace gancnmp
