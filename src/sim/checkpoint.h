// Checkpoints: a run's Data at one step, written so that resuming it gives exactly the
// run that was not stopped. The file's layout and its bounded reading are in
// sim/checkpoint_file.h; here a Model and its Data go in and come out. A checkpoint that
// is not this run's (another scenario, another build of its winch plugin) is refused
// with a CheckpointError before anything it names is loaded.
#pragma once

#include "sim/checkpoint_file.h"
#include "sim/data.h"
#include "sim/model.h"

namespace heavesim {

/// Throws CheckpointError (and PluginError when the winch plugin cannot save).
void WriteCheckpoint(const std::string& path, const Model& model, const Data& data);
/// Before the Model is compiled (which loads the winch plugin): throws CheckpointError
/// when `scenario` is not the checkpoint's (duration aside), or when the plugin library
/// it names is not the one the checkpoint was written with (both hashes in the message).
void CheckResumable(const Checkpoint& checkpoint, const Scenario& scenario);
/// Throws CheckpointError when the scenario is not the checkpoint's (duration aside),
/// the loaded plugin is not the checkpoint's, or the run would end before the
/// checkpoint; restores the Data otherwise.
void ResumeFrom(const Checkpoint& checkpoint, const Model& model, Data& data);

}  // namespace heavesim
