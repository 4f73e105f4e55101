// FreMEn door models (learning/fremen.hpp): the periods it picks are the planted ones, its
// amplitudes and phases are recovered from samples at uneven times, and on a trace with a daily
// and a weekly rhythm it predicts a held-out week better than the mean and the buckets of the
// working day, from samples taken only in working hours.
#include <gtest/gtest.h>

#include <cmath>

#include "tmprl/learning/fremen.hpp"
#include "tmprl/rng.hpp"
#include "tmprl/world/door_trace.hpp"

using namespace tmprl;
using namespace tmprl::learning;

namespace {
constexpr double kDay = 86400.0, kWeek = 7 * kDay, kTwoPi = 6.283185307179586;
constexpr double kMonday = 1767571200.0;  // 2026-01-05, the first day of weekday_hours.txt

// A hand-made door: answered with probability 0.5 + 0.3 cos(ω_day t − 1) + 0.15 cos(ω_week t − 2).
double planted(double t) {
  return 0.5 + 0.3 * std::cos(kTwoPi * std::fmod(t, kDay) / kDay - 1.0) +
         0.15 * std::cos(kTwoPi * std::fmod(t, kWeek) / kWeek - 2.0);
}

// The model of 4 equal buckets of the working day 08:00-18:00, as tmp-rl-t4 keeps its values.
struct Buckets {
  double sum[4] = {0, 0, 0, 0};
  int n[4] = {0, 0, 0, 0};
  static int of(double t) {
    return std::clamp(static_cast<int>((std::fmod(t, kDay) - 8 * 3600.0) / 9000.0), 0, 3);
  }
  void add(double t, double s) {
    sum[of(t)] += s;
    ++n[of(t)];
  }
  double predict(double t) const { return n[of(t)] ? sum[of(t)] / n[of(t)] : 0.5; }
};
}  // namespace

TEST(Fremen, PicksThePlantedPeriodsAndRecoversTheirAmplitudes) {
  FremenModel m(2);
  Rng rng(11);
  const double start = kMonday;
  for (int i = 0; i < 20000; ++i) {  // four weeks at uneven times
    const double t = start + rng.uniform(0.0, 4 * kWeek);
    m.add(t, rng.uniform() < planted(t) ? 1.0 : 0.0);
  }
  const auto& c = m.components();
  ASSERT_EQ(c.size(), 2u);
  EXPECT_DOUBLE_EQ(c[0].period, kDay);
  EXPECT_DOUBLE_EQ(c[1].period, kWeek);
  EXPECT_NEAR(c[0].amplitude, 0.3, 0.03);
  EXPECT_NEAR(c[1].amplitude, 0.15, 0.03);
  EXPECT_NEAR(c[0].phase, 1.0, 0.1);
  EXPECT_NEAR(c[1].phase, 2.0, 0.2);
  EXPECT_NEAR(m.predict(start + 5 * kWeek + 3600), planted(start + 5 * kWeek + 3600), 0.05);
}

TEST(Fremen, BeforeAnySampleItSaysHalfAndWithoutPeriodsTheMean) {
  FremenModel none(0);
  EXPECT_DOUBLE_EQ(none.predict(kMonday), 0.5);
  for (int i = 0; i < 4; ++i) none.add(kMonday + i * 600.0, i < 3 ? 1.0 : 0.0);
  EXPECT_DOUBLE_EQ(none.predict(kMonday + kWeek), 0.75);
  EXPECT_DOUBLE_EQ(none.mean(), 0.75);
}

TEST(Fremen, PredictsAHeldOutWeekOfADailyAndWeeklyRhythmBetterThanTheMeanAndTheBuckets) {
  std::vector<world::Diagnostic> problems;
  const auto trace =
      world::readDoorTrace(TMPRL_SOURCE_DATA_DIR "/test/data/traces/weekday_hours.txt", problems);
  ASSERT_TRUE(trace) << (problems.empty() ? "" : problems.front().message);
  // What a robot sees in week 1: 30 asks a day at random moments of 08:00-18:00, every day.
  FremenModel fremen(3);
  Buckets buckets;
  double sum = 0.0;
  int n = 0;
  Rng rng(3);
  for (int day = 0; day < 7; ++day)
    for (int k = 0; k < 30; ++k) {
      const double t = kMonday + day * kDay + rng.uniform(8 * 3600.0, 18 * 3600.0);
      const double s = trace->stateAt(t);
      fremen.add(t, s);
      buckets.add(t, s);
      sum += s;
      ++n;
    }
  // Week 2, every minute of the working day, against the trace.
  double e_fremen = 0.0, e_mean = 0.0, e_buckets = 0.0;
  for (int day = 7; day < 14; ++day)
    for (double tod = 8 * 3600.0; tod < 18 * 3600.0; tod += 60.0) {
      const double t = kMonday + day * kDay + tod, s = trace->stateAt(t);
      e_fremen += std::pow(fremen.predict(t) - s, 2);
      e_mean += std::pow(sum / n - s, 2);
      e_buckets += std::pow(buckets.predict(t) - s, 2);
    }
  EXPECT_LT(e_fremen, e_mean);
  EXPECT_LT(e_fremen, e_buckets);
  std::printf("held-out squared error per minute: fremen %.3f, buckets %.3f, mean %.3f\n", e_fremen / 4200,
              e_buckets / 4200, e_mean / 4200);
}

TEST(Fremen, AnAskShowsTheStateWhenAskedAndWhenTheDoorOpenedOrTheRobotGaveUp) {
  const auto answered = answerSamples(100.0, 6.0, true, 30.0);
  ASSERT_EQ(answered.size(), 1u);
  EXPECT_EQ(answered[0].t, 100.0);
  EXPECT_EQ(answered[0].state, 1.0);
  const auto late = answerSamples(100.0, 45.0, true, 30.0);  // nobody, then someone came
  ASSERT_EQ(late.size(), 2u);
  EXPECT_EQ(late[0].state, 0.0);
  EXPECT_EQ(late[1].t, 145.0);
  EXPECT_EQ(late[1].state, 1.0);
  const auto gave_up = answerSamples(100.0, 120.0, false, 30.0);
  ASSERT_EQ(gave_up.size(), 2u);
  EXPECT_EQ(gave_up[1].t, 220.0);
  EXPECT_EQ(gave_up[1].state, 0.0);
}
