// The Sampling Module's random source (models/sampling/): the 16-bit LFSR is maximal, and the
// LFSR sample stream is deterministic, inside the joint limits, takes the goal at the configured
// rate, and does not depend on the number of lanes it is drawn from.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include <gtest/gtest.h>

#include "models/planning/sample_stream.h"
#include "models/sampling/lfsr16.h"
#include "models/sampling/lfsr_sample_stream.h"
#include "tests/models/robot_test_util.h"

namespace scalempa {
namespace {

// From any nonzero state the register visits all 65535 nonzero states once and is back after
// exactly 65535 steps: x^16 + x^14 + x^13 + x^11 + 1 and every polynomial of the table are
// primitive.
TEST(Lfsr16, VisitsEveryNonzeroStateOnceInAPeriodOf65535) {
  std::vector<std::pair<std::uint16_t, std::uint16_t>> cases = {
      {1, Lfsr16::kTaps}, {0xACE1, Lfsr16::kTaps}, {0xFFFF, Lfsr16::kTaps}};
  for (const std::uint16_t taps : Lfsr16::kMaximalTaps) cases.push_back({0x1D2B, taps});
  for (const auto& [seed, taps] : cases) {
    std::vector<bool> seen(65536, false);
    Lfsr16 r(seed, taps);
    std::uint32_t period = 0;
    do {
      ASSERT_NE(r.state(), 0) << "locked up";
      ASSERT_FALSE(seen[r.state()]) << "state repeated after " << period << " steps";
      seen[r.state()] = true;
      r.step();
      ++period;
    } while (r.state() != seed);
    EXPECT_EQ(period, Lfsr16::kPeriod) << std::hex << taps;
    EXPECT_EQ(std::count(seen.begin(), seen.end(), true), 65535);
    EXPECT_FALSE(seen[0]);
  }
}

TEST(Lfsr16, StepIsTheGaloisShiftWithTheTapMask) {
  Lfsr16 even(0x0002);
  even.step();
  EXPECT_EQ(even.state(), 0x0001);  // bit 0 was 0: a plain shift
  Lfsr16 odd(0x0001);
  odd.step();
  EXPECT_EQ(odd.state(), 0xB400);  // bit 0 was 1: the shift XOR the taps
  Lfsr16 a(0x1234), b(0x1234);
  a.advance(37);
  for (int i = 0; i < 37; ++i) b.step();
  EXPECT_EQ(a.state(), b.state());
}

// The stream's leap tables are the n-step register exactly, for every tap mask and state.
TEST(Lfsr16, LeapEqualsStepping) {
  for (std::uint16_t taps : Lfsr16::kMaximalTaps) {
    for (std::uint32_t n : {1u, 16u, 32u, 48u, 128u}) {
      const Lfsr16Leap leap(taps, n);
      for (std::uint32_t s = 1; s <= 0xFFFF; s += 7) {
        Lfsr16 stepped(static_cast<std::uint16_t>(s), taps), leapt = stepped;
        stepped.advance(n);
        leapt.leap(leap);
        ASSERT_EQ(leapt.state(), stepped.state()) << "taps " << taps << " n " << n << " s " << s;
      }
    }
  }
}

TEST(Lfsr16, SeedsAreNeverZero) {
  EXPECT_EQ(Lfsr16::seed_from(0), 1);
  EXPECT_EQ(Lfsr16::seed_from(65534), 65535);
  EXPECT_EQ(Lfsr16::seed_from(65535), 1);
  for (std::uint64_t t = 0; t < 1000; ++t) EXPECT_NE(LfsrSampleStream::register_seed(t, 0), 0);
}

std::vector<Config> draw(LfsrSampleStream s, int n) {
  std::vector<Config> out;
  for (int i = 0; i < n; ++i) out.push_back(s.next());
  return out;
}

class LfsrStream : public ::testing::Test {
 protected:
  Robot robot = robot_test::load("viperx300");
  Config goal = (robot.lower() + robot.upper()) / 2;
  LfsrSampleStream stream(double bias, std::uint64_t seed, int lanes) const {
    return LfsrSampleStream(robot.lower(), robot.upper(), goal, bias, seed, lanes);
  }
};

TEST_F(LfsrStream, IsDeterministicAndDependsOnTheSeed) {
  const std::vector<Config> a = draw(stream(0.05, 7, 2), 500);
  const std::vector<Config> b = draw(stream(0.05, 7, 2), 500);
  const std::vector<Config> c = draw(stream(0.05, 8, 2), 500);
  int differ = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i], b[i]) << "sample " << i;
    differ += a[i] != c[i];
  }
  EXPECT_GT(differ, 450);
}

