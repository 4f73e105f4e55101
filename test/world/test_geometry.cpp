#include <gtest/gtest.h>

#include "tmprl/world/geometry.hpp"

using namespace tmprl::world;

TEST(Geometry, WrapAngle) {
  EXPECT_NEAR(wrapAngle(3 * kPi), kPi, 1e-12);
  EXPECT_NEAR(wrapAngle(-kPi / 2 - 2 * kPi), -kPi / 2, 1e-12);
  EXPECT_NEAR(wrapAngle(0.3), 0.3, 1e-15);
}

TEST(Geometry, DistanceToRect) {
  const Vec2 c(1, 1), u(1, 0);
  EXPECT_DOUBLE_EQ(distanceToRect({1, 1}, c, u, 2, 0.5), 0.0);
  EXPECT_DOUBLE_EQ(distanceToRect({1, 2.5}, c, u, 2, 0.5), 1.0);
  EXPECT_NEAR(distanceToRect({4, 2.5}, c, u, 2, 0.5), std::sqrt(2.0), 1e-12);
}

TEST(Geometry, PolygonBasics) {
  const Polygon square{{0, 0}, {2, 0}, {2, 2}, {0, 2}};
  EXPECT_DOUBLE_EQ(signedArea(square), 4.0);
  EXPECT_TRUE(pointInPolygon({1, 1}, square));
  EXPECT_FALSE(pointInPolygon({3, 1}, square));
  EXPECT_FALSE(selfIntersects(square));
  const Polygon bowtie{{0, 0}, {2, 2}, {2, 0}, {0, 2}};
  EXPECT_TRUE(selfIntersects(bowtie));
  EXPECT_TRUE(centroid(square).isApprox(Vec2(1, 1)));
}
