#include "plugin/plugin_host.h"
#include "common/format_number.h"

#include <dlfcn.h>
#include <nettle/sha2.h>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace heavesim {

namespace {

[[noreturn]] void Refuse(const std::string& where, const std::string& field, const std::string& what) {
  throw PluginError(where + ": " + field + ": " + what);
}

// a value as given (all its digits), a bound as written (1e+12)
std::string Number(double v) { return PrintfNumber("%.17g", v); }
std::string Bound(double v) { return PrintfNumber("%g", v); }

// a NUL-terminated string of at most max_bytes characters, each accepted by `ok`
std::string BoundedName(const char* text, std::size_t max_bytes, bool (*ok)(unsigned char), const std::string& where,
                        const std::string& field) {
  if (!text) Refuse(where, field, "is NULL");
  const std::size_t n = strnlen(text, max_bytes + 1);
  if (n == 0) Refuse(where, field, "is empty");
  if (n > max_bytes) Refuse(where, field, "is longer than " + std::to_string(max_bytes) + " characters");
  for (std::size_t i = 0; i < n; ++i)
    if (!ok(static_cast<unsigned char>(text[i])))
      Refuse(where, field, "has character " + std::to_string(static_cast<unsigned char>(text[i])) + " at " +
                               std::to_string(i) + " (" + (field == "name" ? "printable ASCII" : "letters, digits, '_' or '.'") +
                               " only)");
  return std::string(text, n);
}

bool Printable(unsigned char c) { return c >= 0x20 && c < 0x7f; }
bool ColumnCharacter(unsigned char c) { return std::isalnum(c) || c == '_' || c == '.'; }

}  // namespace

hs_winch_plugin CheckedPluginTable(const hs_winch_plugin* table, const std::string& where) {
  if (!table) throw PluginError(where + ": " HEAVESIM_WINCH_ENTRY_POINT "() returned no plugin table");
  const std::uint32_t version = table->abi_version;
  if (version < 1u || version > HEAVESIM_WINCH_ABI_VERSION) {
    throw PluginError(where + ": plugin ABI version " + std::to_string(version) + ", this heavesim speaks versions 1 to " +
                      std::to_string(HEAVESIM_WINCH_ABI_VERSION));
  }
  // an older table ends before the newer fields: copy only what it has
  const std::size_t bytes_of_version[] = {0, HEAVESIM_WINCH_V1_TABLE_BYTES, HEAVESIM_WINCH_V2_TABLE_BYTES,
                                          sizeof(hs_winch_plugin)};
  hs_winch_plugin t{};
  std::memcpy(&t, table, bytes_of_version[version]);
  BoundedName(t.name, kPluginNameMaxBytes, Printable, where, "name");
  if (!t.init) Refuse(where, "init", "is NULL (every ABI version needs it)");
  if (!t.step) Refuse(where, "step", "is NULL (every ABI version needs it)");
  if (t.state_bytes > kPluginStateMaxBytes)
    Refuse(where, "state_bytes", "must be at most " + std::to_string(kPluginStateMaxBytes) + ", got " + std::to_string(t.state_bytes));
  if (t.telemetry_count < 0 || t.telemetry_count > kTelemetryMaxCount)
    Refuse(where, "telemetry_count", "must be in 0.." + std::to_string(kTelemetryMaxCount) + ", got " + std::to_string(t.telemetry_count));
  if (t.telemetry_count > 0 && !t.telemetry_names)
    Refuse(where, "telemetry_names", "is NULL with telemetry_count " + std::to_string(t.telemetry_count));
  if (t.telemetry_count > 0 && !t.telemetry)
    Refuse(where, "telemetry", "is NULL with telemetry_count " + std::to_string(t.telemetry_count));
  std::vector<std::string> names;
  for (int i = 0; i < t.telemetry_count; ++i) {
    const std::string field = "telemetry_names[" + std::to_string(i) + "]";
    names.push_back(BoundedName(t.telemetry_names[i], kTelemetryNameMaxBytes, ColumnCharacter, where, field));
    for (int j = 0; j < i; ++j)
      if (names[j] == names.back()) Refuse(where, field, "\"" + names.back() + "\" repeats telemetry_names[" + std::to_string(j) + "]");
  }
  if (version >= 2 && bool(t.save_state) != bool(t.restore_state))
    Refuse(where, t.save_state ? "restore_state" : "save_state",
           std::string("is NULL while ") + (t.save_state ? "save_state" : "restore_state") + " is set (both or neither)");
  return t;
}

