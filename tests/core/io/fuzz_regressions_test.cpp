// Replays every input the fuzzers ever broke a parser with (tests/fuzz/regressions/<target>/),
// and the seed corpus (tests/fuzz/corpus/<target>/), through the very fuzz targets
// (tests/fuzz/fuzz_targets.h), in the normal test suite: each must end in a documented way
// (records skipped and reported, or InputError / IoError) with every invariant holding.
// Under scripts/test-sanitizers the same replay runs with ASan + UBSan.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "tests/fuzz/fuzz_targets.h"
#include "tests/test_paths.h"

namespace parkmap {
namespace {

namespace fs = std::filesystem;

std::vector<uint8_t> read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Runs `target` on every file in `folder` (none: nothing to do); returns the count.
int replay(const fuzz::Target& target, const fs::path& folder) {
  int n = 0;
  if (!fs::is_directory(folder)) return 0;
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(folder))
    if (e.is_regular_file()) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  for (const auto& f : files) {
    const std::vector<uint8_t> bytes = read_bytes(f);
    try {
      target.run(fuzz::Bytes(bytes.data(), bytes.size()));
    } catch (const fuzz::CheckFailure& e) {
      ADD_FAILURE() << f << ": invariant broken: " << e.what();
    } catch (const std::exception& e) {
      ADD_FAILURE() << f << ": undocumented exception: " << e.what();
    }
    ++n;
  }
  return n;
}

class FuzzRegressions : public ::testing::TestWithParam<fuzz::Target> {};

TEST_P(FuzzRegressions, SeedsAndFoundInputsEndInTheDocumentedWay) {
  const fs::path root = fs::path(test::source_dir()) / "tests" / "fuzz";
  const int seeds = replay(GetParam(), root / "corpus" / GetParam().name);
  replay(GetParam(), root / "regressions" / GetParam().name);
  EXPECT_GT(seeds, 0) << "no seed corpus for " << GetParam().name;
}

INSTANTIATE_TEST_SUITE_P(AllTargets, FuzzRegressions, ::testing::ValuesIn(fuzz::targets()),
                         [](const auto& info) { return std::string(info.param.name); });

// The invariant checks themselves catch what they claim to: a reader result that breaks a
// contract fails the replay.
TEST(FuzzHarness, ChecksFailOnABrokenContract) {
  EXPECT_THROW(fuzz::check(false, "x"), fuzz::CheckFailure);
  LaserScan scan;
  scan.ranges_m = {1.0f, 2.0f};
  scan.valid = {1};
  EXPECT_THROW(fuzz::check_scan(scan), fuzz::CheckFailure);
  scan.valid = {1, 1};
  scan.max_range_m = 1.5;
  EXPECT_THROW(fuzz::check_scan(scan), fuzz::CheckFailure) << "a valid beam beyond max range";
  scan.mark_valid_by_range();
  EXPECT_NO_THROW(fuzz::check_scan(scan));
  ReadStats stats;
  stats.skip(Diagnostic{"f.log", 0, -1, "no place"});
  EXPECT_THROW(fuzz::check_stats(stats), fuzz::CheckFailure);
}

TEST(FuzzHarness, ChunkedMemorySourceHandsOutAtMostChunkBytes) {
  fuzz::ChunkedMemorySource src("abcdefg", 3);
  char buf[16];
  EXPECT_EQ(src.read(buf, sizeof buf), 3u);
  EXPECT_EQ(std::string(buf, 3), "abc");
  EXPECT_EQ(src.read(buf, 2), 2u);
  EXPECT_EQ(src.read(buf, sizeof buf), 2u);
  EXPECT_EQ(std::string(buf, 2), "fg");
  EXPECT_EQ(src.read(buf, sizeof buf), 0u);
  EXPECT_EQ(src.offset(), 7);
}

}  // namespace
}  // namespace parkmap
