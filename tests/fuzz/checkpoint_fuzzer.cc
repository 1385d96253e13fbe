// libFuzzer target of the checkpoint file's parser (src/sim/checkpoint_file.h
// ParseCheckpoint). Built by tests/fuzz/CMakeLists.txt with
// -fsanitize=fuzzer,address,undefined; see docs/fuzzing.md.
//
// The input's first byte chooses how much of the file's framing the fuzzer gets for
// free, so that it reaches the fields behind the checksum: bit 0 puts the magic in
// front, bit 1 writes the right checksum at the end. Oracle, besides no crash and no
// undefined behaviour: a file is refused with a CheckpointError naming the path, or it
// parses, and then writing what it parsed gives bytes that parse to the same fields.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "common/random.h"
#include "sim/checkpoint_file.h"

namespace {

[[noreturn]] void Fail(const char* what) {
  std::fprintf(stderr, "checkpoint_fuzzer: %s\n", what);
  std::abort();
}

std::uint64_t Fnv1a64(const std::string& s, std::size_t n) { return heavesim::Fnv1a64(s.data(), n); }

bool Same(const heavesim::Checkpoint& a, const heavesim::Checkpoint& b) {
  return a.heavesim_version == b.heavesim_version && a.scenario_yaml == b.scenario_yaml &&
         a.scenario_source == b.scenario_source && a.scenario_hash == b.scenario_hash && a.plugin_path == b.plugin_path &&
         a.plugin_hash == b.plugin_hash && a.step == b.step && a.data == b.data;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::uint8_t mode = data[0];
  std::string file(reinterpret_cast<const char*>(data + 1), size - 1);
  if (mode & 1) file.insert(0, "HEAVESIM-CHECKPOINT\n");
  if ((mode & 2) && file.size() >= 8) {
    const std::uint64_t sum = Fnv1a64(file, file.size() - 8);
    std::memcpy(file.data() + file.size() - 8, &sum, 8);
  }
  heavesim::Checkpoint parsed;
  try {
    parsed = heavesim::ParseCheckpoint(file, "fuzz.ckpt");
  } catch (const heavesim::CheckpointError& e) {
    if (std::string(e.what()).rfind("fuzz.ckpt: ", 0) != 0) Fail("an error that does not name the file");
    return 0;
  }
  if (parsed.step < 0) Fail("a negative step accepted");
  if (parsed.plugin_path.empty() != parsed.plugin_hash.empty()) Fail("a plugin path without its hash accepted");
  try {
    if (!Same(heavesim::ParseCheckpoint(heavesim::CheckpointFileBytes(parsed), "again"), parsed))
      Fail("a parsed checkpoint written again parses to other fields");
  } catch (const heavesim::CheckpointError&) {
    Fail("a parsed checkpoint written again is refused");
  }
  return 0;
}
