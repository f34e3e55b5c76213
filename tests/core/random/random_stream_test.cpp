#include "core/random/random_stream.h"

#include <gtest/gtest.h>

namespace automode {
namespace {

TEST(RandomStream, SameTripleGivesSameStream) {
  RandomStream a(42, StreamKind::Prox, 3), b(42, StreamKind::Prox, 3);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(a.next(), b.next());
}

TEST(RandomStream, DifferentKindOrRobotGivesDifferentStream) {
  RandomStream a(42, StreamKind::Prox, 3), b(42, StreamKind::Light, 3), c(42, StreamKind::Prox, 4);
  uint64_t x = a.next();
  EXPECT_NE(x, b.next());
  EXPECT_NE(x, c.next());
}

TEST(RandomStream, UniformMomentsAndRange) {
  RandomStream r(7, StreamKind::Control, 1);
  double sum = 0, sum2 = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    double u = r.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    sum2 += u * u;
  }
  EXPECT_NEAR(sum / n, 0.5, 0.005);
  EXPECT_NEAR(sum2 / n - (sum / n) * (sum / n), 1.0 / 12, 0.002);
}

TEST(RandomStream, NormalMoments) {
  RandomStream r(9, StreamKind::Wheels, 2);
  double sum = 0, sum2 = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    double z = r.normal();
    sum += z;
    sum2 += z * z;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.01);
  EXPECT_NEAR(sum2 / n, 1.0, 0.01);
}

TEST(RandomStream, IntegerBelowCoversRange) {
  RandomStream r(3, StreamKind::Control, 1);
  int counts[5] = {};
  for (int i = 0; i < 50000; ++i) counts[r.below(5)]++;
  for (int c : counts) EXPECT_NEAR(c, 10000, 400);
  EXPECT_EQ(r.below(0), 0);
}

TEST(RandomStream, ShuffleIsAPermutation) {
  RandomStream r(5, StreamKind::Control, 1);
  int v[6] = {0, 1, 2, 3, 4, 5};
  r.shuffle(v, 6);
  int seen = 0;
  for (int x : v) seen |= 1 << x;
  EXPECT_EQ(seen, 63);
}

}  // namespace
}  // namespace automode
