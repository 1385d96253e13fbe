// Radiation memory of Cummins' equation, from a database's B(w):
//   F_rad(t) = -A(inf) x''(t) - int_0^t K(t - tau) x'(tau) dtau,
//   K(t) = (2 / pi) int_0^inf B(w) cos(w t) dw                   (Ogilvie's relations)
// B(w) is taken linear between the database's frequencies, linear from B(0) = 0 to the
// first, and falling as B_N (w_N / w)^2 past the last (the tail's integral in closed form
// with the sine integral). K is sampled every dt over a window of length T and the
// convolution is the trapezoid rule over that window: a cheap, exact-for-the-samples
// realisation with no fitting step (a state-space fit would be faster still but can fail
// to fit; at 50 Hz and 20 s the convolution is a 1001-term dot product per coupled entry).
// What the realisation reproduces of the database (RealisedDampingAt, RealisedAddedMassAt,
// FitErrorOf) is its whole error: the tail model, the sampling and the truncation.
// inputs: twist at the reference point, heading frame   output: memory force -mu(t)
#pragma once

#include <vector>

#include <Eigen/Core>

#include "common/state_archive.h"
#include "hydro/hydro_database.h"

namespace heavesim {

struct RadiationKernel {
  double dt_s = 0.02;
  int samples = 0;  // N: t_j = j dt, j = 0..N-1
  std::vector<Mat6> kernel;  // K(t_j), N s/m^2 ... (tests, diagnostics)
  // the entries the convolution runs over: those whose B(w) is not zero everywhere (a
  // hull symmetric about its centreline couples surge, heave and pitch, and sway, roll
  // and yaw, so at most 18 of the 36), each with W_j = dt w_j K_rc(t_j), the trapezoid
  // weights w_j folded in
  struct Entry {
    int row = 0, col = 0;
    Eigen::VectorXd weighted;  // N
  };
  std::vector<Entry> entries;
  Mat6 Weighted(int j) const;  // dt w_j K(t_j)
};

/// K(t) of the database's B(w) (with the tails above) at one time.
Mat6 RadiationKernelAt(const HydroDatabase& db, double t_s);
/// The kernel sampled every dt_s over [0, window_s].
RadiationKernel MakeRadiationKernel(const HydroDatabase& db, double dt_s, double window_s);

/// What the discrete convolution does to a harmonic velocity of frequency w:
/// sum_j W_j e^{-i w t_j} = B_r(w) + i w (A_r(w) - A(inf)).
Mat6 RealisedDampingAt(const RadiationKernel& k, double omega_rad_s);
Mat6 RealisedAddedMassAt(const RadiationKernel& k, const Mat6& added_mass_infinite, double omega_rad_s);

/// The realisation against the database at the database's frequencies, per DOF (surge..
/// yaw, the diagonal): max_w |B_r - B| / max_w |B| and max_w |A_r - A| / max_w |A - A(inf)|
/// (0 where the database's diagonal is zero), and the worst of each.
struct RadiationFitError {
  Vec6 damping = Vec6::Zero();
  Vec6 added_mass = Vec6::Zero();
  double damping_max = 0.0;
  double added_mass_max = 0.0;
};
RadiationFitError FitErrorOf(const HydroDatabase& db, const RadiationKernel& k);

/// The velocity history the convolution runs over, newest first, zero before the start
/// (the hull at rest). Push one velocity per hydro update and get mu = sum_j W_j v_{n-j}.
class RadiationMemory {
 public:
  explicit RadiationMemory(const RadiationKernel& kernel);
  /// Records v (surge..yaw velocity, heading frame) as the newest sample and returns mu
  /// (the memory force is -mu).
  Vec6 Push(const Vec6& velocity);
  void SaveState(StateWriter& out) const;
  void LoadState(StateReader& in);

 private:
  const RadiationKernel& kernel_;
  // per DOF, each sample written twice, at p and p + N, so that [p, p + N) is the window,
  // newest first, without wrapping
  std::vector<double> history_;  // 6 DOFs x 2N samples
  int head_ = 0;
};

}  // namespace heavesim
