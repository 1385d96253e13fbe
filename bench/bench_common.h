// Shared by the benchmarks: Case 1 and its bare Bullet world.
#pragma once

#include <cstdlib>
#include <iostream>
#include <string>

#include "engine/engine.h"
#include "scenario/scenario_loader.h"
#include "sim/simulation.h"
#include "hydro/static_balance.h"

namespace heavesim::bench {

/// Case 1 with the winch following its pay-out profile: the engine spine of issue 2
/// (bench_closed_loop measures the drive and controllers on top of it).
inline Scenario LoadCase1(double duration_s) {
  ScenarioLoad load = LoadScenario(std::string(HEAVESIM_SOURCE_DIR) + "/scenarios/paper/case1.yaml",
                                   {"duration_s=" + std::to_string(duration_s), "control.controller=none"});
  if (!load.ok()) {
    for (const auto& d : load.errors) std::cerr << d.Format() << "\n";
    std::exit(2);
  }
  return *load.scenario;
}

/// The same bodies in the same Bullet world with no wave forces: the hull held up by
/// a constant force equal to the weights, the load hanging on its winch: kinematic, or
/// with `drum_mass_kg` > 0 the drive's drum held by a force equal to the load's weight.
struct BareWorld {
  explicit BareWorld(const Scenario& s, double drum_mass_kg = 0.0)
      : hull(BuildHullModel(s.hull, s.sea.water_density_kgpm3, s.sea.gravity_mps2)),
        engine(WithDrum(MakeEngineDef(s, hull, EquilibriumPose(hull)), drum_mass_kg)) {
    support.force_N = Vec3(0, 0, (hull.mass_kg + s.payload.mass_kg) * s.sea.gravity_mps2);
    length_m = s.rope.length_m;
    hold_N = -s.payload.mass_kg * s.sea.gravity_mps2;
  }
  static EngineDef WithDrum(EngineDef def, double drum_mass_kg) {
    def.drum.reflected_mass_kg = drum_mass_kg;
    return def;
  }
  void Step() {
    engine.SetHullWrench(support);
    if (engine.has_drum())
      engine.SetWinchForce(hold_N);
    else
      engine.SetWinch(length_m, 0.0);
    engine.Step();
  }
  HullModel hull;
  Engine engine;
  Wrench support;
  double length_m;
  double hold_N;
};

}  // namespace heavesim::bench
