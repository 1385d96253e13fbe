// The `control`, `predict` and `sensors` keys (src/scenario/scenario_keys_control.cc):
// the winch mode, the controller's defaults from the tuning rule and the drive, the
// overlay of given gains, the plugin path, the errors, and WinchConfigYaml.
// Oracle: DefaultControllerParams and LimitsFromRope (src/control/position_controller.h)
// called directly, values written inline, positions counted by hand in the inline YAML.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "scenario/scenario_loader.h"
#include "scenario_test_util.h"

namespace heavesim {
namespace {

using testing_util::ErrorsOf;
using testing_util::Joined;
using testing_util::Messages;
using testing_util::MustLoad;
using testing_util::OnlyError;
using testing_util::ScratchDir;

// the rule's speed-loop bandwidth: the default drive's w_n = 2 pi 20 Hz
const double kDriveSpeedLoopRadS = DriveParams{}.speed_loop.natural_frequency_radps;

// the speed cap: what the default drive does holding the default 1 t (ReachOfDrive,
// tested in tests/drive/drive_params_test.cc), in motor units through G / r = 160 / m;
// no acceleration cap by default
ControlLimits CappedLimits(double speed_max_mps, double increment_max_mps, LimitMode mode = LimitMode::kAbsolute) {
  const DriveReach reach = ReachOfDrive(DriveParams{}, 1000.0 * 9.81);
  ControlLimits l = LimitsFromRope(speed_max_mps, increment_max_mps, 0.25, 40.0);
  l.mode = mode;
  l.speed_cap_rad_s = reach.rope_speed_mps * 160.0;
  return l;
}

// the mpc's model of the drive as the loader derives it: lag 2 zeta (1 - b) / w_n, ramp
// 5 m/s^2 x G / r = 800 rad/s^2 (src/drive/speed_loop.h defaults, b = 0.5, zeta = 1)
ControllerParams Expected(ControllerKind kind, double period_s, double w_s_rad_s,
                          std::uint64_t seed = 1) {
  ControllerParams p = DefaultControllerParams(kind, period_s, w_s_rad_s);
  p.mpc.speed_loop_lag_s = 2.0 * 1.0 * (1.0 - 0.5) / w_s_rad_s;
  p.mpc.ramp_rad_s2 = 5.0 * 40.0 / 0.25;
  p.limits = CappedLimits(1.0, 0.5);
  p.seed = seed;
  return p;
}

TEST(ScenarioKeysControlTest, DefaultIsThePassiveWinch) {
  const Scenario s = MustLoad("seed: 1\n");
  EXPECT_EQ(s.control.mode, WinchMode::kPassive);
  EXPECT_TRUE(s.control.plugin_path.empty());
  EXPECT_EQ(s.control.period_s, 0.01);
  EXPECT_EQ(s.control.speed_max_mps, 1.0);
  EXPECT_EQ(s.control.increment_max_mps, 0.5);
  EXPECT_TRUE(s.control.controller == Expected(ControllerKind::kMptp, 0.01, kDriveSpeedLoopRadS));
  // Formula (37) in motor units: 1 m/s x G / r = 160 rad/s
  EXPECT_EQ(s.control.controller.limits.speed_max_rad_s, 160.0);
  EXPECT_EQ(s.control.controller.limits.increment_max_rad_s, 80.0);
  EXPECT_TRUE(s.predict == PredictorParams{});
  EXPECT_TRUE(s.sensors == SensorsParams{});
}

TEST(ScenarioKeysControlTest, ControllerNamesSelectTheBuiltinWinch) {
  const std::pair<const char*, ControllerKind> kinds[] = {{"pi", ControllerKind::kPi},
                                                          {"adrc", ControllerKind::kAdrc},
                                                          {"mptp", ControllerKind::kMptp},
                                                          {"pso-mptp", ControllerKind::kPsoMptp}};
  for (const auto& [name, kind] : kinds) {
    const Scenario s = MustLoad(std::string("seed: 9\ncontrol: {controller: ") + name + "}\n");
    EXPECT_EQ(s.control.mode, WinchMode::kBuiltin) << name;
    EXPECT_TRUE(s.control.controller == Expected(kind, 0.01, kDriveSpeedLoopRadS, 9));
  }
  EXPECT_EQ(MustLoad("control: {controller: none}\n").control.mode, WinchMode::kPassive);
}

TEST(ScenarioKeysControlTest, DefaultsFollowThePeriodAndTheDrivesSpeedLoop) {
  // at T = 5 ms the speed loop binds: w_c = w_n / 5 = 50 / 5 = 10 rad/s, so Kp = 10
  const Scenario s = MustLoad(
      "drive: {speed_loop: {natural_frequency_radps: 50}}\n"
      "control: {controller: pi, period_s: 0.005}\n");
  ControllerParams want = Expected(ControllerKind::kPi, 0.005, 50.0);
  EXPECT_TRUE(s.control.controller == want);
  EXPECT_DOUBLE_EQ(s.control.controller.pi.kp_1ps, 10.0);
  EXPECT_DOUBLE_EQ(s.control.controller.pi.ki_1ps2, 25.0);
  // and the limits follow the drum and gearbox: 2 m/s x 20 / 0.5 m = 80 rad/s
  const Scenario t = MustLoad(
      "drive: {winch: {drum_radius_m: 0.5, gear_ratio: 20}}\n"
      "control: {speed_max_mps: 2, increment_max_mps: 0.25}\n");
  EXPECT_EQ(t.control.controller.limits.speed_max_rad_s, 80.0);
  EXPECT_EQ(t.control.controller.limits.increment_max_rad_s, 10.0);
}

TEST(ScenarioKeysControlTest, IncrementLimitAsAnAcceleration) {
  // 20 m/s^2 over T = 20 ms is 0.4 m/s per period, 64 rad/s at G / r = 160 / m
  const Scenario s = MustLoad("control: {controller: mptp, period_s: 0.02, acceleration_max_mps2: 20}\n");
  EXPECT_DOUBLE_EQ(s.control.increment_max_mps, 0.4);
  EXPECT_DOUBLE_EQ(s.control.controller.limits.increment_max_rad_s, 64.0);
  // one of the two, not both: the error names the second and where the first is
  const std::string error = OnlyError("control:\n  increment_max_mps: 0.5\n  acceleration_max_mps2: 50\n");
  EXPECT_TRUE(testing_util::Contains(error, "case.yaml:3:")) << error;
  EXPECT_TRUE(testing_util::Contains(error, "control.acceleration_max_mps2")) << error;
  EXPECT_TRUE(testing_util::Contains(error, "is at line 2")) << error;
}

TEST(ScenarioKeysControlTest, CapsFollowTheDrive) {
  // a 1500 V bus lifts the voltage-limited speed; no acceleration cap unless given
  const Scenario s = MustLoad("drive: {inverter: {dc_bus_V: 1500}}\ncontrol: {controller: pi}\n");
  DriveParams drive;
  drive.inverter.dc_bus_V = 1500;
  EXPECT_DOUBLE_EQ(s.control.speed_cap_mps, ReachOfDrive(drive, 1000.0 * 9.81).rope_speed_mps);
  EXPECT_GT(s.control.speed_cap_mps, MustLoad("seed: 1\n").control.speed_cap_mps);
  EXPECT_TRUE(std::isinf(s.control.acceleration_cap_mps2));
  EXPECT_DOUBLE_EQ(s.control.controller.limits.speed_cap_rad_s, s.control.speed_cap_mps * 160.0);
}

TEST(ScenarioKeysControlTest, HarmonicBankIsCheckedWhereItIsWritten) {
  // min < max, and max below the Nyquist rate pi / T (314 rad/s at T = 10 ms)
  const std::string order = OnlyError("predict:\n  harmonic_min_radps: 3\n  harmonic_max_radps: 2\n");
  EXPECT_TRUE(testing_util::Contains(order, "case.yaml:2:")) << order;
  EXPECT_TRUE(testing_util::Contains(order, "predict.harmonic_min_radps")) << order;
  const std::string nyquist = OnlyError("predict:\n  harmonic_max_radps: 400\n");
  EXPECT_TRUE(testing_util::Contains(nyquist, "case.yaml:2:")) << nyquist;
  EXPECT_TRUE(testing_util::Contains(nyquist, "Nyquist")) << nyquist;
}

TEST(ScenarioKeysControlTest, GivenGainsAreLaidOverTheRule) {
  const Scenario s = MustLoad("control: {controller: pi, pi: {kp_1ps: 30}}\n");
  EXPECT_EQ(s.control.controller.pi.kp_1ps, 30.0);
  EXPECT_EQ(s.control.controller.pi.ki_1ps2, 100.0);  // still the rule's w_c^2 / 4
}

TEST(ScenarioKeysControlTest, EveryKeyReachesItsField) {
  const Scenario s = MustLoad(R"(
duration_s: 30
seed: 42
control:
  controller: pso-mptp
  period_s: 0.02
  limits: deviation
  speed_max_mps: 0.8
  increment_max_mps: 0.4
  speed_cap_mps: 3
  acceleration_cap_mps2: 4
  pi: {kp_1ps: 12, ki_1ps2: 40}
  adrc: {b0: 1.1, controller_bandwidth_radps: 15, observer_bandwidth_radps: 70, td_bandwidth_radps: 50}
  mptp: {prediction_horizon: 30, control_horizon: 3, q_weight: 2, r_weight: 0.05,
         form: hold_speed}
  mpc: {prediction_horizon: 40, control_horizon: 6, q_weight: 3, r_weight: 0.2, speed_loop_lag_s: 0.005}
  pso: {swarm_size: 40, iterations: 80, inertia: 0.6, cognitive: 1.4, social: 1.6,
        velocity_clamp: 0.4, penalty_factor: 20}
  qp: {max_iterations: 500, dual_tolerance: 1.0e-10}
predict: {mode: ar, ar_order: 12, ar_forgetting: 0.99, ar_decimation: 2}
sensors: {noise_sigma_m: 0.05, noise_fraction: 0.05, angle_noise_sigma_deg: 0.1,
          delay_s: 0.02, rate_Hz: 50}
)");
  ControlParams want;
  want.mode = WinchMode::kBuiltin;
  want.period_s = 0.02;
  want.limit_mode = LimitMode::kDeviation;
  want.speed_max_mps = 0.8;
  want.increment_max_mps = 0.4;
  want.speed_cap_mps = 3.0;
  want.acceleration_cap_mps2 = 4.0;
  ControllerParams& c = want.controller;
  c.kind = ControllerKind::kPsoMptp;
  c.limits = LimitsFromRope(0.8, 0.4, 0.25, 40.0);
  c.limits.mode = LimitMode::kDeviation;
  c.limits.speed_cap_rad_s = 3.0 * 160.0;
  c.limits.increment_cap_rad_s = 4.0 * 0.02 * 160.0;
  c.pi = PiGains{12, 40};
  c.adrc = AdrcGains{1.1, 15, 70, 50};
  c.mptp = MptpParams{30, 3, 2, 0.05, MptpForm::kHoldSpeed};
  c.mpc = MpcParams{40, 6, 3, 0.2, 0.005, 5.0 * 40.0 / 0.25};  // the ramp from the drive
  c.pso = PsoSettings{40, 80, 0.6, 1.4, 1.6, 0.4, 20};
  c.qp = QpSettings{500, 1e-10};
  c.seed = 42;
  EXPECT_TRUE(s.control == want);
  EXPECT_TRUE((s.predict == PredictorParams{PredictorKind::kAutoregressive, 12, 0.99, 2}));
  SensorsParams sensors;
  sensors.noise_sigma_m = 0.05;
  sensors.noise_fraction = 0.05;
  sensors.angle_noise_sigma_deg = 0.1;
  sensors.delay_s = 0.02;
  sensors.rate_hz = 50;
  EXPECT_TRUE(s.sensors == sensors);
}

TEST(ScenarioKeysControlTest, HarmonicPredictorKeysReachTheirFields) {
  // oracle: the struct written field by field
  const Scenario s = MustLoad(R"(
predict: {mode: harmonic, harmonic_count: 12, harmonic_min_radps: 0.3, harmonic_max_radps: 2,
          harmonic_heave_m: 0.8, harmonic_coherence_s: 20, harmonic_noise_m: 0.01,
          harmonic_level_rate_mps: 0.1}
)");
  PredictorParams want;
  want.kind = PredictorKind::kHarmonic;
  want.harmonic_count = 12;
  want.harmonic_min_radps = 0.3;
  want.harmonic_max_radps = 2.0;
  want.harmonic_heave_m = 0.8;
  want.harmonic_coherence_s = 20.0;
  want.harmonic_noise_m = 0.01;
  want.harmonic_level_rate_mps = 0.1;
  EXPECT_TRUE(s.predict == want);
  EXPECT_EQ(OnlyError("predict:\n  harmonic_count: 0\n"),
            "case.yaml:2:19: predict.harmonic_count: must be in [1, 100], got 0");
  EXPECT_EQ(OnlyError("predict:\n  harmonic_noise_m: 0\n"),
            "case.yaml:2:21: predict.harmonic_noise_m: must be > 0, got 0");
}

TEST(ScenarioKeysControlTest, OracleRecordKeysReachTheirFields) {
  const Scenario s = MustLoad("predict: {oracle_record: closed_loop, oracle_iterations: 4}\n");
  PredictorParams want;
  want.oracle_record = OracleRecord::kClosedLoop;
  want.oracle_iterations = 4;
  EXPECT_TRUE(s.predict == want);
  EXPECT_EQ(OnlyError("predict:\n  oracle_record: closed\n"),
            "case.yaml:2:18: predict.oracle_record: must be one of passive, closed_loop; got \"closed\" "
            "(did you mean closed_loop?)");
  EXPECT_EQ(OnlyError("predict:\n  oracle_iterations: 0\n"),
            "case.yaml:2:22: predict.oracle_iterations: must be in [1, 10], got 0");
}

TEST(ScenarioKeysControlTest, PluginPathIsRelativeToTheFileThatWritesIt) {
  ScratchDir dir;
  const std::string lib = dir.Write("plugins/libmine.so", "not really a library\n");
  dir.Write("plugins/winch.yaml", "control: {plugin: libmine.so}\n");
  const std::string top = dir.Write("runs/run.yaml", "extends: ../plugins/winch.yaml\n");
  const ScenarioLoad load = LoadScenario(top);
  ASSERT_TRUE(load.ok()) << Joined(load);
  const std::string expected = std::filesystem::absolute(lib).lexically_normal().string();
  EXPECT_EQ(load.scenario->control.mode, WinchMode::kPlugin);
  EXPECT_EQ(load.scenario->control.plugin_path, expected);
  EXPECT_NE(load.resolved_yaml.find(expected), std::string::npos) << load.resolved_yaml;
  // null drops an inherited plugin, and a built-in controller may then run
  const ScenarioLoad child = LoadScenario(top, {"control.plugin=~", "control.controller=pi"});
  ASSERT_TRUE(child.ok()) << Joined(child);
  EXPECT_EQ(child.scenario->control.mode, WinchMode::kBuiltin);
  EXPECT_TRUE(child.scenario->control.plugin_path.empty());
}

TEST(ScenarioKeysControlTest, BadControllerNameSuggestsTheClosest) {
  EXPECT_EQ(OnlyError("control:\n  controller: pso_mptp\n"),
            "case.yaml:2:15: control.controller: must be one of none, pi, adrc, mptp, pso-mptp, mpc; "
            "got \"pso_mptp\" (did you mean pso-mptp?)");
  EXPECT_EQ(OnlyError("control:\n  mptp: {form: hold}\n"),
            "case.yaml:2:16: control.mptp.form: must be one of paper_deviation, hold_speed; got "
            "\"hold\" (did you mean hold_speed?)");
  EXPECT_EQ(OnlyError("control:\n  period: 0.01\n"),
            "case.yaml:2:3: control.period: unknown key; did you mean \"control.period_s\"?");
  EXPECT_EQ(OnlyError("predict:\n  mode: AR\n"),
            "case.yaml:2:9: predict.mode: must be one of oracle, ar, harmonic, combined; got \"AR\" (did you mean ar?)");
}

TEST(ScenarioKeysControlTest, PeriodMustBeAWholeNumberOfPhysicsSteps) {
  EXPECT_EQ(OnlyError("control:\n  period_s: 0.0015\n"),
            "case.yaml:2:13: control.period_s: must be a whole multiple of the physics step "
            "1/physics.rate_Hz = 0.001 s (within 1e-9 relative), got 0.0015 (1.5 steps)");
  EXPECT_EQ(OnlyError("control:\n  period_s: 0.0005\n"),
            "case.yaml:2:13: control.period_s: must be a whole multiple of the physics step "
            "1/physics.rate_Hz = 0.001 s (within 1e-9 relative), got 0.0005 (0.5 steps)");
  // the default period against a given rate is reported at the rate
  EXPECT_EQ(OnlyError("physics:\n  rate_Hz: 333\n"),
            "case.yaml:2:12: physics.rate_Hz: must make control.period_s (0.01) a whole multiple "
            "of the physics step 1/physics.rate_Hz (within 1e-9 relative), got 333 (3.33 steps)");
  // round-off of a whole multiple is no error: 0.03 s at 300 Hz is 9 steps
  EXPECT_EQ(MustLoad("physics: {rate_Hz: 300}\ncontrol: {period_s: 0.03}\n").control.period_s, 0.03);
  EXPECT_EQ(OnlyError("duration_s: 0.005\n"),
            "case.yaml:1:13: duration_s: must be >= control.period_s (0.01), got 0.005");
  EXPECT_EQ(OnlyError("duration_s: 1\ncontrol: {period_s: 2}\n"),
            "case.yaml:2:21: control.period_s: must be <= duration_s (1), got 2");
}

TEST(ScenarioKeysControlTest, PluginProblems) {
  ScratchDir dir;
  dir.Write("lib.so", "x\n");
  const std::string missing = dir.Write("missing.yaml", "control:\n  plugin: nowhere/libx.so\n");
  EXPECT_EQ(Messages(LoadScenario(missing)),
            std::vector<std::string>{
                missing + ":2:11: control.plugin: file not found: " +
                std::filesystem::absolute(dir.path() / "nowhere/libx.so").lexically_normal().string()});
  const std::string both = dir.Write("both.yaml", "control:\n  controller: pi\n  plugin: lib.so\n");
  EXPECT_EQ(Messages(LoadScenario(both)),
            std::vector<std::string>{both + ":3:11: control.plugin: give control.plugin or a "
                                            "built-in control.controller (pi), not both; set "
                                            "control.controller: none to run the plugin"});
  const std::string none =
      dir.Write("none.yaml", "control:\n  controller: none\n  plugin: lib.so\n");
  EXPECT_TRUE(LoadScenario(none).ok());
  const std::string folder = dir.Write("folder.yaml", "control: {plugin: .}\n");
  EXPECT_EQ(Messages(LoadScenario(folder)),
            std::vector<std::string>{folder + ":1:19: control.plugin: not a regular file: " +
                                     std::filesystem::absolute(dir.path() / ".")
                                         .lexically_normal()
                                         .string()});
}

TEST(ScenarioKeysControlTest, GainRangesAndHorizons) {
  EXPECT_EQ(OnlyError("control:\n  pi: {kp_1ps: -1}\n"),
            "case.yaml:2:16: control.pi.kp_1ps: must be >= 0, got -1");
  EXPECT_EQ(OnlyError("control:\n  adrc: {b0: 0}\n"),
            "case.yaml:2:14: control.adrc.b0: must be > 0, got 0");
  EXPECT_EQ(OnlyError("control:\n  mptp: {prediction_horizon: 201}\n"),
            "case.yaml:2:30: control.mptp.prediction_horizon: must be in [1, 200], got 201");
  EXPECT_EQ(OnlyError("control:\n  mptp: {prediction_horizon: 10, control_horizon: 12}\n"),
            "case.yaml:2:51: control.mptp.control_horizon: must be <= "
            "control.mptp.prediction_horizon (10), got 12");
  EXPECT_EQ(OnlyError("control:\n  pso: {penalty_factor: 0.5}\n"),
            "case.yaml:2:25: control.pso.penalty_factor: must be >= 1, got 0.5");
  EXPECT_EQ(OnlyError("control:\n  qp: {max_iterations: -1}\n"),
            "case.yaml:2:24: control.qp.max_iterations: must be in [0, 1000000], got -1");
  EXPECT_EQ(OnlyError("predict:\n  ar_forgetting: 0\n"),
            "case.yaml:2:18: predict.ar_forgetting: must be in (0, 1], got 0");
  EXPECT_EQ(OnlyError("predict:\n  ar_order: 65\n"),
            "case.yaml:2:13: predict.ar_order: must be in [0, 64], got 65");
  EXPECT_EQ(OnlyError("sensors:\n  noise_fraction: 5\n"),
            "case.yaml:2:19: sensors.noise_fraction: must be in [0, 1], got 5");
  EXPECT_EQ(OnlyError("sensors:\n  delay_s: -0.1\n"),
            "case.yaml:2:12: sensors.delay_s: must be >= 0, got -0.1");
}

TEST(ScenarioKeysControlTest, MakeControllerRunsInsideTheLoader) {
  // Nc = 150 <= Np passes the keys; the controller itself allows at most 100
  const std::string yaml =
      "control:\n  controller: mptp\n  mptp: {prediction_horizon: 200, control_horizon: 150}\n";
  EXPECT_EQ(OnlyError(yaml),
            "case.yaml:3:52: control.mptp.control_horizon: must be in [1, min(prediction_horizon, "
            "100)], got 150");
  // only a controller that will run is built
  EXPECT_TRUE(LoadScenarioFromString(yaml, "case.yaml", {"control.controller=none"}).ok());
}

TEST(ScenarioKeysControlTest, WinchConfigValidatesOnItsOwnAndGivesTheSameWinch) {
  // a slow physics rate, so that the defaulted hydro and output rates must be carried
  const ScenarioLoad load = LoadScenarioFromString(R"(
duration_s: 100
seed: 77
physics: {rate_Hz: 40, output_rate_Hz: 20}
hull: {hydro_rate_Hz: 20}
rope: {length_m: 30}
drive:
  winch: {gear_ratio: 50}
  changes: [{at_s: 30, R_s_ohm: 5}]
control: {controller: adrc, period_s: 0.05, adrc: {b0: 2}}
)",
                                                   "case.yaml");
  ASSERT_TRUE(load.ok()) << Joined(load);
  const std::string config = WinchConfigYaml(load);
  EXPECT_EQ(config.find("rope"), std::string::npos) << config;
  // of the sea only g, which the drive's reach holding m g needs
  EXPECT_EQ(config.find("heading"), std::string::npos) << config;
  EXPECT_EQ(config.find("model"), std::string::npos) << config;
  const ScenarioLoad winch = LoadScenarioFromString(config, "winch-config");
  ASSERT_TRUE(winch.ok()) << Joined(winch) << config;
  EXPECT_TRUE(winch.scenario->drive == load.scenario->drive);
  EXPECT_TRUE(winch.scenario->control == load.scenario->control);
  EXPECT_EQ(winch.scenario->seed, 77u);
  EXPECT_EQ(winch.scenario->physics.rate_hz, 40);
  // the same text from the loaded Scenario alone
  EXPECT_EQ(WinchConfigYaml(*load.scenario), config);
  // nothing to configure from a scenario that did not load
  EXPECT_EQ(WinchConfigYaml(LoadScenarioFromString("seed: x\n", "bad.yaml")), "");
}

TEST(ScenarioKeysControlTest, WinchConfigCarriesThePayloadTheSpeedCapIsDerivedFrom) {
  // the default control.speed_cap_mps is the drive's reach holding the payload's weight:
  // a plugin configured from the winch document must derive it from the same 5 t, not
  // from the default 1 t (the cap a 1 t load allows is faster than this drive with 5 t)
  const ScenarioLoad load = LoadScenarioFromString(R"(
payload: {mass_kg: 5000, size_m: [1.5, 1.5, 1.2]}
drive:
  winch: {gear_ratio: 160}
  speed_loop: {design_payload_kg: 5000}
control: {controller: mptp}
)",
                                                   "case.yaml");
  ASSERT_TRUE(load.ok()) << Joined(load);
  const ScenarioLoad winch = LoadScenarioFromString(WinchConfigYaml(load), "winch-config");
  ASSERT_TRUE(winch.ok()) << Joined(winch);
  EXPECT_EQ(winch.scenario->payload.mass_kg, 5000.0);
  EXPECT_EQ(winch.scenario->control.speed_cap_mps, load.scenario->control.speed_cap_mps);
  EXPECT_TRUE(winch.scenario->control == load.scenario->control);
  // and that cap is the heavier load's: below the one the default payload would give
  const ScenarioLoad light = LoadScenarioFromString("drive:\n  winch: {gear_ratio: 160}\n", "light.yaml");
  ASSERT_TRUE(light.ok()) << Joined(light);
  EXPECT_LT(load.scenario->control.speed_cap_mps, light.scenario->control.speed_cap_mps);
}

}  // namespace
}  // namespace heavesim
