// The strip theory's disk cache: a hit gives the computed database bit for bit, a
// damaged entry is recomputed, a different hull gets its own entry, "off" stores nothing.
#include "hydro/database_cache.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace heavesim {
namespace {

namespace fs = std::filesystem;

StripTheoryOptions Small() {
  StripTheoryOptions o;
  o.sections = 4;
  o.panels_per_section = 8;
  o.omega_rad_s = {0.5, 1.0};
  o.heading_rad = {0.0, 1.0};
  return o;
}

void ExpectIdentical(const HydroDatabase& a, const HydroDatabase& b) {
  ASSERT_EQ(a.omega_rad_s, b.omega_rad_s);
  for (std::size_t i = 0; i < a.omega_rad_s.size(); ++i) {
    EXPECT_TRUE(a.added_mass[i] == b.added_mass[i]);
    EXPECT_TRUE(a.radiation_damping[i] == b.radiation_damping[i]);
    for (std::size_t h = 0; h < a.heading_rad.size(); ++h) {
      EXPECT_TRUE(a.excitation[h][i] == b.excitation[h][i]);
      EXPECT_TRUE(a.froude_krylov[h][i] == b.froude_krylov[h][i]);
    }
  }
  EXPECT_TRUE(a.added_mass_infinite == b.added_mass_infinite);
  EXPECT_TRUE(a.reference_point_m == b.reference_point_m);
}

class HydroCache : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("heavesim-hydro-cache-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    ::setenv("HEAVESIM_CACHE_DIR", dir_.c_str(), 1);
  }
  void TearDown() override {
    ::unsetenv("HEAVESIM_CACHE_DIR");
    fs::remove_all(dir_);
  }
  std::vector<fs::path> Entries() const {
    std::vector<fs::path> out;
    if (fs::exists(dir_))
      for (const auto& e : fs::directory_iterator(dir_)) out.push_back(e.path());
    return out;
  }
  fs::path dir_;
};

TEST_F(HydroCache, AHitIsTheComputedDatabaseBitForBit) {
  const HullModel hull = BuildHullModel(HullParams{}, 1025.0, 9.81);
  const HydroDatabase fresh = StripTheoryDatabase(hull, 1025.0, 9.81, Small());
  const HydroDatabase first = CachedStripTheoryDatabase(hull, 1025.0, 9.81, Small());
  ASSERT_EQ(Entries().size(), 1u);
  const HydroDatabase second = CachedStripTheoryDatabase(hull, 1025.0, 9.81, Small());
  ExpectIdentical(fresh, first);
  ExpectIdentical(fresh, second);
}

TEST_F(HydroCache, ADamagedEntryIsRecomputed) {
  const HullModel hull = BuildHullModel(HullParams{}, 1025.0, 9.81);
  const HydroDatabase fresh = CachedStripTheoryDatabase(hull, 1025.0, 9.81, Small());
  const fs::path entry = Entries().at(0);
  const auto size = fs::file_size(entry);
  fs::resize_file(entry, size / 2);  // truncated
  ExpectIdentical(fresh, CachedStripTheoryDatabase(hull, 1025.0, 9.81, Small()));
  EXPECT_EQ(fs::file_size(entry), size);  // and stored whole again
}

TEST_F(HydroCache, ADifferentHullGetsItsOwnEntry) {
  HullParams deeper;
  deeper.draft_m = 2.5;
  const HullModel a = BuildHullModel(HullParams{}, 1025.0, 9.81);
  const HullModel b = BuildHullModel(deeper, 1025.0, 9.81);
  const HydroDatabase da = CachedStripTheoryDatabase(a, 1025.0, 9.81, Small());
  const HydroDatabase db = CachedStripTheoryDatabase(b, 1025.0, 9.81, Small());
  EXPECT_EQ(Entries().size(), 2u);
  EXPECT_NE(db.added_mass[0](2, 2), da.added_mass[0](2, 2));
}

TEST_F(HydroCache, OffStoresNothing) {
  ::setenv("HEAVESIM_CACHE_DIR", "off", 1);
  EXPECT_EQ(HydroCacheDirectory(), "");
  CachedStripTheoryDatabase(BuildHullModel(HullParams{}, 1025.0, 9.81), 1025.0, 9.81, Small());
  EXPECT_TRUE(Entries().empty());
}

}  // namespace
}  // namespace heavesim