void CheckDrum(const hs_winch_drum& d, const std::string& where) {
  const double m = d.reflected_inertia_kg, c = d.reflected_damping_Nspm;
  if (!std::isfinite(m) || !(m > 0.0) || m > kDrumMaxReflectedInertia_kg)
    Refuse(where, "drum.reflected_inertia_kg", "must be finite, > 0 and at most " + Bound(kDrumMaxReflectedInertia_kg) + ", got " + Number(m));
  if (!std::isfinite(c) || !(c >= 0.0) || c > kDrumMaxReflectedDamping_Nspm)
    Refuse(where, "drum.reflected_damping_Nspm",
           "must be finite, >= 0 and at most " + Bound(kDrumMaxReflectedDamping_Nspm) + ", got " + Number(c));
}

std::string PluginLibraryHash(const std::string& path) {
  constexpr std::uintmax_t kMaxBytes = std::uintmax_t{1} << 30;
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::is_regular_file(status)) throw PluginError(path + ": plugin is not a regular file");
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec || size > kMaxBytes) throw PluginError(path + ": plugin file is larger than 1 GiB");
  std::ifstream in(path, std::ios::binary);
  sha256_ctx sha;
  sha256_init(&sha);
  std::vector<char> chunk(1 << 16);
  std::uintmax_t read = 0;
  while (in && read <= kMaxBytes) {
    in.read(chunk.data(), static_cast<std::streamsize>(chunk.size()));
    const std::streamsize n = in.gcount();
    sha256_update(&sha, static_cast<std::size_t>(n), reinterpret_cast<const std::uint8_t*>(chunk.data()));
    read += static_cast<std::uintmax_t>(n);
  }
  if (in.bad() || read > kMaxBytes) throw PluginError(path + ": cannot read the plugin file");
  std::uint8_t digest[SHA256_DIGEST_SIZE];
  sha256_digest(&sha, sizeof digest, digest);
  std::string hex(2 * sizeof digest, '0');
  static const char kHex[] = "0123456789abcdef";
  for (std::size_t i = 0; i < sizeof digest; ++i) {
    hex[2 * i] = kHex[digest[i] >> 4];
    hex[2 * i + 1] = kHex[digest[i] & 15];
  }
  return hex;
}

void WinchPlugin::Adopt(const hs_winch_plugin* table, const std::string& where) {
  table_ = CheckedPluginTable(table, where);
  where_ = where;
  name_ = table_.name;
  for (int i = 0; i < table_.telemetry_count; ++i) telemetry_names_.push_back(table_.telemetry_names[i]);
  telemetry_.assign(telemetry_names_.size(), 0.0);
  // the host owns the state: aligned, zeroed (state_bytes is bounded, so the rounding cannot wrap)
  const std::size_t bytes = (std::max<std::size_t>(table_.state_bytes, 16) + 15) / 16 * 16;
  state_ = std::aligned_alloc(16, bytes);
  if (!state_) throw PluginError(where + ": state_bytes: cannot allocate " + std::to_string(bytes) + " bytes");
  std::memset(state_, 0, bytes);
}

