#include "core/modules/conditions.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace automode {
namespace {

// a model whose ground() is the window decision of 5 steps of the given reading
ReferenceModel12 floor_model(double reading) {
  ReferenceModel12 rm;
  rm.reset(1);
  RawReadings r;
  r.ground = {reading, reading, reading};
  for (int i = 0; i < 5; ++i) rm.update(r);
  return rm;
}

// a model hearing n distinct neighbours this tick
ReferenceModel12 neighbour_model(int n) {
  ReferenceModel12 rm;
  rm.reset(1);
  std::vector<RabPacket> packets;
  for (int k = 0; k < n; ++k) packets.push_back({static_cast<uint8_t>(k + 2), 20, 0.3 + 0.1 * k});
  RawReadings r;
  r.ground = {0.5, 0.5, 0.5};
  r.packets = packets;
  rm.update(r);
  return rm;
}

ConditionParams beta(double b) {
  ConditionParams p;
  p.beta = b;
  return p;
}

ConditionParams count(int xi, double eta) {
  ConditionParams p;
  p.xi = xi;
  p.eta = eta;
  return p;
}

// ---- floor conditions (modules-and-fsm.md §3: g ≤ 0.1 black, 0.1 < g < 0.95 gray, g ≥ 0.95 white) --

TEST(Conditions, FloorModelsGiveTheThreeGroundValues) {
  ASSERT_EQ(floor_model(0.0).ground(), 0.0);
  ASSERT_EQ(floor_model(0.498).ground(), 0.5);
  ASSERT_EQ(floor_model(1.0).ground(), 1.0);
}

TEST(Conditions, FloorConditionFiresOnlyOnItsColour) {
  struct Case {
    int condition;
    double reading;
    bool matches;
  };
  const Case cases[] = {
      {kBlackFloor, 0.0, true},  {kBlackFloor, 0.498, false}, {kBlackFloor, 1.0, false},
      {kGrayFloor, 0.0, false},  {kGrayFloor, 0.498, true},   {kGrayFloor, 1.0, false},
      {kWhiteFloor, 0.0, false}, {kWhiteFloor, 0.498, false}, {kWhiteFloor, 1.0, true},
  };
  for (const Case& c : cases) {
    const ReferenceModel12 rm = floor_model(c.reading);
    RandomStream control(7, StreamKind::Control, 1), twin(7, StreamKind::Control, 1);
    // β = 1: fires whenever the colour matches (u < 1 always)
    EXPECT_EQ(condition_fires(c.condition, beta(1.0), rm, control), c.matches)
        << "condition " << c.condition << " on " << c.reading;
    // a match draws one uniform; a mismatch draws nothing
    if (c.matches) twin.uniform();
    EXPECT_EQ(control.next(), twin.next()) << "condition " << c.condition << " on " << c.reading;
  }
}

TEST(Conditions, FloorConditionFiresWithProbabilityBeta) {
  const ReferenceModel12 rm = floor_model(0.0);
  RandomStream control(8, StreamKind::Control, 1), twin(8, StreamKind::Control, 1);
  int fired = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const bool f = condition_fires(kBlackFloor, beta(0.3), rm, control);
    EXPECT_EQ(f, twin.uniform() < 0.3);
    fired += f;
  }
  EXPECT_NEAR(static_cast<double>(fired) / n, 0.3, 0.015);
}

TEST(Conditions, FloorConditionWithBetaZeroNeverFires) {
  const ReferenceModel12 rm = floor_model(1.0);
  RandomStream control(9, StreamKind::Control, 1);
  for (int i = 0; i < 1000; ++i) EXPECT_FALSE(condition_fires(kWhiteFloor, beta(0.0), rm, control));
}

TEST(Conditions, FloorConditionsReadTheFusedGroundValue) {
  // during the first 3 steps ground() is 0.5 even on black: black floor does not fire, gray does
  ReferenceModel12 rm;
  rm.reset(1);
  RawReadings r;
  r.ground = {0, 0, 0};
  rm.update(r);
  RandomStream control(1, StreamKind::Control, 1);
  EXPECT_FALSE(condition_fires(kBlackFloor, beta(1.0), rm, control));
  EXPECT_TRUE(condition_fires(kGrayFloor, beta(1.0), rm, control));
}

// ---- neighbour logistic z(n) = 1 / (1 + exp(η(ξ − n))) --------------------------------------

TEST(Conditions, LogisticIsOneHalfAtXi) {
  for (int xi = 1; xi <= 10; ++xi) EXPECT_DOUBLE_EQ(neighbour_logistic(xi, 7.5, xi), 0.5);
}

