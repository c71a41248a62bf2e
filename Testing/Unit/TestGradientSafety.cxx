// SPDX-License-Identifier: BSD-3-Clause
// dB/dt and the IEC 60601-2-33 limits: the numbers of the physics notes, by hand.
#include "GradientSafety.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace
{
using namespace mrnav;

struct Waveform
{
  std::vector<double> Time, Gradient; // s, T/m xyz
  void Add(double t, double gx, double gy = 0.0, double gz = 0.0)
  {
    Time.push_back(t);
    Gradient.insert(Gradient.end(), { gx, gy, gz });
  }
  std::size_t Size() const { return Time.size(); }
};

struct Result
{
  DbDtSummary Summary;
  std::vector<double> DbDt, Magnitude, Ramp, LimitNormal, LimitFirst, LimitCardiac;
  std::vector<signed char> Normal, First;
};

Result Analyze(const Waveform& w, DbDtOptions options = {})
{
  Result r;
  const std::size_t m = w.Size() > 0 ? w.Size() - 1 : 0;
  r.DbDt.resize(3 * m);
  r.Magnitude.resize(m);
  r.Ramp.resize(m);
  r.LimitNormal.resize(m);
  r.LimitFirst.resize(m);
  r.LimitCardiac.resize(m);
  r.Normal.resize(m);
  r.First.resize(m);
  DbDtArrays out;
  out.DbDt = r.DbDt.data();
  out.DbDtMagnitude = r.Magnitude.data();
  out.RampDuration = r.Ramp.data();
  out.LimitNormal = r.LimitNormal.data();
  out.LimitFirstLevel = r.LimitFirst.data();
  out.LimitCardiac = r.LimitCardiac.data();
  out.CompliantNormal = r.Normal.data();
  out.CompliantFirstLevel = r.First.data();
  r.Summary = AnalyzeDbDt(w.Time.data(), w.Gradient.data(), w.Size(), options, out);
  return r;
}

TEST(IecLimits, PublishedValues)
{
  // Physics notes: 0.1 ms 73.6 / 92, 0.2 ms 44.8 / 56, 0.5 ms 27.5 / 34.4, 1 ms 21.8 / 27.2 T/s.
  EXPECT_NEAR(IecLimitNormal(0.1e-3), 73.6, 0.05);
  EXPECT_NEAR(IecLimitFirstLevel(0.1e-3), 92.0, 0.05);
  EXPECT_NEAR(IecLimitNormal(0.2e-3), 44.8, 0.05);
  EXPECT_NEAR(IecLimitFirstLevel(0.2e-3), 56.0, 0.05);
  EXPECT_NEAR(IecLimitNormal(0.5e-3), 27.5, 0.05);
  EXPECT_NEAR(IecLimitFirstLevel(0.5e-3), 34.4, 0.05);
  EXPECT_NEAR(IecLimitNormal(1e-3), 21.8, 0.05);
  EXPECT_NEAR(IecLimitFirstLevel(1e-3), 27.2, 0.05);
  EXPECT_NEAR(IecLimitCardiac(3e-3), 20.0 / (1 - std::exp(-1.0)), 1e-9);
}

TEST(DbDt, FortyMilliteslaPerMetreInPointTwoMillisecondsFailsNormalMode)
{
  Waveform w;
  w.Add(0.0, 0.0);
  w.Add(1e-3, 0.0);
  w.Add(1.2e-3, 0.040);
  w.Add(5e-3, 0.040);
  const Result r = Analyze(w);
  EXPECT_NEAR(r.DbDt[3 * 1], 100.0, 1e-9); // 40 mT/m / 0.2 ms x 0.5 m
  EXPECT_NEAR(r.LimitNormal[1], 44.8, 1e-9);
  EXPECT_EQ(r.Normal[1], 0);
  EXPECT_EQ(r.First[1], 0); // 56 T/s
  EXPECT_FALSE(r.Summary.CompliantNormal);
  EXPECT_NEAR(r.Summary.PeakDbDt, 100.0, 1e-9);
  EXPECT_NEAR(r.Summary.PeakSlewRate, 200.0, 1e-9);
  EXPECT_NEAR(r.Summary.WorstMarginNormal, 44.8 - 100.0, 1e-9);
  EXPECT_NEAR(r.Summary.WorstTime, 1e-3, 1e-15);
  EXPECT_NEAR(r.Summary.PeakDbDtAtPatient, 50.0, 1e-9); // at 0.25 m
  EXPECT_EQ(r.Summary.Ramps, 1u);
}

TEST(DbDt, TheSameStepOverOneMillisecondPasses)
{
  Waveform w;
  w.Add(0.0, 0.0);
  w.Add(1e-3, 0.040);
  w.Add(2e-3, 0.040);
  const Result r = Analyze(w);
  EXPECT_NEAR(r.DbDt[0], 20.0, 1e-9);
  EXPECT_NEAR(r.LimitNormal[0], 21.76, 1e-9);
  EXPECT_EQ(r.Normal[0], 1);
  EXPECT_TRUE(r.Summary.CompliantNormal);
  EXPECT_TRUE(r.Summary.CompliantFirstLevel);
}

TEST(DbDt, ConstantGradientHasNoDbDt)
{
  Waveform w;
  for (int i = 0; i < 5; ++i)
  {
    w.Add(0.1 * i, 0.02, -0.01, 0.03);
  }
  const Result r = Analyze(w);
  for (double v : r.DbDt)
  {
    EXPECT_EQ(v, 0.0);
  }
  EXPECT_EQ(r.Summary.PeakDbDt, 0.0);
  EXPECT_EQ(r.Summary.Ramps, 0u);
  EXPECT_EQ(r.Ramp[0], 0.0);
  EXPECT_NEAR(r.LimitNormal[0], 16.0, 1e-12); // an endless stimulus: 0.8 x rheobase
  EXPECT_TRUE(r.Summary.CompliantNormal);
}

TEST(DbDt, UnevenSamplesOfOneRampAreOneRamp)
{
  // A linear 1 ms ramp to 40 mT/m on y sampled at uneven times: one ramp of 1 ms, 20 T/s.
  Waveform w;
  for (double t : { 0.0, 0.05e-3, 0.3e-3, 0.31e-3, 0.72e-3, 1e-3 })
  {
    w.Add(t, 0.0, 40.0 * t);
  }
  w.Add(3e-3, 0.0, 0.040);
  const Result r = Analyze(w);
  for (std::size_t k = 0; k + 1 < r.Ramp.size(); ++k)
  {
    EXPECT_NEAR(r.DbDt[3 * k + 1], 20.0, 1e-9) << k;
    EXPECT_NEAR(r.Ramp[k], 1e-3, 1e-15) << k;
  }
  EXPECT_EQ(r.Summary.Ramps, 1u);
  EXPECT_TRUE(r.Summary.CompliantNormal);
}

TEST(DbDt, ShortestSafeRampMeetsTheLimitExactly)
{
  const double t = ShortestSafeRamp(0.040, 200.0, SafetyMode::Normal, 0.5);
  EXPECT_NEAR(t, 0.040 * 0.5 / 16.0 - 0.36e-3, 1e-15); // 0.89 ms
  EXPECT_NEAR(0.040 / t * 0.5, IecLimitNormal(t), 1e-9);
  EXPECT_NEAR(ShortestSafeRamp(0.040, 200.0, SafetyMode::None, 0.5), 0.2e-3, 1e-15);
  EXPECT_LT(ShortestSafeRamp(0.040, 200.0, SafetyMode::FirstLevel, 0.5), t);
  EXPECT_NEAR(ShortestSafeRamp(0.001, 200.0, SafetyMode::Normal, 0.5), 5e-6, 1e-15); // slew-limited
}

void ExpectRefused(const Waveform& w, const DbDtOptions& o, const std::string& fragment)
{
  try
  {
    Analyze(w, o);
    FAIL() << "expected an error with '" << fragment << "'";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(DbDt, BadWaveformsAreRefused)
{
  Waveform one;
  one.Add(0.0, 0.01);
  ExpectRefused(one, {}, "1 sample(s)");
  Waveform down;
  down.Add(0.0, 0.0);
  down.Add(1.0, 0.0);
  down.Add(1.0, 0.01);
  ExpectRefused(down, {}, "time at sample 2 does not increase");
  Waveform nan;
  nan.Add(0.0, 0.0);
  nan.Add(1.0, NAN);
  ExpectRefused(nan, {}, "sample 1 has a NaN");
  Waveform fine;
  fine.Add(0.0, 0.0);
  fine.Add(1.0, 0.01);
  DbDtOptions zero;
  zero.Distance = 0.0;
  ExpectRefused(fine, zero, "Distance and PatientRadius must be finite distances > 0");
}
} // namespace