std::unique_ptr<WinchPlugin> WinchPlugin::Load(const std::string& path, const std::string& expected_hash) {
  if (!std::filesystem::exists(path)) throw PluginError(path + ": plugin file not found");
  // hashed before dlopen: a library a checkpoint does not name never runs its constructors
  const std::string hash = PluginLibraryHash(path);
  if (!expected_hash.empty() && hash != expected_hash)
    throw PluginError(path + ": plugin library has hash " + hash + ", the checkpoint was written with hash " + expected_hash +
                      " (another build of the plugin; resume with the library the run was checkpointed with)");
  std::unique_ptr<WinchPlugin> p(new WinchPlugin());
  p->library_hash_ = hash;
  // a path with a slash makes dlopen take exactly that file, never a search path
  const std::string exact = path.find('/') == std::string::npos ? "./" + path : path;
  p->library_ = dlopen(exact.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!p->library_) throw PluginError(path + ": cannot load plugin: " + dlerror());
  dlerror();
  void* symbol = dlsym(p->library_, HEAVESIM_WINCH_ENTRY_POINT);
  if (const char* err = dlerror(); err || !symbol) {
    throw PluginError(path + ": missing entry point " HEAVESIM_WINCH_ENTRY_POINT "(): " +
                      std::string(err ? err : "null symbol"));
  }
  p->Adopt(reinterpret_cast<hs_winch_plugin_entry>(symbol)(), path);
  return p;
}

std::unique_ptr<WinchPlugin> WinchPlugin::FromTable(const hs_winch_plugin* table) {
  std::unique_ptr<WinchPlugin> p(new WinchPlugin());
  p->Adopt(table, "built-in plugin");
  return p;
}

WinchPlugin::~WinchPlugin() {
  if (initialised_ && table_.destroy) table_.destroy(state_);
  std::free(state_);
  if (library_) dlclose(library_);
}

void WinchPlugin::Init(const std::string& config_yaml, std::uint64_t seed, double initial_length_m,
                       double initial_tension_N) {
  InitWith([&](void* state, char* error, std::size_t error_bytes) {
    return table_.init(state, config_yaml.c_str(), seed, initial_length_m, initial_tension_N, error, error_bytes);
  });
}

void WinchPlugin::InitWith(const std::function<int(void*, char*, std::size_t)>& init) {
  char error[512] = {0};
  if (init(state_, error, sizeof error) != 0) {
    error[sizeof error - 1] = '\0';
    throw PluginError(name_ + ": init failed: " + (error[0] ? error : "no message"));
  }
  initialised_ = true;
}

std::optional<hs_winch_drum> WinchPlugin::Drum() const {
  hs_winch_drum d{};
  if (!table_.drum || table_.drum(state_, &d) != 1) return std::nullopt;
  CheckDrum(d, where_);
  return d;
}

bool WinchPlugin::Step(const hs_winch_measurements& in, hs_winch_command& out) {
  out.winch_force_N = 0.0;
  return table_.step(state_, &in, &out) == 0;
}

const std::vector<double>& WinchPlugin::Telemetry() {
  if (table_.telemetry && !telemetry_.empty()) table_.telemetry(state_, telemetry_.data());
  return telemetry_;
}

std::vector<std::uint8_t> WinchPlugin::SaveState() const {
  if (!can_checkpoint()) {
    throw PluginError(name_ + ": this winch plugin cannot be checkpointed (ABI version " +
                      std::to_string(table_.abi_version) + (table_.abi_version < 2 ? "" : ", no save_state/restore_state") +
                      "); run it without --checkpoint");
  }
  const std::size_t need = table_.save_state(state_, nullptr, 0);
  if (need == 0) throw PluginError(name_ + ": save_state failed");
  std::vector<std::uint8_t> bytes(need);
  if (table_.save_state(state_, bytes.data(), bytes.size()) != need) throw PluginError(name_ + ": save_state failed");
  return bytes;
}

void WinchPlugin::RestoreState(const std::vector<std::uint8_t>& bytes) {
  if (!can_checkpoint()) throw PluginError(name_ + ": this winch plugin cannot restore a checkpoint");
  char error[512] = {0};
  if (table_.restore_state(state_, bytes.data(), bytes.size(), error, sizeof error) != 0) {
    error[sizeof error - 1] = '\0';
    throw PluginError(name_ + ": cannot restore its state: " + (error[0] ? error : "no message"));
  }
}

}  // namespace heavesim
