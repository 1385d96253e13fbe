// libFuzzer target of the plugin host's table check (src/plugin/plugin_host.h
// CheckedPluginTable, CheckDrum): a winch plugin table built from the input, as a
// library's entry point could return it, is checked before any field is used. Built by
// tests/fuzz/CMakeLists.txt with -fsanitize=fuzzer,address,undefined; see docs/fuzzing.md.
//
// Oracle, besides no crash and no undefined behaviour: the check throws PluginError
// (naming "fuzz.so: FIELD:") or returns a table whose every field keeps the bounds the
// header promises; the drum the input gives is refused or finite and in range.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "plugin/plugin_host.h"

namespace {

using heavesim::PluginError;

[[noreturn]] void Fail(const char* what) {
  std::fprintf(stderr, "plugin_table_fuzzer: %s\n", what);
  std::abort();
}

int Init(void*, const char*, uint64_t, double, double, char*, size_t) { return 0; }
int Step(void*, const hs_winch_measurements*, hs_winch_command*) { return 0; }
void Destroy(void*) {}
void Telemetry(const void*, double*) {}
size_t Save(const void*, void*, size_t) { return 0; }
int Restore(void*, const void*, size_t, char*, size_t) { return 0; }
int Drum(const void*, hs_winch_drum*) { return 0; }

// reads fields off the front of the input; zeros once it runs out
struct Input {
  const std::uint8_t* p;
  std::size_t n;
  template <typename T>
  T Take() {
    T v{};
    const std::size_t k = std::min(sizeof v, n);
    std::memcpy(&v, p, k);
    p += k;
    n -= k;
    return v;
  }
  // a string of up to 300 bytes (longer than any bound), NUL-terminated, or NULL
  const char* String(std::vector<std::string>& keep) {
    const auto len = Take<std::uint16_t>();
    if (len == 0xffff) return nullptr;
    const std::size_t k = std::min<std::size_t>(len % 301, n);
    keep.emplace_back(reinterpret_cast<const char*>(p), k);
    p += k;
    n -= k;
    return keep.back().c_str();
  }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Input in{data, size};
  std::vector<std::string> strings;
  strings.reserve(512);  // c_str() pointers stay valid
  hs_winch_plugin t{};
  t.abi_version = in.Take<std::uint8_t>() % 5;  // 0..4: both sides of the accepted range
  const auto functions = in.Take<std::uint8_t>();
  t.init = functions & 1 ? Init : nullptr;
  t.step = functions & 2 ? Step : nullptr;
  t.destroy = functions & 4 ? Destroy : nullptr;
  t.telemetry = functions & 8 ? Telemetry : nullptr;
  t.save_state = functions & 16 ? Save : nullptr;
  t.restore_state = functions & 32 ? Restore : nullptr;
  t.drum = functions & 64 ? Drum : nullptr;
  const auto sizes = in.Take<std::uint8_t>();
  t.state_bytes = sizes & 1 ? in.Take<std::size_t>() : in.Take<std::uint16_t>();
  t.telemetry_count = sizes & 2 ? in.Take<std::int32_t>() : in.Take<std::uint8_t>() % 8;
  t.state_format_version = in.Take<std::uint32_t>();
  t.name = in.String(strings);
  // names for as many entries as the count says, when it is one the host may read
  std::vector<const char*> names;
  if (t.telemetry_count > 0 && t.telemetry_count <= heavesim::kTelemetryMaxCount) {
    for (int i = 0; i < t.telemetry_count; ++i) names.push_back(in.String(strings));
    t.telemetry_names = sizes & 4 ? nullptr : names.data();
  }
  hs_winch_drum drum{in.Take<double>(), in.Take<double>()};

  try {
    const hs_winch_plugin c = heavesim::CheckedPluginTable(&t, "fuzz.so");
    if (c.abi_version < 1 || c.abi_version > HEAVESIM_WINCH_ABI_VERSION) Fail("a version outside 1..3 accepted");
    if (!c.name || std::strlen(c.name) == 0 || std::strlen(c.name) > heavesim::kPluginNameMaxBytes) Fail("a bad name accepted");
    if (!c.init || !c.step) Fail("a table without init or step accepted");
    if (c.state_bytes > heavesim::kPluginStateMaxBytes) Fail("state_bytes above the bound accepted");
    if (c.telemetry_count < 0 || c.telemetry_count > heavesim::kTelemetryMaxCount) Fail("a bad telemetry_count accepted");
    for (int i = 0; i < c.telemetry_count; ++i)
      if (!c.telemetry_names[i] || std::strlen(c.telemetry_names[i]) > heavesim::kTelemetryNameMaxBytes)
        Fail("a bad telemetry name accepted");
    if (bool(c.save_state) != bool(c.restore_state)) Fail("save_state without restore_state accepted");
    // the newer fields of an older table are never read
    if (c.abi_version < 2 && (c.save_state || c.restore_state || c.state_format_version)) Fail("a v1 table read past its end");
    if (c.abi_version < 3 && c.drum) Fail("a v2 table read past its end");
  } catch (const PluginError& e) {
    if (std::string(e.what()).rfind("fuzz.so: ", 0) != 0) Fail("an error that does not name the plugin");
  }
  try {
    heavesim::CheckDrum(drum, "fuzz.so");
    if (!std::isfinite(drum.reflected_inertia_kg) || !(drum.reflected_inertia_kg > 0.0) ||
        !std::isfinite(drum.reflected_damping_Nspm) || !(drum.reflected_damping_Nspm >= 0.0))
      Fail("a drum outside its range accepted");
  } catch (const PluginError& e) {
    if (std::string(e.what()).rfind("fuzz.so: drum.", 0) != 0) Fail("a drum error that does not name the field");
  }
  return 0;
}
