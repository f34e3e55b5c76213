#include "core/rm1/reference_model_1_2.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "core/random/random_stream.h"

namespace automode {
namespace {

constexpr double kPi = std::numbers::pi;
// sensor angles of robot-model.md §5.1, written as the spec's "π divided by" column
constexpr double kAngle[8] = {kPi / 10.5884, kPi / 3.5999, kPi / 2,      kPi / 1.2,
                              kPi / 0.8571,  kPi / 0.6667, kPi / 0.5806, kPi / 0.5247};

RawReadings gray_readings() {
  RawReadings r;
  r.ground = {0.5, 0.5, 0.5};
  return r;
}

RawReadings ground_readings(double a, double b, double c) {
  RawReadings r;
  r.ground = {a, b, c};
  return r;
}

ReferenceModel12 fresh(uint8_t id = 1) {
  ReferenceModel12 rm;
  rm.reset(id);
  return rm;
}

void update_with_packets(ReferenceModel12& rm, const std::vector<RabPacket>& packets) {
  RawReadings r = gray_readings();
  r.packets = packets;
  rm.update(r);
}

// ---- prox() -----------------------------------------------------------------------------------

TEST(ReferenceModel12, ProxSingleSensorKeepsLengthAndAngle) {
  ReferenceModel12 rm = fresh();
  RawReadings r = gray_readings();
  r.proximity[2] = 0.3;  // sensor at 90°: S = 0.3·u(90°)
  rm.update(r);
  EXPECT_NEAR(rm.prox().value, 0.3, 1e-12);
  EXPECT_NEAR(rm.prox().angle, kPi / 2, 1e-12);
}

TEST(ReferenceModel12, ProxTwoSensorsSumAsVectors) {
  ReferenceModel12 rm = fresh();
  RawReadings r = gray_readings();
  r.proximity[0] = 0.5;  // 17°
  r.proximity[1] = 0.5;  // 50°
  rm.update(r);
  // |S| = 0.5·2·cos((50° − 17°)/2) = cos(16.5°) = 0.95882; angle = (17° + 50°)/2 = 33.5° = 0.58469 rad
  EXPECT_NEAR(rm.prox().value, 0.95882, 1e-4);
  EXPECT_NEAR(rm.prox().angle, (kAngle[0] + kAngle[1]) / 2, 1e-9);
}

TEST(ReferenceModel12, ProxLengthClippedToOne) {
  ReferenceModel12 rm = fresh();
  RawReadings r = gray_readings();
  r.proximity[0] = 1;  // 17°
  r.proximity[1] = 1;  // 50°
  r.proximity[7] = 1;  // 343°
  rm.update(r);
  // S = (0.9563 + 0.6428 + 0.9563, 0.2924 + 0.7660 − 0.2924) = (2.5554, 0.7660): |S| = 2.668 → 1,
  // angle = atan(0.7660 / 2.5554) = 16.7° = 0.2915 rad
  EXPECT_DOUBLE_EQ(rm.prox().value, 1.0);
  EXPECT_NEAR(rm.prox().angle, 0.2915, 1e-3);
  // the plain-vector form has the same (clipped) length and direction
  const Vec2 v = rm.prox_vector();
  EXPECT_NEAR(length(v), 1.0, 1e-12);
  EXPECT_NEAR(angle_of(v), rm.prox().angle, 1e-12);
}

TEST(ReferenceModel12, ProxOfNothingIsZero) {
  ReferenceModel12 rm = fresh();
  rm.update(gray_readings());
  EXPECT_EQ(rm.prox().value, 0.0);
  EXPECT_EQ(length(rm.prox_vector()), 0.0);
}

// ---- light() ----------------------------------------------------------------------------------

TEST(ReferenceModel12, LightIsBinaryAtThreshold0Point2) {
  ReferenceModel12 rm = fresh();
  RawReadings r = gray_readings();
  r.light[2] = 0.19;  // not > 0.2: nothing perceived
  rm.update(r);
  EXPECT_EQ(rm.light().value, 0.0);
  EXPECT_EQ(rm.light().angle, 0.0);
  EXPECT_EQ(length(rm.light_vector()), 0.0);

  r.light[2] = 0.21;  // > 0.2: magnitude 1, not 0.21
  rm.update(r);
  EXPECT_EQ(rm.light().value, 1.0);
  EXPECT_NEAR(rm.light().angle, kPi / 2, 1e-12);
  EXPECT_NEAR(length(rm.light_vector()), 1.0, 1e-12);
}

TEST(ReferenceModel12, LightNeedsOneSensorAboveThresholdNotTheSum) {
  ReferenceModel12 rm = fresh();
  RawReadings r = gray_readings();
  r.light[0] = 0.19;
  r.light[1] = 0.19;
  r.light[7] = 0.19;  // sum 0.57, but no single reading > 0.2
  rm.update(r);
  EXPECT_EQ(rm.light().value, 0.0);
}

TEST(ReferenceModel12, LightAngleFromWeightedSumOfAllSensors) {
  ReferenceModel12 rm = fresh();
  RawReadings r = gray_readings();
  r.light[0] = 0.3;  // 17°, above threshold
  r.light[1] = 0.1;  // 50°, below threshold, still weighs in the angle
  rm.update(r);
  // Σ = 0.3·(0.95630, 0.29237) + 0.1·(0.64279, 0.76604) = (0.35117, 0.16431): angle 25.07° = 0.43765 rad
  EXPECT_EQ(rm.light().value, 1.0);
  EXPECT_NEAR(rm.light().angle, 0.43765, 1e-4);
  EXPECT_NEAR(angle_of(rm.light_vector()), 0.43765, 1e-4);
}

// ---- ground() ---------------------------------------------------------------------------------

TEST(ReferenceModel12, GroundFirstThreeStepsAlwaysGray) {
  ReferenceModel12 rm = fresh();
  EXPECT_EQ(rm.ground(), 0.5);
  // 3 steps of black: 9 black readings, not > 10
  for (int step = 1; step <= 3; ++step) {
    rm.update(ground_readings(0, 0, 0));
    EXPECT_EQ(rm.ground(), 0.5) << "step " << step;
  }
  // step 4: 12 black readings > 10
  rm.update(ground_readings(0, 0, 0));
  EXPECT_EQ(rm.ground(), 0.0);
}

TEST(ReferenceModel12, GroundWhiteAfterElevenReadings) {
  ReferenceModel12 rm = fresh();
  for (int step = 1; step <= 3; ++step) {
    rm.update(ground_readings(1, 1, 1));
    EXPECT_EQ(rm.ground(), 0.5);
  }
  rm.update(ground_readings(1, 1, 1));
  EXPECT_EQ(rm.ground(), 1.0);
}

TEST(ReferenceModel12, GroundNeedsMoreThanTenOfFifteen) {
  ReferenceModel12 rm = fresh();
  for (int step = 0; step < 3; ++step) rm.update(ground_readings(0, 0, 0));  // 9 black
  rm.update(ground_readings(0, 0.5, 0.5));                                    // 10 black of 12
  EXPECT_EQ(rm.ground(), 0.5);
  rm.update(ground_readings(0, 0.5, 0.5));  // 11 black of 15
  EXPECT_EQ(rm.ground(), 0.0);
  // step 6 drops step 1's three black readings: 3 + 3 + 1 + 1 + 0 = 8 black
  rm.update(ground_readings(0.5, 0.5, 0.5));
  EXPECT_EQ(rm.ground(), 0.5);
}

TEST(ReferenceModel12, GroundWindowHoldsFiveSteps) {
  ReferenceModel12 rm = fresh();
  for (int step = 0; step < 5; ++step) rm.update(ground_readings(0, 0, 0));
  EXPECT_EQ(rm.ground(), 0.0);
  // gray steps push black out: after 2 gray steps 9 black remain (not > 10)
  rm.update(ground_readings(0.5, 0.5, 0.5));
  EXPECT_EQ(rm.ground(), 0.0);  // 12 black
  rm.update(ground_readings(0.5, 0.5, 0.5));
  EXPECT_EQ(rm.ground(), 0.5);  // 9 black
}

TEST(ReferenceModel12, GroundThresholdsAreStrict) {
  struct Case {
    double reading;
    double expected;
  };
  // black: < 0.03; white: > 0.85
  const Case cases[] = {{0.029, 0.0}, {0.03, 0.5}, {0.85, 0.5}, {0.851, 1.0}, {0.498, 0.5}};
  for (const Case& c : cases) {
    ReferenceModel12 rm = fresh();
    for (int step = 0; step < 5; ++step) rm.update(ground_readings(c.reading, c.reading, c.reading));
    EXPECT_EQ(rm.ground(), c.expected) << "reading " << c.reading;
  }
}

TEST(ReferenceModel12, GroundBlackFloorWithNoiseIsBlack83Point6PercentOfSteps) {
  // reading = clip(0 + U(−0.05, 0.05)) < 0.03 with probability 0.08/0.1 = 0.8;
  // P(Bin(15, 0.8) ≥ 11) = 0.8358 per step once the window is full
  RandomStream noise(20240611, StreamKind::Ground, 1);
  ReferenceModel12 rm = fresh();
  auto reading = [&] { return std::fmax(0.0, noise.uniform(-0.05, 0.05)); };
  for (int step = 0; step < 5; ++step) rm.update(ground_readings(reading(), reading(), reading()));
  const int steps = 100000;
  int black = 0;
  for (int step = 0; step < steps; ++step) {
    const double a = reading(), b = reading(), c = reading();
    rm.update(ground_readings(a, b, c));
    ASSERT_NE(rm.ground(), 1.0);
    black += rm.ground() == 0.0;
  }
  EXPECT_NEAR(static_cast<double>(black) / steps, 0.836, 0.01);
}

TEST(ReferenceModel12, GroundWindowStartsEmptyAfterReset) {
  ReferenceModel12 rm = fresh();
  for (int step = 0; step < 5; ++step) rm.update(ground_readings(0, 0, 0));
  ASSERT_EQ(rm.ground(), 0.0);
  rm.reset(1);
  EXPECT_EQ(rm.ground(), 0.5);
  rm.update(ground_readings(0, 0, 0));
  EXPECT_EQ(rm.ground(), 0.5);  // 3 readings only: the previous run's are gone
}

// ---- neighbours() -----------------------------------------------------------------------------

TEST(ReferenceModel12, NeighboursCountsDistinctSendersOwnIdExcluded) {
  ReferenceModel12 rm = fresh(3);
  update_with_packets(rm, {{1, 20, 0.5}, {2, 20, -0.5}, {2, 25, -0.4}, {3, 10, 1.0}, {5, 30, 2.0}});
  // senders 1, 2, 5; the own id 3 does not count; sender 2 twice counts once
  EXPECT_EQ(rm.neighbours(), 3);
  EXPECT_EQ(rm.current_packets().size(), 3u);
}

TEST(ReferenceModel12, CurrentPacketsAreTheDistinctSendersInIdOrder) {
  ReferenceModel12 rm = fresh(1);
  // the reference's map iterates by sender id; the last packet of a sender is its entry
  update_with_packets(rm, {{7, 20, 0.5}, {3, 25, -0.4}, {7, 40, 0.6}, {5, 10, 1.0}});
  const auto current = rm.current_packets();
  ASSERT_EQ(current.size(), 3u);
  EXPECT_EQ(current[0].sender, 3);
  EXPECT_EQ(current[1].sender, 5);
  EXPECT_EQ(current[2].sender, 7);
  EXPECT_EQ(current[2].range_cm, 40.0);
  EXPECT_EQ(current[2].bearing, 0.6);
}

TEST(ReferenceModel12, NeighboursCountsThisTickOnly) {
  ReferenceModel12 rm = fresh(1);
  update_with_packets(rm, {{2, 20, 0.5}, {3, 20, -0.5}});
  EXPECT_EQ(rm.neighbours(), 2);
  update_with_packets(rm, {});
  EXPECT_EQ(rm.neighbours(), 0);  // although the buffer still holds last tick's packets
  EXPECT_GT(rm.rab(1).value, 0.0);
  update_with_packets(rm, {{4, 20, 0.5}});
  EXPECT_EQ(rm.neighbours(), 1);
}

TEST(ReferenceModel12, ZeroBearingFirstPacketIsRefused) {
  ReferenceModel12 rm = fresh(1);
  update_with_packets(rm, {{2, 30, 0.0}});
  EXPECT_EQ(rm.neighbours(), 0);
  EXPECT_EQ(rm.rab(1).value, 0.0);
}

TEST(ReferenceModel12, ZeroBearingFirstPacketRefusedButLaterPacketOfSameSenderAccepted) {
  ReferenceModel12 rm = fresh(1);
  // the refused first packet leaves the sender absent, so its second packet is a first insertion
  update_with_packets(rm, {{2, 30, 0.0}, {2, 30, kPi / 2}});
  EXPECT_EQ(rm.neighbours(), 1);
  // only the second packet is buffered: 1/31 at 90°
  EXPECT_NEAR(rm.rab(1).value, 1.0 / 31, 1e-12);
  EXPECT_NEAR(rm.rab(1).angle, kPi / 2, 1e-12);
}

TEST(ReferenceModel12, LaterZeroBearingPacketOverwritesSameSender) {
  ReferenceModel12 rm = fresh(1);
  update_with_packets(rm, {{2, 10, kPi / 2}, {2, 30, 0.0}});
  EXPECT_EQ(rm.neighbours(), 1);
  // the entry is the second packet: 1/(1 + 30) at bearing 0, not 1/11 at 90°
  const Vec2 v = rm.rab_vector(1);
  EXPECT_NEAR(v.x, 1.0 / 31, 1e-12);
  EXPECT_NEAR(v.y, 0.0, 1e-12);
}

// ---- rab(α) -----------------------------------------------------------------------------------

TEST(ReferenceModel12, RabIsAlphaOverOnePlusRangeInCm) {
  ReferenceModel12 rm = fresh(1);
  // 30 cm body gap (centre distance 0.37 m): α/31
  update_with_packets(rm, {{2, 30, kPi / 2}});
  EXPECT_NEAR(rm.rab(1).value, 1.0 / 31, 1e-12);
  EXPECT_NEAR(rm.rab(2).value, 2.0 / 31, 1e-12);
  EXPECT_NEAR(rm.rab(2).angle, kPi / 2, 1e-12);
  const Vec2 v = rm.rab_vector(2);
  EXPECT_NEAR(v.x, 0.0, 1e-12);
  EXPECT_NEAR(v.y, 2.0 / 31, 1e-12);
}

TEST(ReferenceModel12, RabSumsPacketsAsVectors) {
  ReferenceModel12 rm = fresh(1);
  // 1/(1+9) at 90° and 1/(1+19) at −90°: V = (0, 0.1 − 0.05)
  update_with_packets(rm, {{2, 9, kPi / 2}, {3, 19, -kPi / 2}});
  EXPECT_NEAR(rm.rab(1).value, 0.05, 1e-12);
  EXPECT_NEAR(rm.rab(1).angle, kPi / 2, 1e-9);
  // 1/(1+0) at 0.5 rad and 1/(1+1) at −π/2: V = (cos 0.5, sin 0.5 − 0.5) = (0.87758, −0.02057)
  ReferenceModel12 rm2 = fresh(1);
  update_with_packets(rm2, {{2, 0, 0.5}, {3, 1, -kPi / 2}});
  EXPECT_NEAR(rm2.rab(1).value, std::hypot(0.87758, -0.02057), 1e-5);
  EXPECT_NEAR(rm2.rab(1).angle, std::atan2(-0.02057, 0.87758), 1e-4);
}

TEST(ReferenceModel12, RabKeepsSeveralPacketsPerNeighbour) {
  ReferenceModel12 rm = fresh(1);
  update_with_packets(rm, {{2, 30, kPi / 2}});
  update_with_packets(rm, {{2, 30, kPi / 2}});
  // two buffered entries of the same sender: 2 × 1/31
  EXPECT_NEAR(rm.rab(1).value, 2.0 / 31, 1e-12);
  EXPECT_EQ(rm.neighbours(), 1);
}

TEST(ReferenceModel12, RabOwnIdIgnored) {
  ReferenceModel12 rm = fresh(2);
  update_with_packets(rm, {{2, 0, kPi / 2}});
  EXPECT_EQ(rm.rab(1).value, 0.0);
}

TEST(ReferenceModel12, RabPacketContributesForElevenSteps) {
  ReferenceModel12 rm = fresh(1);
  // received at step c = 0; present in steps 0..10, gone at step 11
  update_with_packets(rm, {{2, 30, kPi / 2}});
  EXPECT_NEAR(rm.rab(1).value, 1.0 / 31, 1e-12);
  for (int c = 1; c <= 10; ++c) {
    update_with_packets(rm, {});
    EXPECT_NEAR(rm.rab(1).value, 1.0 / 31, 1e-12) << "step c+" << c;
  }
  update_with_packets(rm, {});
  EXPECT_EQ(rm.rab(1).value, 0.0) << "step c+11";
}

TEST(ReferenceModel12, RabBufferWindowLaterInTheRun) {
  ReferenceModel12 rm = fresh(1);
  for (int c = 0; c < 12; ++c) update_with_packets(rm, {});
  // c = 12: a packet at 90°; c = 15: a packet at −90°, 1/(1+9) = 0.1 each
  update_with_packets(rm, {{2, 9, kPi / 2}});                                        // c = 12
  for (int c = 13; c <= 14; ++c) update_with_packets(rm, {});                        // c = 13, 14
  update_with_packets(rm, {{3, 19, -kPi / 2}});                                      // c = 15: 0.1 − 0.05
  EXPECT_NEAR(rm.rab(1).vector().y, 0.05, 1e-12);
  for (int c = 16; c <= 22; ++c) update_with_packets(rm, {});                        // c = 22: both present
  EXPECT_NEAR(rm.rab(1).vector().y, 0.05, 1e-12);
  update_with_packets(rm, {});                                                       // c = 23: first gone
  EXPECT_NEAR(rm.rab(1).vector().y, -0.05, 1e-12);
  for (int c = 24; c <= 25; ++c) update_with_packets(rm, {});                        // c = 25: second still
  EXPECT_NEAR(rm.rab(1).vector().y, -0.05, 1e-12);
  update_with_packets(rm, {});                                                       // c = 26: gone
  EXPECT_EQ(rm.rab(1).value, 0.0);
}

TEST(ReferenceModel12, ResetEmptiesTheRabBuffer) {
  ReferenceModel12 rm = fresh(1);
  update_with_packets(rm, {{2, 30, kPi / 2}});
  ASSERT_GT(rm.rab(1).value, 0.0);
  rm.reset(1);
  EXPECT_EQ(rm.rab(1).value, 0.0);
  EXPECT_EQ(rm.neighbours(), 0);
}

TEST(ReferenceModel12, VmaxIsTwelveCentimetresPerSecond) {
  ReferenceModel12 rm = fresh();
  EXPECT_EQ(rm.vmax(), 0.12);
}

TEST(ReferenceModel12, RawReadingsPassedThrough) {
  ReferenceModel12 rm = fresh();
  RawReadings r = gray_readings();
  for (int i = 0; i < 8; ++i) {
    r.proximity[i] = 0.1 * i;
    r.light[i] = 0.05 * i;
  }
  rm.update(r);
  for (int i = 0; i < 8; ++i) {
    EXPECT_EQ(rm.raw_proximity()[i], 0.1 * i);
    EXPECT_EQ(rm.raw_light()[i], 0.05 * i);
  }
}

}  // namespace
}  // namespace automode
