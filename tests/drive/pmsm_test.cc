// The PMSM dq model (Formulas 11-14) and its exact electrical step, against closed
// forms and an independent matrix exponential.
#include "drive/pmsm.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <complex>
#include <unsupported/Eigen/MatrixFunctions>

#include "drive/drive_params.h"

namespace heavesim {
namespace {

PmsmParams PaperMotor() { return DriveParams{}.motor; }

// independent oracle for any L_d, L_q: x(h) from the exponential of the augmented
// matrix [[A, v], [0, 0]] (Eigen's Pade-based MatrixFunctions, not our closed form)
Eigen::Vector2d AugmentedExpOracle(const PmsmElectrical& e, double w_e, const Eigen::Vector2d& x0,
                                   const Eigen::Vector2d& v, double h) {
  Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
  m.topLeftCorner<2, 2>() = ElectricalSystemMatrix(e, w_e) * h;
  m.topRightCorner<2, 1>() = v * h;
  const Eigen::Matrix3d ex = m.exp();
  return ex.topLeftCorner<2, 2>() * x0 + ex.topRightCorner<2, 1>();
}

TEST(PmsmTest, ExactStepEqualsComplexAnalyticSolutionWhenLdEqualsLq) {
  // oracle: with L_d = L_q = L, z = i_d + j i_q obeys z' = -(R/L + j w_e) z + w / L,
  // w = u_d + j (u_q - w_e psi_f), so z(t) = z_ss + (z0 - z_ss) e^{-(R/L + j w_e) t},
  // z_ss = w / (R + j w_e L). Tolerance 1e-9 relative to the current scale: the closed
  // form is exact, only round-off (~1e-15) and std::exp/cos differ.
  const PmsmParams m = PaperMotor();
  const PmsmElectrical& e = m.electrical;
  const double u_d = -12.0, u_q = 310.0, i_d0 = 3.0, i_q0 = -20.0;
  for (double w_e : {0.0, 640.0, -1280.0, 5000.0}) {
    for (double h : {1e-6, 17.5e-6, 50e-6, 1e-3}) {
      const auto map = DiscretiseElectrical(e, w_e, h);
      const Eigen::Vector2d v(u_d / e.L_d_H, (u_q - w_e * m.psi_f_Wb) / e.L_q_H);
      const Eigen::Vector2d x = map.phi * Eigen::Vector2d(i_d0, i_q0) + map.gamma * v;

      using C = std::complex<double>;
      const C w(u_d, u_q - w_e * m.psi_f_Wb);
      const C z_ss = w / C(e.R_s_ohm, w_e * e.L_d_H);
      const C z = z_ss + (C(i_d0, i_q0) - z_ss) * std::exp(-C(e.R_s_ohm / e.L_d_H, w_e) * h);
      const double scale = std::max(std::abs(z), 1.0);
      EXPECT_NEAR(x(0), z.real(), 1e-9 * scale) << "w_e " << w_e << " h " << h;
      EXPECT_NEAR(x(1), z.imag(), 1e-9 * scale) << "w_e " << w_e << " h " << h;
    }
  }
}

TEST(PmsmTest, ExactStepMatchesMatrixExponentialWhenLdDiffersFromLq) {
  // oracle: Eigen's matrix exponential of the augmented system; covers both branches of
  // the closed form (real eigenvalues at low w_e, complex at high w_e) and the series.
  // Tolerance 1e-9 relative: both are exact up to round-off.
  PmsmElectrical e{4.0, 0.05e-3, 0.12e-3};
  const double psi = 0.39;
  const Eigen::Vector2d x0(5.0, -30.0);
  for (double w_e : {0.0, 1.0, 10000.0, 40000.0, 46188.0, -80000.0}) {
    for (double h : {1e-7, 20e-6, 100e-6}) {
      const auto map = DiscretiseElectrical(e, w_e, h);
      const Eigen::Vector2d v(-8.0 / e.L_d_H, (200.0 - w_e * psi) / e.L_q_H);
      const Eigen::Vector2d x = map.phi * x0 + map.gamma * v;
      const Eigen::Vector2d oracle = AugmentedExpOracle(e, w_e, x0, v, h);
      const double scale = std::max(oracle.norm(), 1.0);
      EXPECT_NEAR((x - oracle).norm(), 0.0, 1e-9 * scale) << "w_e " << w_e << " h " << h;
    }
  }
}

TEST(PmsmTest, SubStepHundredTimesLOverRConvergesToDcSteadyState) {
  // oracle: at standstill the DC steady state of Formula 11 is i = u / R. An explicit
  // Euler step of 100 L/R would multiply the error by (1 - 100) per step and blow up;
  // the exact step must land on u/R to round-off (1e-12 relative) after a few steps.
  PmsmParams m = PaperMotor();
  const double h = 100.0 * m.electrical.L_q_H / m.electrical.R_s_ohm;  // 1.75 ms
  ShaftLoad locked{1e30, 0.0, 0.0};  // a locked rotor keeps w_e = 0
  PmsmState s;
  for (int k = 0; k < 5; ++k) PmsmSubStep(m, m.electrical, locked, 20.0, 100.0, h, &s);
  EXPECT_NEAR(s.i_d_A, 20.0 / 4.0, 1e-12 * 25.0);
  EXPECT_NEAR(s.i_q_A, 100.0 / 4.0, 1e-12 * 25.0);
  EXPECT_LT(std::abs(s.speed_rad_s), 1e-20);  // 1e30 kg m^2 is locked in practice
}

TEST(PmsmTest, LongSubStepAtSpeedConvergesToRotatingSteadyState) {
  // oracle: the steady state of Formula 11 at frozen w_e, solved by hand as a 2x2
  // linear system: [R, -w L; w L, R] i = [u_d, u_q - w psi]. Tolerance 1e-9 relative.
  const PmsmParams m = PaperMotor();
  const PmsmElectrical& e = m.electrical;
  const double w_m = 160.0, w_e = m.pole_pairs * w_m, u_d = -1.0, u_q = 354.0;
  const double h = 100.0 * e.L_q_H / e.R_s_ohm;
  ShaftLoad fixed_speed{1e30, 0.0, 0.0};
  PmsmState s;
  s.speed_rad_s = w_m;
  for (int k = 0; k < 5; ++k) PmsmSubStep(m, e, fixed_speed, u_d, u_q, h, &s);
  Eigen::Matrix2d k;
  k << e.R_s_ohm, -w_e * e.L_q_H, w_e * e.L_d_H, e.R_s_ohm;
  const Eigen::Vector2d i = k.inverse() * Eigen::Vector2d(u_d, u_q - w_e * m.psi_f_Wb);
  EXPECT_NEAR(s.i_d_A, i(0), 1e-9 * i.norm());
  EXPECT_NEAR(s.i_q_A, i(1), 1e-9 * i.norm());
  EXPECT_TRUE(std::isfinite(s.i_d_A) && std::isfinite(s.i_q_A));
}

TEST(PmsmTest, TorqueIsFormula13) {
  // oracle: Formula 13 written out by hand, including the reluctance term; exact
  PmsmParams m = PaperMotor();
  PmsmElectrical e{4.0, 0.05e-3, 0.09e-3};
  const double t = ElectromagneticTorque(m, e, -10.0, 30.0);
  EXPECT_DOUBLE_EQ(t, 1.5 * 4 * (0.39 * 30.0 + (0.05e-3 - 0.09e-3) * -10.0 * 30.0));
}

TEST(PmsmTest, MechanicalStepFollowsConstantTorqueAndFrictionSteadyState) {
  // oracle: with a constant torque T_L and friction b the speed tends to T_L / b; the
  // implicit friction makes the discrete fixed point exact. 400 s = 30 J/b, so the
  // transient is e^-30 = 1e-13 of the final value; tolerance 1e-9 relative.
  PmsmParams m = PaperMotor();
  ShaftLoad load{0.0525, 0.004, 10.0};
  PmsmState s;
  // an open circuit (huge R) keeps the currents, hence T_e, at zero (back-EMF current
  // w_e psi_f / R ~ 4e-12 A)
  PmsmElectrical open{1e15, 0.07e-3, 0.07e-3};
  for (int k = 0; k < 400000; ++k) PmsmSubStep(m, open, load, 0.0, 0.0, 1e-3, &s);
  EXPECT_NEAR(s.speed_rad_s, 10.0 / 0.004, 1e-9 * 2500.0);
}

// The precomputed sub-step against the reference PmsmSubStep (its oracle: both are the
// same exact ZOH step with w_e frozen; only the evaluation differs). Tolerance 1e-12
// relative to the state's scale: the series' truncation is < 1.2e-18, what remains is
// round-off of ~40 operations on each side (~1e-15), with a margin of 1000.
TEST(PmsmTest, PrecomputedSubStepEqualsReferenceToRoundOff) {
  const PmsmParams paper = PaperMotor();
  ShaftLoad shaft{0.0525, 0.004, 0.0};
  for (const PmsmElectrical& e : {paper.electrical, PmsmElectrical{5.0, 0.08e-3, 0.08e-3},
                                   PmsmElectrical{4.0, 0.05e-3, 0.12e-3}}) {
    for (double h : {1e-6, 50e-6, 100e-6, 1e-3}) {
      const PmsmStepConstants c = PrecomputeSubStep(paper, e, shaft, h);
      // speeds from rest to far above the top speed: the series, both fallbacks
      for (double w_m : {0.0, 0.3, -12.0, 160.0, -277.0, 2000.0}) {
        for (double t_l : {0.0, 61.3}) {
          PmsmState ref{3.0, -26.0, w_m, 1.5};
          PmsmState fast = ref;
          ShaftLoad load = shaft;
          load.load_torque_Nm = t_l;
          const double t_ref = PmsmSubStep(paper, e, load, -12.0, 354.0, h, &ref);
          const double t_fast = PmsmSubStepPrecomputed(c, t_l, -12.0, 354.0, &fast);
          const double i_scale = std::max({std::abs(ref.i_d_A), std::abs(ref.i_q_A), 1.0});
          EXPECT_NEAR(fast.i_d_A, ref.i_d_A, 1e-12 * i_scale) << "w " << w_m << " h " << h;
          EXPECT_NEAR(fast.i_q_A, ref.i_q_A, 1e-12 * i_scale) << "w " << w_m << " h " << h;
          EXPECT_NEAR(t_fast, t_ref, 1e-12 * std::max(std::abs(t_ref), 1.0));
          EXPECT_NEAR(fast.speed_rad_s, ref.speed_rad_s, 1e-12 * std::max(std::abs(ref.speed_rad_s), 1.0));
          EXPECT_NEAR(fast.angle_rad, ref.angle_rad, 1e-12 * std::max(std::abs(ref.angle_rad), 1.0));
        }
      }
    }
  }
}

TEST(PmsmTest, PrecomputedSubStepTracksReferenceOverOneSecondOfSubSteps) {
  // 20000 coupled sub-steps (the speed feeds the next w_e): a spin-up against a load
  // under a held voltage, the motor going from rest to its rotating steady state.
  // Oracle: the reference step from the same start. The map is contracting, so the
  // round-off differences do not grow; 1e-10 relative allows 100 x growth of 1e-12.
  const PmsmParams m = PaperMotor();
  const ShaftLoad shaft{0.0525, 0.004, 0.0};
  const double h = 50e-6;
  const PmsmStepConstants c = PrecomputeSubStep(m, m.electrical, shaft, h);
  PmsmState ref, fast;
  ShaftLoad load = shaft;
  load.load_torque_Nm = -20.0;
  for (int k = 0; k < 20000; ++k) {
    PmsmSubStep(m, m.electrical, load, -3.0, 300.0, h, &ref);
    PmsmSubStepPrecomputed(c, load.load_torque_Nm, -3.0, 300.0, &fast);
  }
  ASSERT_GT(ref.speed_rad_s, 100.0);  // it did spin up: the coupled terms were exercised
  EXPECT_NEAR(fast.speed_rad_s, ref.speed_rad_s, 1e-10 * ref.speed_rad_s);
  EXPECT_NEAR(fast.angle_rad, ref.angle_rad, 1e-10 * ref.angle_rad);
  EXPECT_NEAR(fast.i_q_A, ref.i_q_A, 1e-10 * std::abs(ref.i_q_A) + 1e-10);
  EXPECT_NEAR(fast.i_d_A, ref.i_d_A, 1e-10 * std::abs(ref.i_q_A) + 1e-10);
}

}  // namespace
}  // namespace heavesim
