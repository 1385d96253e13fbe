#include "sim/checkpoint.h"

#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>

#include "sim/output.h"

namespace heavesim {

namespace {

constexpr char kMagic[] = "HEAVESIM-CHECKPOINT\n";
constexpr std::size_t kMagicBytes = sizeof(kMagic) - 1;
constexpr const char* kVersion = "heavesim 0.1.0";

std::uint64_t Fnv1a64(const std::uint8_t* p, std::size_t n) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (std::size_t i = 0; i < n; ++i) {
    h ^= p[i];
    h *= 0x100000001b3ULL;
  }
  return h;
}

std::string Hex(std::uint64_t v) {
  char b[17];
  std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(v));
  return b;
}

}  // namespace

std::string ScenarioHashWithoutDuration(const Scenario& s) {
  // the resolved text has one top-level `duration_s:` line (keys sorted, unindented)
  std::istringstream in(s.resolved_yaml);
  std::string kept;
  for (std::string line; std::getline(in, line);)
    if (line.rfind("duration_s:", 0) != 0) kept += line + "\n";
  return Hex(Fnv1a64(reinterpret_cast<const std::uint8_t*>(kept.data()), kept.size()));
}

void WriteCheckpoint(const std::string& path, const Model& model, const Data& data) {
  StateWriter w;
  w.Put<std::uint32_t>(kCheckpointFormatVersion);
  w.PutString(kVersion);
  w.PutString(model.scenario.resolved_yaml);
  w.PutString(model.scenario.source_path);
  w.PutString(ScenarioHashWithoutDuration(model.scenario));
  w.Put<std::int64_t>(data.step());
  w.PutBytes(SaveData(model, data));
  std::vector<std::uint8_t> body = w.Take();
  std::string file(kMagic, kMagicBytes);
  file.append(reinterpret_cast<const char*>(body.data()), body.size());
  const std::uint64_t sum = Fnv1a64(reinterpret_cast<const std::uint8_t*>(file.data()), file.size());
  file.append(reinterpret_cast<const char*>(&sum), sizeof sum);
  try {
    WriteFileAtomically(path, file);
  } catch (const std::exception& e) {
    throw CheckpointError(path + ": cannot write the checkpoint: " + e.what());
  }
}

Checkpoint ReadCheckpoint(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw CheckpointError(path + ": cannot open the checkpoint");
  const std::string file((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (file.size() < kMagicBytes || file.compare(0, kMagicBytes, kMagic) != 0)
    throw CheckpointError(path + ": not a HeaveSim checkpoint");
  if (file.size() < kMagicBytes + 4 + 8) throw CheckpointError(path + ": checkpoint is truncated");
  const auto* bytes = reinterpret_cast<const std::uint8_t*>(file.data());
  std::uint32_t version = 0;
  std::memcpy(&version, bytes + kMagicBytes, sizeof version);
  if (version != kCheckpointFormatVersion)
    throw CheckpointError(path + ": checkpoint format version " + std::to_string(version) + ", this heavesim reads version " +
                          std::to_string(kCheckpointFormatVersion));
  const std::size_t body_end = file.size() - sizeof(std::uint64_t);
  std::uint64_t stored = 0;
  std::memcpy(&stored, bytes + body_end, sizeof stored);
  if (Fnv1a64(bytes, body_end) != stored)
    throw CheckpointError(path + ": checkpoint is truncated or corrupted (checksum mismatch)");
  try {
    StateReader r(bytes + kMagicBytes, body_end - kMagicBytes);
    r.Get<std::uint32_t>();
    Checkpoint c;
    c.heavesim_version = r.GetString();
    c.scenario_yaml = r.GetString();
    c.scenario_source = r.GetString();
    c.scenario_hash = r.GetString();
    c.step = static_cast<long>(r.Get<std::int64_t>());
    c.data = r.GetBytes();
    if (!r.AtEnd()) throw StateError("trailing bytes");
    if (c.heavesim_version != kVersion)
      throw CheckpointError(path + ": written by " + c.heavesim_version + ", this is " + kVersion);
    return c;
  } catch (const StateError& e) {
    throw CheckpointError(path + ": checkpoint is malformed: " + e.what());
  }
}

void ResumeFrom(const Checkpoint& c, const Model& model, Data& data) {
  if (ScenarioHashWithoutDuration(model.scenario) != c.scenario_hash)
    throw CheckpointError("the scenario differs from the checkpoint's (only duration_s may change on resume)");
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
