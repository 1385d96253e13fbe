// The `drive` keys (src/scenario/scenario_keys_drive.cc): defaults, every key reaching
// its DriveParams field, Case 8's schedule, and the errors, including those that only
// the drive block's own ValidateDriveParams finds.
// Oracle: DriveParams{} (src/drive/drive_params.h), values written inline, positions
// counted by hand in the inline YAML.
#include <gtest/gtest.h>

#include "scenario/scenario_loader.h"
#include "scenario_test_util.h"

namespace heavesim {
namespace {

using testing_util::ErrorsOf;
using testing_util::MustLoad;
using testing_util::OnlyError;

TEST(ScenarioKeysDriveTest, AbsentSectionGivesTheDriveDefaults) {
  EXPECT_TRUE(MustLoad("seed: 1\n").drive == DriveParams{});
}

TEST(ScenarioKeysDriveTest, DefaultsWrittenOutAsTheReadmeListsThem) {
  const Scenario s = MustLoad(R"(
drive:
  motor: {R_s_ohm: 4, L_d_H: 0.07e-3, L_q_H: 0.07e-3, psi_f_Wb: 0.39, pole_pairs: 4,
          rotor_inertia_kgm2: 0.04}
  winch: {gear_ratio: 40, drum_radius_m: 0.25, drum_inertia_kgm2: 20, gear_efficiency: 1,
          viscous_friction_Nmsprad: 0.004}
  inverter: {dc_bus_V: 930, current_limit_A: 50}
  current_loop: {rate_Hz: 10000, substeps_per_period: 1, bandwidth_radps: 6283.185307179586}
  speed_loop: {rate_Hz: 2000, natural_frequency_radps: 125.66370614359172, damping_ratio: 1,
               design_payload_kg: 1000, setpoint_weight: 0.5, max_acceleration_mps2: 5,
               tension_feedforward: true}
  electrical_step: precomputed
  changes: []
)");
  EXPECT_TRUE(s.drive == DriveParams{});
}

TEST(ScenarioKeysDriveTest, EveryKeyReachesItsField) {
  const Scenario s = MustLoad(R"(
drive:
  motor:
    R_s_ohm: 0.2
    L_d_H: 1.0e-3
    L_q_H: 1.2e-3
    psi_f_Wb: 0.5
    pole_pairs: 5
    rotor_inertia_kgm2: 0.08
  winch:
    gear_ratio: 50
    drum_radius_m: 0.3
    drum_inertia_kgm2: 25
    gear_efficiency: 0.95
    viscous_friction_Nmsprad: 0.01
  inverter:
    dc_bus_V: 600
    current_limit_A: 80
  current_loop:
    rate_Hz: 8000
    substeps_per_period: 4
    bandwidth_radps: 5000
  speed_loop:
    rate_Hz: 1000
    natural_frequency_radps: 100
    damping_ratio: 0.8
    design_payload_kg: 0
    setpoint_weight: 1
    max_acceleration_mps2: 3
    tension_feedforward: false
  electrical_step: closed_form
  changes:
    - {at_s: 10, R_s_ohm: 0.25}
    - {at_s: 20.5, L_d_H: 1.1e-3, L_q_H: 1.3e-3}
)");
  DriveParams want;
  want.motor.electrical = PmsmElectrical{0.2, 1.0e-3, 1.2e-3};
  want.motor.psi_f_Wb = 0.5;
  want.motor.pole_pairs = 5;
  want.motor.rotor_inertia_kgm2 = 0.08;
  want.winch = WinchParams{50, 0.3, 25, 0.95, 0.01};
  want.inverter = InverterParams{600, 80};
  want.current_loop = CurrentLoopParams{8000, 4, 5000};
  want.speed_loop = SpeedLoopParams{1000, 100, 0.8, 0, 1, 3, false};
  want.electrical_step = ElectricalStep::kClosedForm;
  PmsmChange first;
  first.at_s = 10;
  first.R_s_ohm = 0.25;
  PmsmChange second;
  second.at_s = 20.5;
  second.L_d_H = 1.1e-3;
  second.L_q_H = 1.3e-3;
  want.schedule = {first, second};
  EXPECT_TRUE(s.drive == want);
}

TEST(ScenarioKeysDriveTest, Case8ChangeIsTheDriveBlocksCase8) {
  const Scenario s =
      MustLoad("drive:\n  changes:\n    - {at_s: 30, R_s_ohm: 5, L_d_H: 0.08e-3, L_q_H: 0.08e-3}\n");
  DriveParams want;
  want.schedule = {Case8MotorChange()};
  EXPECT_TRUE(s.drive == want);
}

TEST(ScenarioKeysDriveTest, NullChangesClearInheritedOnes) {
  const std::string base = "drive:\n  changes:\n    - {at_s: 30, R_s_ohm: 5}\n";
  EXPECT_EQ(MustLoad(base).drive.schedule.size(), 1u);
  EXPECT_TRUE(MustLoad(base, "test.yaml", {"drive.changes=~"}).drive.schedule.empty());
}

TEST(ScenarioKeysDriveTest, KeyLevelRangesAndTypes) {
  EXPECT_EQ(OnlyError("drive:\n  motor:\n    R_s_ohm: -4\n"),
            "case.yaml:3:14: drive.motor.R_s_ohm: must be > 0, got -4");
  EXPECT_EQ(OnlyError("drive:\n  motor: {pole_pairs: 4.5}\n"),
            "case.yaml:2:23: drive.motor.pole_pairs: must be an integer, got 4.5");
  EXPECT_EQ(OnlyError("drive:\n  winch: {gear_efficiency: 1.5}\n"),
            "case.yaml:2:28: drive.winch.gear_efficiency: must be in (0, 1], got 1.5");
  EXPECT_EQ(OnlyError("drive:\n  winch: {drum_inertia_kgm2: -1}\n"),
            "case.yaml:2:30: drive.winch.drum_inertia_kgm2: must be >= 0, got -1");
  EXPECT_EQ(OnlyError("drive:\n  inverter: {dc_bus_V: \"750\"}\n"),
            "case.yaml:2:24: drive.inverter.dc_bus_V: expected a number, got the string \"750\"");
  EXPECT_EQ(OnlyError("drive:\n  current_loop: {substeps_per_period: 0}\n"),
            "case.yaml:2:39: drive.current_loop.substeps_per_period: must be in [1, 1000], got 0");
  EXPECT_EQ(OnlyError("drive:\n  speed_loop: {damping_ratio: .nan}\n"),
            "case.yaml:2:31: drive.speed_loop.damping_ratio: must be finite and > 0, got .nan");
  EXPECT_EQ(OnlyError("drive:\n  electrical_step: closed-form\n"),
            "case.yaml:2:20: drive.electrical_step: must be one of precomputed, closed_form; got \"closed-form\" "
            "(did you mean closed_form?)");
  EXPECT_EQ(OnlyError("drive:\n  electrical_step: 2\n"),
            "case.yaml:2:20: drive.electrical_step: must be one of precomputed, closed_form; got \"2\"");
}

TEST(ScenarioKeysDriveTest, UnknownKeysSuggestTheFieldName) {
  EXPECT_EQ(OnlyError("drive:\n  motor: {rs_ohm: 4}\n"),
            "case.yaml:2:11: drive.motor.rs_ohm: unknown key; did you mean "
            "\"drive.motor.R_s_ohm\"?");
  // every rate is spelt rate_Hz (SI case)
  EXPECT_EQ(OnlyError("drive:\n  current_loop: {rate_hz: 10000}\n"),
            "case.yaml:2:18: drive.current_loop.rate_hz: unknown key; did you mean "
            "\"drive.current_loop.rate_Hz\"?");
  EXPECT_EQ(OnlyError("drive:\n  R_s_ohm: 5\n"),
            "case.yaml:2:3: drive.R_s_ohm: unknown key here; did you mean \"drive.motor.R_s_ohm\"?");
}

TEST(ScenarioKeysDriveTest, ChangesNeedATimeInIncreasingOrder) {
  EXPECT_EQ(
      OnlyError("drive:\n  changes:\n    - {at_s: 30, R_s_ohm: 5}\n    - {at_s: 30, L_d_H: 1.0e-4}\n"),
      "case.yaml:4:14: drive.changes[1].at_s: must be > 30 (changes are in time order), got 30");
  EXPECT_EQ(
      OnlyError("drive:\n  changes:\n    - {at_s: 30, R_s_ohm: 5}\n    - {at_s: 10, R_s_ohm: 4}\n"),
      "case.yaml:4:14: drive.changes[1].at_s: must be > 30 (changes are in time order), got 10");
  EXPECT_EQ(OnlyError("drive:\n  changes:\n    - {R_s_ohm: 5}\n"),
            "case.yaml:3:7: drive.changes[0].at_s: required key is missing");
  EXPECT_EQ(OnlyError("drive:\n  changes:\n    - {at_s: -1, R_s_ohm: 5}\n"),
            "case.yaml:3:14: drive.changes[0].at_s: must be >= 0, got -1");
  EXPECT_EQ(OnlyError("drive:\n  changes:\n    - {at_s: 30}\n"),
            "case.yaml:3:7: drive.changes[0]: give at least one of R_s_ohm, L_d_H, L_q_H");
  EXPECT_EQ(OnlyError("drive:\n  changes:\n    - {at_s: 30, R_s_ohm: 0}\n"),
            "case.yaml:3:27: drive.changes[0].R_s_ohm: must be > 0, got 0");
  EXPECT_EQ(OnlyError("drive:\n  changes: {at_s: 30}\n"),
            "case.yaml:2:12: drive.changes: expected a list of {at_s, R_s_ohm, L_d_H, L_q_H}, "
            "got a map");
  EXPECT_EQ(OnlyError("drive:\n  changes: [30]\n"),
            "case.yaml:2:13: drive.changes[0]: expected a map {at_s, R_s_ohm, L_d_H, L_q_H}, "
            "got 30");
}

TEST(ScenarioKeysDriveTest, ValidateDriveParamsRunsInsideTheLoader) {
  // 10 kHz / 3 kHz is no whole number of current-loop periods: only the drive block's
  // own validation knows that rule; its message comes out at the value given
  EXPECT_EQ(OnlyError("drive:\n  speed_loop:\n    rate_Hz: 3000\n"),
            "case.yaml:3:14: drive.speed_loop.rate_Hz: must be current_loop.rate_Hz / an "
            "integer >= 1, got 3000");
  // the key it names was not given: reported at the drive section
  EXPECT_EQ(OnlyError("drive:\n  current_loop: {rate_Hz: 7000}\n"),
            "case.yaml:2:3: drive.speed_loop.rate_Hz: must be current_loop.rate_Hz / an "
            "integer >= 1, got 2000");
  // after a bad key the defaults left in place are not checked against each other
  EXPECT_EQ(ErrorsOf("drive:\n  current_loop: {rate_Hz: 7000}\n  speed_loop: {rate_Hz: -1}\n"),
            std::vector<std::string>{
                "case.yaml:3:25: drive.speed_loop.rate_Hz: must be > 0, got -1"});
}

}  // namespace
}  // namespace heavesim
