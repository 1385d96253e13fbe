#include "sim/checkpoint.h"

#include "plugin/plugin_host.h"
#include "sim/output.h"

namespace heavesim {

void WriteCheckpoint(const std::string& path, const Model& model, const Data& data) {
  Checkpoint c;
  c.scenario_yaml = model.scenario.resolved_yaml;
  c.scenario_source = model.scenario.source_path;
  c.scenario_hash = ScenarioHashWithoutDuration(model.scenario);
  if (data.winch && !data.winch->plugin().library_hash().empty()) {
    c.plugin_path = data.winch->plugin().where();
    c.plugin_hash = data.winch->plugin().library_hash();
  }
  c.step = data.step();
  c.data = SaveData(model, data);
  try {
    WriteFileAtomically(path, CheckpointFileBytes(c));
  } catch (const std::exception& e) {
    throw CheckpointError(path + ": cannot write the checkpoint: " + e.what());
  }
}

void CheckResumable(const Checkpoint& c, const Scenario& scenario) {
  if (ScenarioHashWithoutDuration(scenario) != c.scenario_hash)
    throw CheckpointError("the scenario differs from the checkpoint's (only duration_s may change on resume)");
  const bool plugin = scenario.control.mode == WinchMode::kPlugin;
  if (plugin != !c.plugin_hash.empty())
    throw CheckpointError(plugin ? "the checkpoint records no winch plugin library, the scenario loads " +
                                       scenario.control.plugin_path
                                 : "the checkpoint was written with winch plugin " + c.plugin_path +
                                       ", the scenario has the built-in winch");
  if (!plugin) return;
  std::string hash;
  try {
    hash = PluginLibraryHash(scenario.control.plugin_path);
  } catch (const PluginError& e) {
    throw CheckpointError(e.what());
  }
  if (hash != c.plugin_hash)
    throw CheckpointError(scenario.control.plugin_path + ": winch plugin library has hash " + hash +
                          ", the checkpoint was written with " + c.plugin_path + " of hash " + c.plugin_hash +
                          " (resume with the library the run was checkpointed with)");
}

void ResumeFrom(const Checkpoint& c, const Model& model, Data& data) {
  CheckResumable(c, model.scenario);
  // the library may have changed between the check and its loading
  if (data.winch && data.winch->plugin().library_hash() != c.plugin_hash)
    throw CheckpointError(data.winch->plugin().where() + ": winch plugin library loaded with hash " +
                          data.winch->plugin().library_hash() + ", the checkpoint was written with hash " + c.plugin_hash);
  if (c.step > model.rates.total_steps)
    throw CheckpointError("the checkpoint is at step " + std::to_string(c.step) + ", past the end of this run (" +
                          std::to_string(model.rates.total_steps) + " steps)");
  try {
    RestoreData(model, data, c.data);
  } catch (const StateError& e) {
    throw CheckpointError(std::string("checkpoint does not fit this scenario: ") + e.what());
  }
  if (data.step() != c.step) throw CheckpointError("checkpoint step count disagrees with its state");
}

}  // namespace heavesim
