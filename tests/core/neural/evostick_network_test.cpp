#include "core/neural/evostick_network.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace automode {
namespace {

constexpr double kPi = std::numbers::pi;
using Inputs = std::array<double, kEvoInputs>;

ReferenceModel12 model(std::vector<RabPacket> packets = {}, double ground = 0.498, int steps = 1) {
  ReferenceModel12 rm;
  rm.reset(1);
  RawReadings r;
  r.ground = {ground, ground, ground};
  for (int i = 0; i < steps; ++i) {
    r.packets = packets;
    rm.update(r);
  }
  return rm;
}

Inputs inputs_of(const ReferenceModel12& rm) {
  RandomStream evo(1, StreamKind::EvoGround, 1);
  return evostick_inputs(rm, evo);
}

// ---- outputs (design-methods.md §8.1) ---------------------------------------------------------

TEST(EvoStick, ZeroWeightsStandStill) {
  EvoWeights w{};
  Inputs x{};
  x.fill(0.7);
  // s = 0 → y = 1/2 → v = 0.12·(2·0.5 − 1) = 0
  const WheelCommand c = evostick_outputs(w, x);
  EXPECT_EQ(c.left, 0.0);
  EXPECT_EQ(c.right, 0.0);
}

TEST(EvoStick, OutputFormulaHandValues) {
  EvoWeights w{};
  Inputs x{};
  x[24] = 1;     // bias
  x[0] = 0.3;    // prox₁
  w[24] = 0.5;   // left: s₀ = 0.5·1 = 0.5
  w[25] = -1.0;  // right: w[1·25 + 0] · x₀ = −0.3
  // y₀ = 1/(1 + e^(−4.924273·0.5)) = 1/(1 + 0.085262) = 0.921443 → v_l = 0.12·(2·0.921443 − 1) = 0.101147
  // y₁ = 1/(1 + e^(4.924273·0.3)) = 1/(1 + 4.38112) = 0.185835 → v_r = 0.12·(2·0.185835 − 1) = −0.075399
  const WheelCommand c = evostick_outputs(w, x);
  EXPECT_NEAR(c.left, 0.101147, 1e-6);
  EXPECT_NEAR(c.right, -0.075399, 1e-6);
}

TEST(EvoStick, WeightIndexIsOutputTimes25PlusInput) {
  EvoWeights w{};
  Inputs x{};
  x[19] = 1;
  w[19] = 5;  // left from input 19 only
  const WheelCommand c = evostick_outputs(w, x);
  // s₀ = 5: y₀ = 1/(1 + e^−24.62) ≈ 1 → 0.12; s₁ = 0 → 0
  EXPECT_NEAR(c.left, 0.12, 1e-9);
  EXPECT_EQ(c.right, 0.0);
}

TEST(EvoStick, OutputsStayWithinVmax) {
  EvoWeights w;
  w.fill(-5);
  Inputs x;
  x.fill(1);
  const WheelCommand c = evostick_outputs(w, x);
  EXPECT_NEAR(c.left, -0.12, 1e-12);
  EXPECT_GE(c.left, -0.12);
  EXPECT_NEAR(c.right, -0.12, 1e-12);
}

// ---- inputs (design-methods.md §8.2) ----------------------------------------------------------

TEST(EvoStick, RawProximityAndLightPassedThrough) {
  ReferenceModel12 rm;
  rm.reset(1);
  RawReadings r;
  r.ground = {0.5, 0.5, 0.5};
  for (int i = 0; i < 8; ++i) {
    r.proximity[i] = 0.1 + 0.1 * i;
    r.light[i] = 0.05 * i;
  }
  rm.update(r);
  const Inputs x = inputs_of(rm);
  for (int i = 0; i < 8; ++i) {
    EXPECT_EQ(x[i], 0.1 + 0.1 * i) << i;
    EXPECT_EQ(x[8 + i], 0.05 * i) << i;  // raw, not RM1.2's binary light
  }
}

TEST(EvoStick, BiasInputIsOne) { EXPECT_EQ(inputs_of(model())[24], 1.0); }

TEST(EvoStick, NeighbourInput) {
  // 1 − 2/(1 + eⁿ): n = 0..5 → 0, 0.462, 0.762, 0.905, 0.964, 0.987
  const double expected[] = {0, 0.462, 0.762, 0.905, 0.964, 0.987};
  for (int n = 0; n <= 5; ++n) {
    std::vector<RabPacket> packets;
    for (int k = 0; k < n; ++k) packets.push_back({static_cast<uint8_t>(k + 2), 20, 0.5 + 0.2 * k});
    const ReferenceModel12 rm = model(packets);
    ASSERT_EQ(rm.neighbours(), n);
    EXPECT_NEAR(inputs_of(rm)[19], expected[n], 5e-4) << "n = " << n;
  }
}

TEST(EvoStick, RabProjectionsOnTheFourDiagonals) {
  // one packet at 90°, range 0: rab(1) = (0, 1), |V| = 1 → length 2/(1 + e^−1) − 1 = 0.462117
  // projections: 45°: 0.462117·sin 45° = 0.326766; 135°: 0.326766; 225°, 315°: negative → 0
  const Inputs x = inputs_of(model({{2, 0, kPi / 2}}));
  EXPECT_NEAR(x[20], 0.326766, 1e-6);
  EXPECT_NEAR(x[21], 0.326766, 1e-6);
  EXPECT_EQ(x[22], 0.0);
  EXPECT_EQ(x[23], 0.0);
}

TEST(EvoStick, RabProjectionAlongADiagonal) {
  // packet at −45° (315°), range 0: V = 0.462117·u(−45°): input 23 gets it all, 45° and 225° are
  // orthogonal (≈ 0), 135° opposite (0)
  const Inputs x = inputs_of(model({{2, 0, -kPi / 4}}));
  EXPECT_NEAR(x[20], 0.0, 1e-12);
  EXPECT_EQ(x[21], 0.0);
  EXPECT_NEAR(x[22], 0.0, 1e-12);
  EXPECT_NEAR(x[23], 0.462117, 1e-6);
}

TEST(EvoStick, RabBehindFeedsTheRearInputs) {
  // bearing π, range 30: |V| = 1/31 → 2/(1 + e^(−1/31)) − 1 = 0.0161276; on 135° and 225°: ×cos 45°
  const Inputs x = inputs_of(model({{2, 30, kPi}}));
  EXPECT_EQ(x[20], 0.0);
  EXPECT_NEAR(x[21], 0.0161276 * std::sqrt(0.5), 1e-7);
  EXPECT_NEAR(x[22], 0.0161276 * std::sqrt(0.5), 1e-7);
  EXPECT_EQ(x[23], 0.0);
}

TEST(EvoStick, NoNeighboursGivesZeroRabInputs) {
  const Inputs x = inputs_of(model());
  for (int k = 19; k <= 23; ++k) EXPECT_EQ(x[k], 0.0) << k;
}

TEST(EvoStick, BlackAndWhiteGroundWithoutDraws) {
  // 4 steps of black (12 readings > 10) → g = 0 → inputs 0; likewise white → 1
  for (double reading : {0.0, 1.0}) {
    const ReferenceModel12 rm = model({}, reading, 4);
    ASSERT_EQ(rm.ground(), reading);
    RandomStream evo(2, StreamKind::EvoGround, 1), twin(2, StreamKind::EvoGround, 1);
    const Inputs x = evostick_inputs(rm, evo);
    for (int k = 16; k <= 18; ++k) EXPECT_EQ(x[k], reading) << k;
    EXPECT_EQ(evo.next(), twin.next());
  }
}

TEST(EvoStick, GrayGroundDrawsClippedNormalPerSensor) {
  // the first 3 steps are gray whatever the floor; a gray floor stays gray
  const ReferenceModel12 rm = model({}, 0.498, 5);
  ASSERT_EQ(rm.ground(), 0.5);
  RandomStream evo(3, StreamKind::EvoGround, 1), twin(3, StreamKind::EvoGround, 1);
  const double mean[3] = {0.407, 0.342, 0.423}, sd[3] = {0.184, 0.119, 0.179};
  for (int step = 0; step < 200; ++step) {
    const Inputs x = evostick_inputs(rm, evo);
    // left, centre, right in that order, one N(0, 1) each, clipped to [0, 1]
    for (int k = 0; k < 3; ++k) {
      const double expected = std::fmin(1.0, std::fmax(0.0, mean[k] + sd[k] * twin.normal()));
      EXPECT_EQ(x[16 + k], expected) << "step " << step << " sensor " << k;
    }
  }
}

TEST(EvoStick, GrayGroundStatistics) {
  const ReferenceModel12 rm = model();
  RandomStream evo(4, StreamKind::EvoGround, 1);
  // P(N(μ, σ²) < 0): left Φ(−2.212) = 0.0135, centre Φ(−2.874) = 0.0020, right Φ(−2.363) = 0.0091
  const double zero_fraction[3] = {0.0135, 0.0020, 0.0091};
  const int n = 100000;
  double sum[3] = {}, sum2[3] = {};
  int zeros[3] = {};
  for (int i = 0; i < n; ++i) {
    const Inputs x = evostick_inputs(rm, evo);
    for (int k = 0; k < 3; ++k) {
      const double g = x[16 + k];
      ASSERT_GE(g, 0.0);
      ASSERT_LE(g, 1.0);
      sum[k] += g;
      sum2[k] += g * g;
      zeros[k] += g == 0.0;
    }
  }
  // moments of clip(N(μ, σ²), 0, 1) by numerical integration: means 0.4078, 0.3421, 0.4235;
  // sds 0.1817, 0.1188, 0.1774 (clipping at 0 moves them by < 0.001 and < 0.003)
  const double clipped_mean[3] = {0.4078, 0.3421, 0.4235}, clipped_sd[3] = {0.1817, 0.1188, 0.1774};
  for (int k = 0; k < 3; ++k) {
    const double m = sum[k] / n;
    EXPECT_NEAR(m, clipped_mean[k], 0.003) << k;
    EXPECT_NEAR(std::sqrt(sum2[k] / n - m * m), clipped_sd[k], 0.002) << k;
    EXPECT_NEAR(static_cast<double>(zeros[k]) / n, zero_fraction[k], 0.0015) << k;
  }
}

}  // namespace
}  // namespace automode
