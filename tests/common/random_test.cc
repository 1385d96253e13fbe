// common/random.h: the hash, the stream keys and the portable conversions.
#include "common/random.h"

#include <gtest/gtest.h>

#include <random>
#include <set>

namespace heavesim {
namespace {

TEST(Fnv1a64, MatchesTheReferenceVectors) {
  // oracle: the FNV-1a 64 test vectors of the reference implementation (Noll)
  EXPECT_EQ(Fnv1a64(""), 0xcbf29ce484222325ULL);
  EXPECT_EQ(Fnv1a64("a"), 0xaf63dc4c8601ec8cULL);
  EXPECT_EQ(Fnv1a64("foobar"), 0x85944171f73967e8ULL);
  static_assert(Fnv1a64("a") == 0xaf63dc4c8601ec8cULL, "usable at compile time");
}

TEST(StreamKey, TheStreamsInUseKeepTheirTags) {
  // oracle: the keys the sea, sensors and swarm generators used before this module
  EXPECT_EQ(StreamKey(42, streams::kSeaSpectrum), 42ULL ^ 0x5EA05EA05EA05EA0ULL);
  EXPECT_EQ(StreamKey(7, streams::kSensorsHeave), 7ULL ^ 0x4d52550001ULL);
  EXPECT_EQ(StreamKey(7, streams::kSensorsAlpha), 7ULL ^ 0x4d52550002ULL);
  EXPECT_EQ(StreamKey(7, streams::kSensorsBeta), 7ULL ^ 0x4d52550003ULL);
  EXPECT_EQ(StreamKey(9, streams::kControlPso), 9ULL);
}

TEST(StreamKey, OtherNamesHashTheirName) {
  EXPECT_EQ(StreamTag("predict.test"), Fnv1a64("predict.test"));
  EXPECT_EQ(StreamKey(5, "predict.test"), 5ULL ^ Fnv1a64("predict.test"));
  EXPECT_NE(StreamKey(5, "sensors.extra1"), StreamKey(5, "sensors.extra2"));
}

TEST(StreamKey, TagsAreDistinct) {
  std::set<std::uint64_t> tags;
  for (const StreamTagEntry& e : kStreamTags) tags.insert(e.tag);
  EXPECT_EQ(tags.size(), std::size(kStreamTags));
}

TEST(RandomStream, IsMt19937_64OnTheKeyWithExactConversion) {
  // oracle: std::mt19937_64 is specified by the standard; the conversion is the top 53 bits
  RandomStream s(3, "any.name");
  std::mt19937_64 raw(3 ^ Fnv1a64("any.name"));
  for (int i = 0; i < 1000; ++i) {
    const double u = s.Unit();
    EXPECT_EQ(u, static_cast<double>(raw() >> 11) / 9007199254740992.0);
    EXPECT_GE(u, 0.0);
    EXPECT_LT(u, 1.0);
  }
  RandomStream k = RandomStream::FromKey(5489);
  std::mt19937_64 reference;  // default seed 5489
  EXPECT_EQ(k.Bits(), reference());
}

TEST(RandomStream, ReseedRestartsTheStream) {
  RandomStream s(11, streams::kControlPso);
  const double a = s.Unit();
  s.Unit();
  s.Reseed(11, streams::kControlPso);
  EXPECT_EQ(s.Unit(), a);
}

TEST(SplitMixStream, GaussianIsTheSplitMix64BoxMuller) {
  // oracle: the free functions, which tests/sensors checks against an independent version
  SplitMixStream s = SplitMixStream::FromKey(0);
  std::uint64_t state = 0;
  for (int i = 0; i < 100; ++i) EXPECT_EQ(s.Gaussian(), StandardGaussian(&state));
  SplitMixStream t = SplitMixStream::FromKey(0);
  EXPECT_EQ(t.Bits(), 0xe220a8397b1dcdafULL);
}

TEST(RandomStream, StreamsOfOneSeedDiffer) {
  RandomStream a(1, "x.one"), b(1, "x.two");
  int same = 0;
  for (int i = 0; i < 100; ++i) same += a.Bits() == b.Bits();
  EXPECT_EQ(same, 0);
}

}  // namespace
}  // namespace heavesim