// Lanes leap 16 L steps each, so L lanes interleave into the one-lane sequence exactly.
TEST_F(LfsrStream, SamplesDoNotDependOnTheNumberOfLanes) {
  const std::vector<Config> one = draw(stream(0.05, 3, 1), 300);
  for (const int lanes : {2, 3, 4, 8}) {
    SCOPED_TRACE(lanes);
    EXPECT_EQ(draw(stream(0.05, 3, lanes), 300), one);
  }
}

TEST_F(LfsrStream, StaysInsideTheJointLimitsAndCoversThem) {
  LfsrSampleStream s = stream(0, 11, 2);
  const int D = robot.dof();
  Config lo = robot.upper(), hi = robot.lower(), sum = Config::Zero(D);
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const Config q = s.next();
    for (int j = 0; j < D; ++j) {
      ASSERT_GT(q[j], robot.lower()[j]);
      ASSERT_LT(q[j], robot.upper()[j]);
    }
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
    sum += q;
  }
  for (int j = 0; j < D; ++j) {
    const double range = robot.upper()[j] - robot.lower()[j];
    EXPECT_LT(lo[j] - robot.lower()[j], 0.001 * range);
    EXPECT_LT(robot.upper()[j] - hi[j], 0.001 * range);
    // Uniform: the mean is mid-range (its standard error is range / sqrt(12 n) = 0.002 range).
    EXPECT_NEAR(sum[j] / n, (robot.lower()[j] + robot.upper()[j]) / 2, 0.01 * range);
  }
}

// Word k of each register is 16 (k + 1) steps from its seed; 16 and 65535 are coprime, so the
// samples repeat after exactly 65535 and not before.
TEST_F(LfsrStream, RepeatsAfterThePeriodOfTheRegister) {
  LfsrSampleStream s = stream(0, 5, 1);
  const Config first = s.next();
  for (std::uint32_t k = 1; k < Lfsr16::kPeriod; ++k) ASSERT_NE(s.next(), first) << k;
  EXPECT_EQ(s.next(), first);
}

TEST_F(LfsrStream, TakesTheGoalAtTheGoalBias) {
  for (const double bias : {0.0, 0.05, 0.3, 1.0}) {
    SCOPED_TRACE(bias);
    LfsrSampleStream s = stream(bias, 2, 2);
    int goals = 0;
    const int n = 20000;
    for (int i = 0; i < n; ++i) goals += s.next() == goal;
    EXPECT_NEAR(static_cast<double>(goals) / n, bias, 0.01);
    if (bias == 0) EXPECT_EQ(goals, 0);
    if (bias == 1) EXPECT_EQ(goals, n);
  }
}

// planner.sampler picks the source the kernel draws from; both are deterministic per seed.
TEST_F(LfsrStream, TheKernelsStreamFollowsTheSampler) {
  SampleStream lfsr(robot, goal, 0.05, 9, /*lfsr=*/true, 2);
  SampleStream rng(robot, goal, 0.05, 9, /*lfsr=*/false, 2);
  const std::vector<Config> want = draw(stream(0.05, 9, 2), 50);
  for (std::size_t i = 0; i < want.size(); ++i) {
    const Config q = lfsr.next();
    EXPECT_EQ(q, want[i]);
    EXPECT_NE(rng.next(), q);
  }
}

}  // namespace
}  // namespace scalempa
