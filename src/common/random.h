// HeaveSim's one source of random numbers: portable generators and named streams.
//
// Portability: the same seed gives the same bits on every compiler and standard library.
// std::mt19937_64 and splitmix64 are specified bit for bit; std::uniform_real_distribution
// and std::normal_distribution are not (libstdc++, libc++ and MSVC draw differently), so the
// conversions below are our own:
//   uniform on [0, 1): the top 53 bits of one 64-bit draw times 2^-53 (exact);
//   standard normal:   Box-Muller, cosine branch only, z = sqrt(-2 ln u1) cos(2 pi u2), with
//                      u1 on (0, 1] (finite log) and u2 on [0, 1), two draws per value.
// The remaining assumption is that std::log and std::cos round alike (true of glibc's
// correctly rounded versions; another libm may differ in the last bit).
//
// Named streams: a consumer never seeds a generator with the bare scenario seed. It asks for
// RandomStream(seed, name, generator); the stream's key is seed ^ StreamTag(name), so two
// consumers of one scenario draw independently. The names in use are listed in kStreamTags
// (and in docs/design.md, "Seeded random streams"); their tags are fixed constants, kept
// from the generators this module replaced so that existing scenarios give the same numbers.
// Any other name's tag is the FNV-1a 64 hash of the name.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <istream>
#include <ostream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>

namespace heavesim {

/// FNV-1a, 64 bit (offset basis 14695981039346656037, prime 1099511628211): the hash h of
/// bytes already hashed, carried on over n more (start from kFnv1a64Basis). The names of the
/// random streams and the integrity of saved files (checkpoints, pre-run caches, a plugin
/// library's bytes) use it; it detects damage, it is no defence against a forged file.
constexpr std::uint64_t kFnv1a64Basis = 0xcbf29ce484222325ULL;
constexpr std::uint64_t Fnv1a64Update(std::uint64_t h, const unsigned char* bytes, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    h ^= bytes[i];
    h *= 0x100000001b3ULL;
  }
  return h;
}
inline std::uint64_t Fnv1a64(const void* bytes, std::size_t n) {
  return Fnv1a64Update(kFnv1a64Basis, static_cast<const unsigned char*>(bytes), n);
}
constexpr std::uint64_t Fnv1a64(std::string_view text) {
  std::uint64_t h = kFnv1a64Basis;
  for (const char c : text) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ULL;
  }
  return h;
}

/// Stream names used by HeaveSim's blocks.
namespace streams {
inline constexpr std::string_view kSeaSpectrum = "sea.spectrum";   // frequency jitter, then phases
inline constexpr std::string_view kSensorsHeave = "sensors.heave"; // measured heave reference
inline constexpr std::string_view kSensorsAlpha = "sensors.alpha"; // swing angle alpha
inline constexpr std::string_view kSensorsBeta = "sensors.beta";   // swing angle beta
inline constexpr std::string_view kSensorsMruAccelerometer = "sensors.mru.accelerometer";
inline constexpr std::string_view kSensorsMruGyro = "sensors.mru.gyro";  // roll, then pitch
inline constexpr std::string_view kControlPso = "control.pso";     // the swarm's r1, r2 (splitmix64)
}  // namespace streams

struct StreamTagEntry {
  std::string_view name;
  std::uint64_t tag;
};

