// Timing of WaveField::PressureAt for bench/pressure_at_before_after.sh: deep water,
// long-crested 512 components (the same draw for draw before and after), 1000 points
#include <chrono>
#include <cstdio>
#include <vector>
#include "sea/wave_field.h"
using namespace heavesim;
int main() {
  SeaParams p;
  p.model = SeaModel::kJonswap;
  p.hs_m = 2.0; p.tp_s = 8.0; p.components = 512;
  const WaveField waves = WaveField::FromParams(p, 1);
  std::vector<Vec3> points;
  for (int i = 0; i < 1000; ++i)
    points.emplace_back(-20.0 + 0.04 * i, -8.0 + 0.016 * ((i * 37) % 1000), -2.5 + 0.003 * ((i * 11) % 1000));
  std::vector<double> out;
  double best = 1e300, sum = 0;
  for (int rep = 0; rep < 7; ++rep) {
    double t = 20.0;
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < 200; ++i) { waves.PressureAt(points, t, out); sum += out[i]; t += 0.02; }
    const double us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count() / 200;
    if (us < best) best = us;
  }
  std::printf("PressureAt 512 comps x 1000 pts: %.1f us per call (best of 7 x 200), checksum %.17g\n", best, sum);
}
