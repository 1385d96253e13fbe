// A seeded random source whose draws are the same on every standard library:
// std::mt19937_64 is specified bit for bit by the standard, the distributions are not
// (std::uniform_real_distribution differs between libstdc++, libc++ and MSVC), so the
// conversion to double is our own. STYLE.md habit 12: seeded and passed down.
#pragma once

#include <cstdint>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>

namespace heavesim {

class PortableRng {
 public:
  explicit PortableRng(std::uint64_t seed = 0) : engine_(seed) {}
  void Seed(std::uint64_t seed) { engine_.seed(seed); }

  /// Uniform on [0, 1): the top 53 bits of one 64-bit draw, times 2^-53 (exact).
  double Unit() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  /// Uniform on [lo, hi).
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Unit(); }
  /// The engine's state as the standard's own text form (exact, portable), and back.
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

 private:
  std::mt19937_64 engine_;
};

}  // namespace heavesim
