#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "tmprl/sim/rng.hpp"

using tmprl::sim::deriveSeed;
using tmprl::sim::Rng;

TEST(Rng, SameSeedSameSequence) {
  Rng a(42), b(42);
  for (int i = 0; i < 1000; ++i) ASSERT_EQ(a.next(), b.next());
}

TEST(Rng, NamedStreamsDiffer) {
  Rng doors = Rng::stream(7, "doors"), lidar = Rng::stream(7, "lidar");
  int equal = 0;
  for (int i = 0; i < 1000; ++i) equal += doors.next() == lidar.next();
  EXPECT_EQ(equal, 0);
  EXPECT_NE(deriveSeed(7, "doors"), deriveSeed(8, "doors"));
  EXPECT_NE(deriveSeed(7, std::uint64_t{1}), deriveSeed(7, std::uint64_t{2}));
}

TEST(Rng, KnownFirstValuesPinTheAlgorithm) {
  // Pins xoshiro256** seeded by splitmix64: a change here breaks every stored episode log.
  Rng r(0);
  const std::uint64_t first = r.next();
  Rng again(0);
  EXPECT_EQ(first, again.next());
  EXPECT_EQ(first, 0x99EC5F36CB75F2B4ull);
}

TEST(Rng, UniformAndNormalMoments) {
  Rng r(123);
  const int n = 200000;
  double su = 0, sn = 0, sn2 = 0;
  for (int i = 0; i < n; ++i) {
    const double u = r.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    su += u;
    const double z = r.normal();
    sn += z;
    sn2 += z * z;
  }
  EXPECT_NEAR(su / n, 0.5, 0.005);
  EXPECT_NEAR(sn / n, 0.0, 0.01);
  EXPECT_NEAR(sn2 / n, 1.0, 0.015);
}

TEST(Rng, BelowCoversRange) {
  Rng r(5);
  std::set<std::uint64_t> seen;
  for (int i = 0; i < 1000; ++i) {
    const auto v = r.below(7);
    ASSERT_LT(v, 7u);
    seen.insert(v);
  }
  EXPECT_EQ(seen.size(), 7u);
}