/// The fixed tags of the streams in use (their values predate this module: the sea's tag,
/// the sensors' "MRU" + channel number, and 0 for the swarm, which always drew from the
/// seed itself).
inline constexpr StreamTagEntry kStreamTags[] = {
    {streams::kSeaSpectrum, 0x5EA0'5EA0'5EA0'5EA0ULL},
    {streams::kSensorsHeave, 0x4d52550001ULL},
    {streams::kSensorsAlpha, 0x4d52550002ULL},
    {streams::kSensorsBeta, 0x4d52550003ULL},
    {streams::kControlPso, 0x0ULL},
};

/// The tag of a stream name: its fixed tag if listed above, else FNV-1a 64 of the name.
constexpr std::uint64_t StreamTag(std::string_view name) {
  for (const StreamTagEntry& e : kStreamTags)
    if (e.name == name) return e.tag;
  return Fnv1a64(name);
}

/// The key (generator seed) of the stream `name` of a scenario seed.
constexpr std::uint64_t StreamKey(std::uint64_t scenario_seed, std::string_view name) {
  return scenario_seed ^ StreamTag(name);
}

/// Advances a splitmix64 state (Steele, Lea, Flood 2014) and returns the next output. One
/// 64-bit word of state, period 2^64, any seed (0 included) is fine.
constexpr std::uint64_t SplitMix64Next(std::uint64_t* state) {
  std::uint64_t z = (*state += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

/// Uniform on [0, 1) from the top 53 bits of a draw.
constexpr double UnitFromBits(std::uint64_t bits) { return static_cast<double>(bits >> 11) * 0x1.0p-53; }

/// Uniform on (0, 1] from the top 53 bits of a draw.
constexpr double UnitOpenLowFromBits(std::uint64_t bits) {
  return static_cast<double>((bits >> 11) + 1) * 0x1.0p-53;
}

/// Box-Muller, cosine branch, from two draws (the first gives u1 on (0, 1]).
inline double GaussianFromBits(std::uint64_t bits1, std::uint64_t bits2) {
  const double u1 = UnitOpenLowFromBits(bits1);
  const double u2 = UnitFromBits(bits2);
  constexpr double kTwoPi = 6.283185307179586476925286766559;
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(kTwoPi * u2);
}

/// One standard normal value from a splitmix64 state (two draws).
inline double StandardGaussian(std::uint64_t* state) {
  const std::uint64_t b1 = SplitMix64Next(state);
  const std::uint64_t b2 = SplitMix64Next(state);
  return GaussianFromBits(b1, b2);
}

/// splitmix64 as a generator object: the whole state is one word, so a copied or reseeded
/// stream needs nothing else.
class SplitMix64 {
 public:
  explicit constexpr SplitMix64(std::uint64_t key = 0) : state_(key) {}
  constexpr void seed(std::uint64_t key) { state_ = key; }
  constexpr std::uint64_t operator()() { return SplitMix64Next(&state_); }
  // the engine's state as text, like the standard engines' operator<< / >>
  friend std::ostream& operator<<(std::ostream& out, const SplitMix64& g) { return out << g.state_; }
  friend std::istream& operator>>(std::istream& in, SplitMix64& g) { return in >> g.state_; }

 private:
  std::uint64_t state_;
};

/// A random stream: a bit generator (std::mt19937_64 or SplitMix64) and the portable
/// conversions. Construct it from a scenario seed and a stream name, or from a raw key
/// (FromKey, for tests and tools that want a given generator seed).
template <class Engine>
class BasicRandomStream {
 public:
  BasicRandomStream() : engine_(0) {}
  BasicRandomStream(std::uint64_t scenario_seed, std::string_view name)
      : engine_(StreamKey(scenario_seed, name)) {}
  static BasicRandomStream FromKey(std::uint64_t key) {
    BasicRandomStream s;
    s.engine_.seed(key);
    return s;
  }
  /// Restarts the stream `name` of `scenario_seed`.
  void Reseed(std::uint64_t scenario_seed, std::string_view name) { engine_.seed(StreamKey(scenario_seed, name)); }

  /// The stream's position as the engine's own text form (exact, portable), and back:
  /// a checkpoint carries it.
  std::string StateText() const {
    std::ostringstream out;
    out << engine_;
    return out.str();
  }
  void SetStateText(const std::string& text) {
    std::istringstream in(text);
    in >> engine_;
    if (!in) throw std::runtime_error("random stream: bad saved state");
  }

  /// The next 64 raw bits.
  std::uint64_t Bits() { return engine_(); }
  /// Uniform on [0, 1), exact multiples of 2^-53.
  double Unit() { return UnitFromBits(engine_()); }
  /// Uniform on [lo, hi).
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Unit(); }
  /// Standard normal (two draws).
  double Gaussian() {
    const std::uint64_t b1 = engine_();
    const std::uint64_t b2 = engine_();
    return GaussianFromBits(b1, b2);
  }

 private:
  Engine engine_;
};

/// The mt19937_64 stream (2.5 kB of state): the sea's draws.
using RandomStream = BasicRandomStream<std::mt19937_64>;
/// The splitmix64 stream (8 bytes of state): the sensor channels' noise and the swarm's draws.
using SplitMixStream = BasicRandomStream<SplitMix64>;

}  // namespace heavesim
