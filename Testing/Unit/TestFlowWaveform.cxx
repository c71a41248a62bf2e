// SPDX-License-Identifier: BSD-3-Clause
// Unit tests of the VTK-free waveform table parser.
#include "BloodFlow.h"
#include "FlowWaveform.h"

#include <gtest/gtest.h>

#include <functional>
#include <sstream>
#include <stdexcept>
#include <string>

namespace
{
mrnav::FlowWaveform Parse(
  const std::string& text, mrnav::FlowUnit unit = mrnav::FlowUnit::MillilitresPerSecond)
{
  std::istringstream stream(text);
  return mrnav::ReadFlowWaveform(stream, unit);
}

TEST(FlowWaveform, ReadsOpenBFLayoutInCubicMetres)
{
  const auto w = Parse("0.000000000000000000e+00 4.522272753764271518e-06\n"
                       "1.111111111111111154e-02 4.459151493369108714e-06\n",
    mrnav::FlowUnit::CubicMetresPerSecond);
  ASSERT_EQ(w.Time.size(), 2u);
  EXPECT_DOUBLE_EQ(w.Time[1], 1.111111111111111154e-02);
  EXPECT_NEAR(w.FlowRate[0], 4.522272753764271518, 1e-12);
}

TEST(FlowWaveform, CommentsSeparatorsAndUnits)
{
  const auto w = Parse("# time flow\r\n\n0;1\r\n0.5,2\n  1\t3  \n", mrnav::FlowUnit::LitresPerMinute);
  ASSERT_EQ(w.Time.size(), 3u);
  EXPECT_DOUBLE_EQ(w.Time[2], 1.0);
  EXPECT_DOUBLE_EQ(w.FlowRate[2], 3.0 * 1000.0 / 60.0);
}

void ExpectError(const std::string& text, const std::string& fragment)
{
  try
  {
    Parse(text);
    FAIL() << "expected an error with '" << fragment << "'";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(FlowWaveform, BadTablesNameTheLine)
{
  ExpectError("", "holds 0 sample(s)");
  ExpectError("0 1\n", "holds 1 sample(s)");
  ExpectError("0 1\n1 2 3\n", "line 2: found 3 columns");
  ExpectError("0 1\nx 2\n", "line 2: 'x' is not a number");
  ExpectError("0 1\n1 2e\n", "'2e' is not a number");
  ExpectError("0 1\n1 inf\n", "line 2: NaN or infinite");
  ExpectError("0 1\n0 2\n", "line 2: time 0.000000 s does not increase");
}

TEST(FlowWaveform, FlowsBeyondTheBoundNameTheLineTheValueAndTheBound)
{
  ExpectError(
    "0 1e308\n0.5 -1e308\n1 1.7e308\n", "line 1: the flow is 1e+308 ml/s, beyond the bound of 1e+06");
  ExpectError("0 1\n0.5 -1.5e6\n", "line 2: the flow is -1.5e+06 ml/s");
  EXPECT_NO_THROW(Parse("0 1e6\n1 -1e6\n")); // the bound itself is a flow
  try
  {
    Parse("0 1\n1 2\n", mrnav::FlowUnit::CubicMetresPerSecond); // 2 m3/s: 2e6 ml/s
    FAIL() << "2 m3/s was read";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("line 2: the flow is 2e+06 ml/s"), std::string::npos) << e.what();
  }
}

void ExpectFlowError(const std::function<void()>& make, const std::string& fragment)
{
  try
  {
    make();
    FAIL() << "expected an error with '" << fragment << "'";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(FlowWaveform, TheFlowModelRefusesFlowsBeyondTheBound)
{
  ExpectFlowError([] { mrnav::PeriodicFlow(2e6); }, "MeanFlowRate is 2e+06 ml/s, beyond the bound of 1e+06");
  const mrnav::FlowWaveform table{ { 0.0, 0.5, 1.0 }, { 0.0, -1e308, 1.7e308 } };
  ExpectFlowError([&] { mrnav::PeriodicFlow flow(table); }, "sample 1 is -1e+308 ml/s, beyond the bound");
  ExpectFlowError([] { mrnav::MakeFlowWaveform(mrnav::FlowPreset::Steady, 0.0, 2e6, 1.0, 0.01); },
    "MeanFlowRate is 2e+06 ml/s");
  // A mean inside the bound whose systolic peak (about twice the mean) is not.
  ExpectFlowError(
    [] { mrnav::MakeFlowWaveform(mrnav::FlowPreset::Normal, 70.0, 9e5, 1.0, 0.01); }, "peaks at");
  const mrnav::PeriodicFlow bound(mrnav::FlowWaveform{ { 0.0, 1.0 }, { -1e6, 1e6 } });
  EXPECT_DOUBLE_EQ(bound.At(0.5), 0.0);
}
} // namespace
