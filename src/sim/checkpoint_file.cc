#include "sim/checkpoint_file.h"

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "common/random.h"
#include "common/state_archive.h"

namespace heavesim {

namespace {

constexpr char kMagic[] = "HEAVESIM-CHECKPOINT\n";
constexpr std::size_t kMagicBytes = sizeof(kMagic) - 1;
constexpr const char* kVersion = "heavesim 0.1.0";

}  // namespace

std::string CheckpointFileBytes(const Checkpoint& c) {
  StateWriter w;
  w.Put<std::uint32_t>(kCheckpointFormatVersion);
  w.PutString(kVersion);
  w.PutString(c.scenario_yaml);
  w.PutString(c.scenario_source);
  w.PutString(c.scenario_hash);
  w.PutString(c.plugin_path);
  w.PutString(c.plugin_hash);
  w.Put<std::int64_t>(c.step);
  w.PutBytes(c.data);
  const std::vector<std::uint8_t> body = w.Take();
  std::string file(kMagic, kMagicBytes);
  file.append(reinterpret_cast<const char*>(body.data()), body.size());
  const std::uint64_t sum = Fnv1a64(reinterpret_cast<const std::uint8_t*>(file.data()), file.size());
  file.append(reinterpret_cast<const char*>(&sum), sizeof sum);
  return file;
}

Checkpoint ParseCheckpoint(std::string_view file, const std::string& path) {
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
    c.plugin_path = r.GetString();
    c.plugin_hash = r.GetString();
    const auto step = r.Get<std::int64_t>();
    if (step < 0) throw StateError("negative step " + std::to_string(step));
    c.step = static_cast<long>(step);
    c.data = r.GetBytes();
    if (!r.AtEnd()) throw StateError("trailing bytes");
    if (c.heavesim_version != kVersion)
      throw CheckpointError(path + ": written by " + c.heavesim_version + ", this is " + kVersion);
    if (c.plugin_path.empty() != c.plugin_hash.empty())
      throw StateError("a plugin library's path without its hash, or a hash without a path");
    return c;
  } catch (const StateError& e) {
    throw CheckpointError(path + ": checkpoint is malformed: " + e.what());
  }
}

Checkpoint ReadCheckpoint(const std::string& path) {
  namespace fs = std::filesystem;
  // the file's kind first: opening a FIFO would wait for a writer, reading a device
  // such as /dev/zero would never end
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (ec || !fs::exists(status)) throw CheckpointError(path + ": cannot open the checkpoint (no such file)");
  if (fs::is_directory(status)) throw CheckpointError(path + ": is a folder, not a checkpoint file");
  if (!fs::is_regular_file(status))
    throw CheckpointError(path + ": is not a regular file (a device, FIFO or socket), not a checkpoint");
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) throw CheckpointError(path + ": cannot open the checkpoint: " + ec.message());
  if (size > kCheckpointMaxBytes)
    throw CheckpointError(path + ": is " + std::to_string(size) + " bytes, more than a checkpoint's limit of " +
                          std::to_string(kCheckpointMaxBytes) + " bytes");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw CheckpointError(path + ": cannot open the checkpoint");
  // at most one byte past the cap, whatever the file does meanwhile
  std::string file(static_cast<std::size_t>(size) + 1, '\0');
  in.read(file.data(), static_cast<std::streamsize>(file.size()));
  if (in.bad()) throw CheckpointError(path + ": cannot read the checkpoint");
  file.resize(static_cast<std::size_t>(in.gcount()));
  if (file.size() > size) throw CheckpointError(path + ": the checkpoint grew while it was read");
  return ParseCheckpoint(file, path);
}

}  // namespace heavesim
