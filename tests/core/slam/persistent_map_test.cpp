#include "core/slam/persistent_map.h"

#include <gtest/gtest.h>

#include <map>
#include <random>
#include <vector>

namespace parkmap {
namespace {

struct Key {
  int v = 0;
  bool operator<(const Key& o) const { return v < o.v; }
};
uint64_t treap_priority(const Key& k) {
  uint64_t z = static_cast<uint64_t>(k.v) * 0x9E3779B97F4A7C15ULL + 0x632BE59BD9B4E019ULL;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  return z ^ (z >> 31);
}

using Map = PersistentMap<Key, int>;

std::map<int, int> contents(const Map& m) {
  std::map<int, int> out;
  int last = -1000000;
  m.for_each([&](const Key& k, int v) {
    EXPECT_LT(last, k.v) << "for_each must visit keys in increasing order";
    last = k.v;
    out[k.v] = v;
  });
  return out;
}

TEST(PersistentMap, MatchesStdMapUnderRandomOperations) {
  std::mt19937 rng(7);
  Map m;
  std::map<int, int> ref;
  for (int step = 0; step < 5000; ++step) {
    const int k = static_cast<int>(rng() % 300);
    if (rng() % 3 == 0) {
      EXPECT_EQ(m.erase({k}), ref.erase(k) == 1);
    } else {
      m.assign({k}, step);
      ref[k] = step;
    }
    ASSERT_EQ(m.size(), ref.size());
  }
  EXPECT_EQ(contents(m), ref);
  for (int k = 0; k < 300; ++k) {
    const int* v = m.find({k});
    auto it = ref.find(k);
    ASSERT_EQ(v != nullptr, it != ref.end()) << k;
    if (v) {
      EXPECT_EQ(*v, it->second);
    }
  }
}

TEST(PersistentMap, OldVersionsAreUnchangedByLaterEdits) {
  Map a;
  for (int k = 0; k < 100; ++k) a.assign({k}, k);
  const Map snapshot = a;
  EXPECT_TRUE(snapshot.same_version(a));
  Map b = a;
  b.assign({5}, 500);
  b.erase({6});
  b.assign({1000}, 1);
  EXPECT_FALSE(b.same_version(a));
  EXPECT_EQ(*a.find({5}), 5);
  ASSERT_NE(a.find({6}), nullptr);
  EXPECT_EQ(a.find({1000}), nullptr);
  EXPECT_EQ(*b.find({5}), 500);
  EXPECT_EQ(b.find({6}), nullptr);
  EXPECT_EQ(b.size(), 100u);
  EXPECT_EQ(contents(snapshot), contents(a));
}

TEST(PersistentMap, RangeVisitsExactlyTheKeysInsideInclusive) {
  Map m;
  for (int k = 0; k < 200; k += 3) m.assign({k}, -k);
  std::vector<int> seen;
  m.for_each_in({10}, {30}, [&](const Key& k, int v) {
    seen.push_back(k.v);
    EXPECT_EQ(v, -k.v);
  });
  EXPECT_EQ(seen, (std::vector<int>{12, 15, 18, 21, 24, 27, 30}));
  seen.clear();
  m.for_each_in({500}, {600}, [&](const Key& k, int) { seen.push_back(k.v); });
  EXPECT_TRUE(seen.empty());
}

TEST(PersistentMap, EditCopiesALogarithmicPathNotTheTree) {
  Map m;
  for (int k = 0; k < 4096; ++k) m.assign({k}, k);
  // Inserting keys in sorted order is the worst case of an unbalanced tree (height n); the
  // treap's random priorities keep it logarithmic: 2 log2(n) = 24 is its expected depth.
  EXPECT_LE(m.height(), 48u);
  Map edited = m;
  edited.assign({2048}, -1);
  edited.erase({17});
  EXPECT_EQ(*m.find({2048}), 2048);
  EXPECT_EQ(*edited.find({2048}), -1);
  // Both versions together hold the original nodes plus two copied paths, not two trees.
  const size_t total = Map::distinct_nodes({&m, &edited});
  EXPECT_GE(total, 4096u + 1u);
  EXPECT_LE(total, 4096u + 2u * m.height());
  // 100 copies (resampled particles) without edits cost nothing.
  std::vector<Map> copies(100, m);
  std::vector<const Map*> ptrs;
  for (const auto& c : copies) ptrs.push_back(&c);
  EXPECT_EQ(Map::distinct_nodes(ptrs), 4096u);
}

}  // namespace
}  // namespace parkmap