TEST(Conditions, LogisticWithEtaZeroIsOneHalf) {
  for (int n = 0; n <= 20; ++n) EXPECT_DOUBLE_EQ(neighbour_logistic(4, 0.0, n), 0.5);
}

TEST(Conditions, LogisticHandValues) {
  // ξ = 3, η = 2, n = 5: 1/(1 + e^(2·(3−5))) = 1/(1 + e^−4) = 0.982014 (ξ − n negative: signed)
  EXPECT_NEAR(neighbour_logistic(3, 2.0, 5), 0.982014, 1e-6);
  // ξ = 3, η = 2, n = 1: 1/(1 + e^4) = 0.017986
  EXPECT_NEAR(neighbour_logistic(3, 2.0, 1), 0.017986, 1e-6);
  // ξ = 4, η = 10.5, n = 0: 1/(1 + e^42) ≈ 5.75e−19
  EXPECT_NEAR(neighbour_logistic(4, 10.5, 0), 5.75e-19, 1e-20);
}

TEST(Conditions, NeighborsCountDrawsAgainstLogistic) {
  // ξ = 3, η = 2 with 5 neighbours: fires iff u < 0.982014
  const ReferenceModel12 rm = neighbour_model(5);
  ASSERT_EQ(rm.neighbours(), 5);
  const double z = 1.0 / (1.0 + std::exp(-4.0));
  RandomStream control(21, StreamKind::Control, 4), twin(21, StreamKind::Control, 4);
  int fired = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const bool f = condition_fires(kNeighborsCount, count(3, 2.0), rm, control);
    EXPECT_EQ(f, twin.uniform() < z);
    fired += f;
  }
  EXPECT_NEAR(static_cast<double>(fired) / n, z, 0.005);
}

TEST(Conditions, InvertedNeighborsCountIsOneMinusZ) {
  // ξ = 3, η = 2 with 5 neighbours: fires iff u < 1 − 0.982014 = 0.017986
  const ReferenceModel12 rm = neighbour_model(5);
  const double q = 1.0 - 1.0 / (1.0 + std::exp(-4.0));
  RandomStream control(22, StreamKind::Control, 4), twin(22, StreamKind::Control, 4);
  int fired = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const bool f = condition_fires(kInvertedNeighborsCount, count(3, 2.0), rm, control);
    EXPECT_EQ(f, twin.uniform() < q);
    fired += f;
  }
  EXPECT_NEAR(static_cast<double>(fired) / n, q, 0.004);
}

TEST(Conditions, NeighborsCountAtXiFiresHalfTheTime) {
  const ReferenceModel12 rm = neighbour_model(2);
  RandomStream control(23, StreamKind::Control, 4), twin(23, StreamKind::Control, 4);
  for (int i = 0; i < 2000; ++i) {
    EXPECT_EQ(condition_fires(kNeighborsCount, count(2, 20.0), rm, control), twin.uniform() < 0.5);
    EXPECT_EQ(condition_fires(kInvertedNeighborsCount, count(2, 20.0), rm, control), twin.uniform() < 0.5);
  }
}

TEST(Conditions, NeighborsCountWithoutNeighboursAndSteepLogistic) {
  // ξ = 4, η = 20, n = 0: z = 1/(1 + e^80) ≈ 0: NeighborsCount never fires, the inverted one always
  const ReferenceModel12 rm = neighbour_model(0);
  RandomStream control(24, StreamKind::Control, 4);
  for (int i = 0; i < 1000; ++i) {
    EXPECT_FALSE(condition_fires(kNeighborsCount, count(4, 20.0), rm, control));
    EXPECT_TRUE(condition_fires(kInvertedNeighborsCount, count(4, 20.0), rm, control));
  }
}

// ---- fixed probability -----------------------------------------------------------------------

TEST(Conditions, FixedProbabilityIsBeta) {
  const ReferenceModel12 rm = floor_model(0.498);
  RandomStream control(25, StreamKind::Control, 1), twin(25, StreamKind::Control, 1);
  int fired = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const bool f = condition_fires(kFixedProbability, beta(0.25), rm, control);
    EXPECT_EQ(f, twin.uniform() < 0.25);
    fired += f;
  }
  EXPECT_NEAR(static_cast<double>(fired) / n, 0.25, 0.015);
}

TEST(Conditions, FixedProbabilityOneAlwaysFiresZeroNever) {
  const ReferenceModel12 rm = floor_model(0.0);
  RandomStream control(26, StreamKind::Control, 1);
  for (int i = 0; i < 1000; ++i) {
    EXPECT_TRUE(condition_fires(kFixedProbability, beta(1.0), rm, control));
    EXPECT_FALSE(condition_fires(kFixedProbability, beta(0.0), rm, control));
  }
}

}  // namespace
}  // namespace automode
