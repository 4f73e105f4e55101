#include <gtest/gtest.h>

#include <cmath>

#include "tmprl/seeds.hpp"
#include "tmprl/sim/door_controller.hpp"

using tmprl::Rng;
namespace seeds = tmprl::seeds;
using namespace tmprl::sim;
using namespace tmprl::world;

namespace {
// Moments of N(mu, sigma) truncated below at zero.
void truncatedMoments(double mu, double sigma, double& mean, double& stddev) {
  const double a = -mu / sigma;
  const double phi = std::exp(-0.5 * a * a) / std::sqrt(2 * kPi);
  const double tail = 0.5 * std::erfc(a / std::sqrt(2.0));  // 1 - Phi(a)
  const double lambda = phi / tail;
  mean = mu + sigma * lambda;
  stddev = sigma * std::sqrt(1 + a * lambda - lambda * lambda);
}

void checkMoments(double mu, double sigma) {
  Rng rng(2024);
  const int n = 100000;
  double s = 0, s2 = 0, lo = 1e9;
  for (int i = 0; i < n; ++i) {
    const double t = DoorController::drawOpenDelay({false, mu, sigma}, rng);
    s += t;
    s2 += t * t;
    lo = std::min(lo, t);
  }
  const double mean = s / n, sd = std::sqrt(s2 / n - mean * mean);
  double want_mean, want_sd;
  truncatedMoments(mu, sigma, want_mean, want_sd);
  EXPECT_GE(lo, 0.0);
  // Standard error of the mean is sd / sqrt(n) ~ 0.03 s; allow four of them.
  EXPECT_NEAR(mean, want_mean, 4 * want_sd / std::sqrt(n)) << "mu=" << mu << " sigma=" << sigma;
  EXPECT_NEAR(sd, want_sd, 0.02 * want_sd);
}
}  // namespace

TEST(DoorController, OpenTimesMatchTheTruncatedNormal) {
  checkMoments(60, 10);  // the paper's slow door: truncation is negligible
  checkMoments(20, 10);  // the paper's other doors: 2.3% of draws would be negative
  checkMoments(2, 3);    // heavy truncation
}

TEST(DoorController, OpensAfterTheDrawnTime) {
  DoorController doors({{false, 20, 10}, {false, 5, 1}}, Rng(1));
  const double at = doors.request(0, 3.0);
  EXPECT_GT(at, 3.0);
  EXPECT_EQ(doors.state(0), DoorState::Opening);
  EXPECT_EQ(doors.request(0, 4.0), at) << "asking again changes nothing";
  std::vector<int> opened;
  doors.update(at - 1e-6, opened);
  EXPECT_TRUE(opened.empty());
  EXPECT_FALSE(doors.isOpen(0));
  doors.update(at, opened);
  ASSERT_EQ(opened, std::vector<int>{0});
  EXPECT_TRUE(doors.isOpen(0));
  EXPECT_FALSE(doors.isOpen(1));
  doors.reset();
  EXPECT_FALSE(doors.isOpen(0));
  EXPECT_EQ(doors.state(0), DoorState::Closed);
}

TEST(DoorController, NeverDoorNeverOpens) {
  DoorController doors({{true, 0, 0}}, Rng(1));
  EXPECT_TRUE(std::isinf(doors.request(0, 0.0)));
  std::vector<int> opened;
  for (double t = 0; t < 1e7; t += 1e5) doors.update(t, opened);
  EXPECT_TRUE(opened.empty());
  EXPECT_FALSE(doors.isOpen(0));
}

TEST(DoorController, SeedsDecideTheDraws) {
  auto draws = [](std::uint64_t seed) {
    DoorController d({{false, 20, 10}, {false, 20, 10}}, seeds::doors(seed));
    return std::make_pair(d.request(0, 0), d.request(1, 0));
  };
  EXPECT_EQ(draws(3), draws(3));
  EXPECT_NE(draws(3), draws(4));
}
