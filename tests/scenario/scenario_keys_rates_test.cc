// Rates the multi-rate loop needs as whole numbers of physics steps (src/scenario/scenario_keys.cc,
// CheckRates): output rows, pressure integrations and the run's length. A ratio that is not
// whole is refused at its key rather than rounded; one too large for the loop's step
// counters (1e-300 Hz) is refused before anything converts it. Oracle: the ratios worked
// by hand, positions counted in the inline YAML.
#include <gtest/gtest.h>

#include <string>

#include "scenario/scenario_loader.h"
#include "scenario_test_util.h"

namespace heavesim {
namespace {

using testing_util::Contains;
using testing_util::ErrorsOf;
using testing_util::MustLoad;
using testing_util::OnlyError;

const std::string kWhole = " a whole number from 1 to 2147483647 (within 1e-9 relative), got ";

TEST(ScenarioKeysRatesTest, OutputRateMustDivideThePhysicsRate) {
  // 1000 / 250 = 4 steps a row; 1000 / 300 = 3.33
  EXPECT_EQ(MustLoad("physics:\n  output_rate_Hz: 250\n").physics.output_rate_hz, 250.0);
  EXPECT_EQ(MustLoad("physics:\n  output_rate_Hz: 1000\n").physics.output_rate_hz, 1000.0);
  EXPECT_EQ(OnlyError("physics:\n  output_rate_Hz: 300\n"),
            "case.yaml:2:19: physics.output_rate_Hz: must make the physics steps per output row, physics.rate_Hz / "
            "physics.output_rate_Hz," + kWhole + "300 (3.33333)");
  // a row every 1e303 steps would overflow the conversion to a step count
  EXPECT_EQ(OnlyError("physics:\n  output_rate_Hz: 1e-300\n"),
            "case.yaml:2:19: physics.output_rate_Hz: must make the physics steps per output row, physics.rate_Hz / "
            "physics.output_rate_Hz," + kWhole + "1e-300 (1e+303)");
  // 2^31 - 1 steps a row is the most: a row every 1e10 steps of 10 us is past it
  EXPECT_EQ(OnlyError("physics:\n  rate_Hz: 100000\n  output_rate_Hz: 0.00001\n"),
            "case.yaml:3:19: physics.output_rate_Hz: must make the physics steps per output row, physics.rate_Hz / "
            "physics.output_rate_Hz," + kWhole + "0.00001 (1e+10)");
}

TEST(ScenarioKeysRatesTest, HydroRateMustDivideThePhysicsRate) {
  EXPECT_EQ(MustLoad("hull:\n  hydro_rate_Hz: 100\n").hull.hydro_rate_hz, 100.0);
  EXPECT_EQ(OnlyError("hull:\n  hydro_rate_Hz: 300\n"),
            "case.yaml:2:18: hull.hydro_rate_Hz: must make the physics steps per pressure integration, "
            "physics.rate_Hz / hull.hydro_rate_Hz," + kWhole + "300 (3.33333)");
}

TEST(ScenarioKeysRatesTest, APhysicsRateThatDividesNoneIsNamedWhenTheOthersAreDefaults) {
  // 1025 Hz: 41 steps per 40 ms control period, but 20.5 per 50 Hz row (and per 50 Hz
  // integration: one error at the key is enough)
  EXPECT_EQ(OnlyError("physics:\n  rate_Hz: 1025\ncontrol:\n  period_s: 0.04\n"),
            "case.yaml:2:12: physics.rate_Hz: must make the physics steps per output row, physics.rate_Hz / "
            "physics.output_rate_Hz (50 Hz)," + kWhole + "1025 (20.5)");
  EXPECT_EQ(OnlyError("physics:\n  rate_Hz: 1025\n  output_rate_Hz: 25\ncontrol:\n  period_s: 0.04\n"),
            "case.yaml:2:12: physics.rate_Hz: must make the physics steps per pressure integration, "
            "physics.rate_Hz / hull.hydro_rate_Hz (50 Hz)," + kWhole + "1025 (20.5)");
  // 1100 Hz: 22, 22 and 11
  EXPECT_EQ(MustLoad("physics:\n  rate_Hz: 1100\n").physics.rate_hz, 1100.0);
}

TEST(ScenarioKeysRatesTest, DurationIsAWholeNumberOfSteps) {
  const std::string whole = " a whole number, at least 1 (within 1e-9 relative), got ";
  EXPECT_EQ(MustLoad("duration_s: 10.001\n").duration_s, 10.001);
  EXPECT_EQ(OnlyError("duration_s: 10.0005\n"),
            "case.yaml:1:13: duration_s: must make the physics steps of the run, duration_s x physics.rate_Hz," +
                whole + "10.0005 (10000.5)");
  EXPECT_EQ(OnlyError("duration_s: 10.0005\n", {"physics.rate_Hz=100"}),
            "case.yaml:1:13: duration_s: must make the physics steps of the run, duration_s x physics.rate_Hz," +
                whole + "10.0005 (1000.05)");
  // the longest run at the fastest rate, 8.64e9 steps, is more than an int counts: a long
  EXPECT_EQ(MustLoad("duration_s: 86400\nphysics: {rate_Hz: 100000, output_rate_Hz: 1}\n").duration_s, 86400.0);
}

TEST(ScenarioKeysRatesTest, TheSpeedLoopsRatioIsBoundedBeforeTheDriveConvertsIt) {
  // 1e4 / 1e-300 = 1e304 is "whole" in a double, and no int holds it
  EXPECT_EQ(OnlyError("drive:\n  speed_loop:\n    rate_Hz: 1e-300\n"),
            "case.yaml:3:14: drive.speed_loop.rate_Hz: must be current_loop.rate_Hz / an integer >= 1, got 1e-300");
  EXPECT_EQ(MustLoad("drive:\n  speed_loop:\n    rate_Hz: 1000\n").drive.speed_loop.rate_Hz, 1000.0);
}

}  // namespace
}  // namespace heavesim
