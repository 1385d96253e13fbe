// Restoring a Data from bytes (sim/data.h RestoreData, which checkpoints and Python's
// Data.restore use) takes only bytes that fit: every index, count, size and flag it
// restores is checked, and so is the Model the bytes came from. Oracle: StateError for
// each refused buffer, and the saved state restored exactly afterwards.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <typeinfo>
#include <string>
#include <vector>

#include "common/random.h"
#include "common/state_archive.h"
#include "drive/drive.h"
#include "scenario/scenario_loader.h"
#include "sim/data.h"
#include "sim/model.h"
#include "sim/step.h"

namespace heavesim {
namespace {

Scenario Load(const std::string& file, const std::vector<std::string>& sets) {
  ScenarioLoad load = LoadScenario(std::string(HEAVESIM_SOURCE_DIR) + "/scenarios/" + file, sets);
  if (!load.ok()) throw std::runtime_error(load.errors.front().Format());
  return *load.scenario;
}

// a driven run with most of the state there is: noisy sensors, the combined predictor
// (both parts and its ring of previews), the MPC's plan, the built-in drive
struct Saved {
  std::shared_ptr<const Model> model;
  std::vector<std::uint8_t> bytes;
};

Saved SavedAfter(const std::string& file, const std::vector<std::string>& sets, long steps) {
  Saved s;
  s.model = CompileModel(Load(file, sets), {});
  Data data(*s.model);
  EXPECT_FALSE(heavesim::Run(*s.model, data, nullptr, steps).faulted);
  s.bytes = SaveData(*s.model, data);
  return s;
}

const std::vector<std::string> kCase4 = {"duration_s=3", "control.controller=mpc", "predict.mode=combined"};

long FuzzBlobs() {
  const char* n = std::getenv("HEAVESIM_RESTORE_FUZZ_BLOBS");  // fewer under a sanitizer
  return n ? std::max(1L, std::atol(n)) : 10000;
}

TEST(DataRestoreTest, MutatedBlobsRestoreOrThrowStateErrorNeverCrash) {
  const Saved saved = SavedAfter("paper/case4.yaml", kCase4, 1500);
  const std::vector<std::uint8_t>& good = saved.bytes;
  ASSERT_GT(good.size(), 1000u);
  Data data(*saved.model);
  SplitMixStream rng = SplitMixStream::FromKey(20261224);
  long restored = 0, refused = 0;
  const long blobs = FuzzBlobs();
  for (long i = 0; i < blobs; ++i) {
    std::vector<std::uint8_t> b = good;
    const auto at = [&] { return static_cast<std::size_t>(rng.Bits() % b.size()); };
    switch (i % 4) {
      case 0:  // bit flips
        for (int k = 1 + static_cast<int>(rng.Bits() % 8); k > 0; --k) b[at()] ^= static_cast<std::uint8_t>(1u << (rng.Bits() % 8));
        break;
      case 1:  // truncation
        b.resize(at());
        break;
      case 2:  // random bytes over a stretch
        for (std::size_t p = at(), n = 1 + rng.Bits() % 16; n > 0 && p < b.size(); --n, ++p) b[p] = static_cast<std::uint8_t>(rng.Bits());
        break;
      default: {  // a value a count or an index must not take, at an aligned place
        const std::int64_t values[] = {-1, 0, 1, INT64_MAX, INT64_MIN, 0x7fffffff, -2147483648LL, 1LL << 40};
        const std::int64_t v = values[rng.Bits() % 8];
        const std::size_t p = at() & ~std::size_t{3};
        std::memcpy(b.data() + p, &v, std::min<std::size_t>(rng.Bits() % 2 ? 4 : 8, b.size() - p));
      }
    }
    try {
      RestoreData(*saved.model, data, b);
      ++restored;
      // what restored must also step (a fault is an outcome; a crash is not)
      try {
        heavesim::Run(*saved.model, data, nullptr, data.step() + 3);
      } catch (const std::exception&) {
      }
    } catch (const StateError&) {
      ++refused;
    } catch (const std::exception& e) {
      ADD_FAILURE() << "blob " << i << ": " << typeid(e).name() << ": " << e.what();
    }
    // whatever the blob left behind, the good bytes restore and give the saved state back
    try {
      RestoreData(*saved.model, data, good);
      if (SaveData(*saved.model, data) != good) ADD_FAILURE() << "blob " << i << ": the good bytes restored another state";
    } catch (const std::exception& e) {
      ADD_FAILURE() << "blob " << i << ": then the good bytes were refused: " << e.what();
      data = Data(*saved.model);
    }
  }
  EXPECT_EQ(restored + refused, blobs);
  EXPECT_GT(refused, blobs / 4);
  // a refused buffer left no size changed: the saved state still restores exactly
  RestoreData(*saved.model, data, good);
  EXPECT_EQ(SaveData(*saved.model, data), good);
  std::printf("%ld blobs: %ld restored, %ld refused with StateError\n", blobs, restored, refused);
}

TEST(DataRestoreTest, ADriveScheduleIndexOfMinusOneIsRefused) {
  // the crash: DriveState.next_change = -1 restored unchecked, then stepped
  const Saved saved = SavedAfter("paper/case4.yaml", kCase4, 200);
  Data data(*saved.model);
  // the plugin's own bytes start with the DriveState (src/plugin/builtin/builtin_winch.cc Save)
  RestoreData(*saved.model, data, saved.bytes);
  const std::vector<std::uint8_t> plugin = data.winch->plugin().SaveState();
  const auto found = std::search(saved.bytes.begin(), saved.bytes.end(), plugin.begin(), plugin.end());
  ASSERT_NE(found, saved.bytes.end());
  std::vector<std::uint8_t> bad = saved.bytes;
  const int minus_one = -1;
  std::memcpy(bad.data() + (found - saved.bytes.begin()) + offsetof(DriveState, next_change), &minus_one, sizeof minus_one);
  try {
    RestoreData(*saved.model, data, bad);
    ADD_FAILURE() << "next_change = -1 restored";
  } catch (const StateError& e) {
    EXPECT_NE(std::string(e.what()).find("next_change is -1"), std::string::npos) << e.what();
  }
}

TEST(DataRestoreTest, BytesOfAnotherModelAreRefused) {
  const Saved case4 = SavedAfter("paper/case4.yaml", kCase4, 100);
  // another sea heading only: every block's sizes agree, the Model does not
  const Saved other = SavedAfter("paper/case4.yaml", {"duration_s=3", "control.controller=mpc", "predict.mode=combined",
                                                      "sea.heading_deg=50"}, 100);
  Data data(*case4.model);
  try {
    RestoreData(*case4.model, data, other.bytes);
    ADD_FAILURE() << "another Model's bytes restored";
  } catch (const StateError& e) {
    EXPECT_NE(std::string(e.what()).find("another Model"), std::string::npos) << e.what();
  }
  // a longer run of the same scenario is the same Model's (a checkpoint resumed further)
  const Saved longer = SavedAfter("paper/case4.yaml", {"duration_s=5", "control.controller=mpc", "predict.mode=combined"}, 100);
  EXPECT_NO_THROW(RestoreData(*case4.model, data, longer.bytes));
}

// where `value`'s bytes are in `bytes`: the only place, or the first
template <typename T>
std::size_t OffsetOf(const std::vector<std::uint8_t>& bytes, const T& value, bool unique = true) {
  std::uint8_t raw[sizeof(T)];
  std::memcpy(raw, &value, sizeof(T));
  const auto found = std::search(bytes.begin(), bytes.end(), raw, raw + sizeof(T));
  EXPECT_NE(found, bytes.end());
  if (unique) EXPECT_EQ(std::search(found + 1, bytes.end(), raw, raw + sizeof(T)), bytes.end()) << "not unique";
  return static_cast<std::size_t>(found - bytes.begin());
}

template <typename T>
std::vector<std::uint8_t> With(std::vector<std::uint8_t> bytes, std::size_t at, const T& value) {
  std::memcpy(bytes.data() + at, &value, sizeof(T));
  return bytes;
}

// a crafted buffer is refused with a message that has `expected` in it, and the Data then
// takes the good bytes back exactly
void ExpectRefused(const Saved& saved, Data& data, const std::vector<std::uint8_t>& bad, const std::string& expected) {
  try {
    RestoreData(*saved.model, data, bad);
    ADD_FAILURE() << "restored; expected a StateError with \"" << expected << "\"";
  } catch (const StateError& e) {
    EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
  }
  RestoreData(*saved.model, data, saved.bytes);
  EXPECT_EQ(SaveData(*saved.model, data), saved.bytes);
}

TEST(DataRestoreTest, TheEnginesTimeAndStepsMustBeFiniteAndAgree) {
  // the hang: random bytes over the engine's time, step count and hull
  // acceleration restored, and the next step never ended inside Bullet's solve
  const Saved saved = SavedAfter("paper/case4.yaml", kCase4, 700);
  Data data(*saved.model);
  RestoreData(*saved.model, data, saved.bytes);
  const EngineState& e = data.engine->state();
  struct TimeAndSteps {
    double time_s;
    long steps;
  } const pair{e.time_s, e.steps};
  static_assert(sizeof pair == 16);
  const std::size_t at = OffsetOf(saved.bytes, pair);
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  for (const double t : {nan, inf, -inf, -0.7, 1e300, e.time_s + 0.01})
    ExpectRefused(saved, data, With(saved.bytes, at, t), t == e.time_s + 0.01 ? "is not 700 steps" : "the engine's time");
  ExpectRefused(saved, data, With(saved.bytes, at + 8, long{701}), "is not 701 steps");
  // the hull's acceleration follows them
  ExpectRefused(saved, data, With(saved.bytes, at + 16, nan), "the hull's acceleration");
  ExpectRefused(saved, data, With(saved.bytes, at + 24, 1e300), "the hull's acceleration");
}

TEST(DataRestoreTest, TheEnginesBodiesMustBeFiniteWithUnitQuaternions) {
  const Saved saved = SavedAfter("paper/case4.yaml", kCase4, 300);
  Data data(*saved.model);
  // the engine's block starts with its tag, then the hull's position, orientation (x y z w), velocities
  const std::uint32_t tag = 0x454e4732;
  const std::size_t at = OffsetOf(saved.bytes, tag) + sizeof tag;
  const auto value = [&](int i) {
    double v;
    std::memcpy(&v, saved.bytes.data() + at + 8 * i, 8);
    return v;
  };
  ExpectRefused(saved, data, With(saved.bytes, at, std::numeric_limits<double>::quiet_NaN()), "the hull's position");
  ExpectRefused(saved, data, With(saved.bytes, at + 16, 1e300), "the hull's position");
  ExpectRefused(saved, data, With(saved.bytes, at + 8 * 6, value(6) * 1.01), "the hull's orientation has norm");
  ExpectRefused(saved, data, With(saved.bytes, at + 8 * 9, std::numeric_limits<double>::infinity()), "the hull's velocity");
  // the spherical joint's quaternion: the four doubles after the base's thirteen
  ExpectRefused(saved, data, With(saved.bytes, at + 8 * 13, value(13) + 0.5), "the rope's direction has norm");
}

TEST(DataRestoreTest, ThePayoutMustStayWithinTheRopesLimits) {
  const Saved saved = SavedAfter("paper/case4.yaml", kCase4, 300);
  Data data(*saved.model);
  RestoreData(*saved.model, data, saved.bytes);
  // the engine holds the same length and rate: the start height after them is the Data's
  struct PayoutThenStart {
    PayoutState payout;
    double load_z0_m;
  } const saved_values{data.payout.state(), data.load_z0_m};
  static_assert(sizeof saved_values == 24);
  const std::size_t at = OffsetOf(saved.bytes, saved_values);
  const RopeParams& rope = saved.model->scenario.rope;
  ExpectRefused(saved, data, With(saved.bytes, at, rope.max_length_m + 1.0), "outside the rope's");
  ExpectRefused(saved, data, With(saved.bytes, at, std::numeric_limits<double>::quiet_NaN()), "outside the rope's");
  ExpectRefused(saved, data, With(saved.bytes, at + 8, std::abs(rope.speed_mps) + 1.0), "beyond rope.speed_mps");
}

TEST(DataRestoreTest, AStatisticsSamplesMustBeFinite) {
  // summary.json's figures come from the run's statistics, restored as their bytes
  const Saved saved = SavedAfter("paper/case4.yaml", kCase4, 300);
  Data data(*saved.model);
  RestoreData(*saved.model, data, saved.bytes);
  const RunningStats& heave = data.stats.load_heave_m;
  ASSERT_GT(heave.count(), 0);
  struct CountAndMean {
    long n;
    double mean;
  } const values{heave.count(), heave.mean()};
  // the lift's statistics may hold the same samples: either copy is checked
  const std::size_t at = OffsetOf(saved.bytes, values, false);
  ExpectRefused(saved, data, With(saved.bytes, at + 8, std::numeric_limits<double>::quiet_NaN()), "samples is not finite");
  ExpectRefused(saved, data, With(saved.bytes, at + 16, -1.0), "samples is not finite");  // m2 < 0: no deviation
  ExpectRefused(saved, data, With(saved.bytes, at + 24, heave.max() + 1.0), "samples is not finite");  // min > max
}

TEST(DataRestoreTest, ARefusedRestoreLeavesTheDataRestorable) {
  // each refusal of the engine's checks comes before any value is applied; the
  // restore of the good bytes afterwards must give the saved state exactly, whatever
  // part of the bad buffer a block took in before the refusal
  const Saved saved = SavedAfter("paper/case4.yaml", kCase4, 500);
  Data data(*saved.model);
  std::vector<std::uint8_t> late = saved.bytes;
  late.resize(late.size() - 5);  // everything read, the end tag cut
  ExpectRefused(saved, data, late, "ends early");
  std::vector<std::uint8_t> longer = saved.bytes;
  longer.push_back(0);
  ExpectRefused(saved, data, longer, "too many");
}

}  // namespace
}  // namespace heavesim
