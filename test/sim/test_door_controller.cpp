#include <gtest/gtest.h>

#include <cmath>

#include "support/test_helpers.hpp"
#include "tmprl/seeds.hpp"
#include "tmprl/sim/door_controller.hpp"
#include "tmprl/sim/world.hpp"
#include "tmprl/world/world_loader.hpp"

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

// A door driven by a trace (weekdays 09:00-17:00 answered), through the World and its calendar:
// answered, it opens after its N(5, 0); not, when the trace next turns 1; the calendar's days
// move the clock by whole days, and past the trace's two weeks it wraps.
TEST(DoorController, ATracedDoorOpensWhenItsTraceSaysSomeoneAnswers) {
  std::string text = tmprl::test::kTwoRooms;
  const std::string old = "    open_time: {mean: 2, stddev: 0.5}\n";
  text.replace(text.find(old), old.size(), "    open_time: {trace: weekday_hours.txt, mean: 5, stddev: 0}\n");
  const auto spec =
      tmprl::world::parseWorld(text, "two_rooms.yaml", std::string(TMPRL_TEST_DATA_DIR) + "/traces");
  auto delayAt = [&](int day, double time_of_day) {
    tmprl::sim::WorldConfig c;
    c.time_of_day = time_of_day;
    tmprl::sim::World world(spec, 1, c);
    world.setDay(day);
    world.reset(1, time_of_day);
    EXPECT_EQ(world.unixTime(), 1767571200.0 + day * 86400.0 + time_of_day) << "Monday 2026-01-05 is day 0";
    return world.requestOpen(0) - world.time();
  };
  EXPECT_DOUBLE_EQ(delayAt(0, 10 * 3600), 5.0) << "Monday 10:00: answered";
  EXPECT_DOUBLE_EQ(delayAt(0, 8 * 3600), 3600.0) << "Monday 08:00: at 09:00";
  EXPECT_DOUBLE_EQ(delayAt(0, 20 * 3600), 13 * 3600.0) << "Monday 20:00: Tuesday at 09:00";
  EXPECT_DOUBLE_EQ(delayAt(5, 10 * 3600), 47 * 3600.0) << "Saturday 10:00: Monday at 09:00";
  EXPECT_DOUBLE_EQ(delayAt(14, 10 * 3600), 5.0) << "the third Monday is the first";
  EXPECT_DOUBLE_EQ(delayAt(19, 10 * 3600), 47 * 3600.0) << "the third Saturday is the first";
  tmprl::sim::WorldConfig dated;
  dated.date = 1767571200 + 5 * 86400;  // the calendar starts on the Saturday
  tmprl::sim::World world(spec, 1, dated);
  EXPECT_DOUBLE_EQ(world.requestOpen(0), 2 * 86400.0) << "09:00 Saturday: Monday 09:00";
}
