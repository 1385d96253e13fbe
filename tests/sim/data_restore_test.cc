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

}  // namespace
}  // namespace heavesim
