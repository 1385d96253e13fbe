// Simulation: a Model and its Data in one object, for code that steps a single run by
// hand (tests, benchmarks, the live renderer). It is the same Step as every command.
#pragma once

#include <memory>

#include "sim/data.h"
#include "sim/model.h"
#include "sim/step.h"

namespace heavesim {

class Simulation {
 public:
  explicit Simulation(const Scenario& scenario, const CompileOptions& options = {})
      : model_(CompileModel(scenario, options)), data_(*model_) {}
  explicit Simulation(std::shared_ptr<const Model> model) : model_(std::move(model)), data_(*model_) {}

  /// One physics step of 1 / physics.rate_hz.
  void Step() { heavesim::Step(*model_, data_); }
  SimSample Sample() const { return heavesim::Sample(*model_, data_); }

  const Model& model() const { return *model_; }
  const Data& data() const { return data_; }
  Data& data() { return data_; }
  double time_s() const { return data_.time_s(); }
  long steps() const { return data_.step(); }
  double dt_s() const { return model_->rates.physics_dt_s; }
  const EngineState& engine_state() const { return data_.engine_state(); }
  const HullModel& hull() const { return model_->hull; }
  const WaveField& waves() const { return model_->waves; }
  const Scenario& scenario() const { return model_->scenario; }
  /// The winch loop when the winch is driven (null when passive).
  WinchLoop* winch_loop() const { return data_.winch.get(); }
  /// The hull wrench applied in the last step (hydrostatic + wave + damping + mooring).
  const Wrench& last_hull_wrench() const { return data_.hydro.applied; }
  /// The hull's rest pose (static balance with the load hanging).
  const Pose& rest_pose() const { return model_->rest_pose; }

 private:
  std::shared_ptr<const Model> model_;
  Data data_;
};

}  // namespace heavesim
