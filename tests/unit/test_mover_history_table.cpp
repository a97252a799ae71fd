// MoverHistoryTable (issue 10, the house): lookups, in-pass additions, merge order, prune and bulk merges
// behave as the std::map they replaced.
#include <gtest/gtest.h>

#include <map>
#include <random>
#include <vector>

#include "physics/mover_history_table.h"

using namespace sid;

namespace {

TrackedHistory th(double x, std::uint32_t pass) {
  TrackedHistory t;
  t.h.xi = Vec3(x, 0, 0);
  t.last_pass = pass;
  return t;
}

std::vector<PairKey> keys_of(const MoverHistoryTable& t) {
  std::vector<PairKey> k;
  for (const auto& [key, h] : t) k.push_back(key);
  return k;
}

TEST(MoverHistoryTable, PendingEntriesAreFoundAndMergedInKeyOrder) {
  MoverHistoryTable t;
  t.add({5, 9}, th(1, 1));
  t.add({1, 7}, th(2, 1));
  ASSERT_NE(t.find({5, 9}), nullptr);  // found before the merge (a second image in the same pass)
  EXPECT_EQ(t.find({1, 7})->h.xi[0], 2);
  EXPECT_EQ(t.find({2, 3}), nullptr);
  t.merge_pending();
  t.add({3, 4}, th(3, 2));
  t.find({5, 9})->last_pass = 2;  // updated in place
  t.merge_pending();
  EXPECT_EQ(keys_of(t), (std::vector<PairKey>{{1, 7}, {3, 4}, {5, 9}}));
  EXPECT_EQ(t.find({5, 9})->last_pass, 2u);
  EXPECT_EQ(t.size(), 3u);
}

TEST(MoverHistoryTable, OpenGroupLimitsThePendingScan) {
  MoverHistoryTable t;
  t.add({1, 2}, th(1, 1));
  t.open_group();
  EXPECT_EQ(t.find({1, 2}), nullptr);  // another mover's new contact: not this group's key
  t.add({2, 5}, th(2, 1));
  EXPECT_NE(t.find({2, 5}), nullptr);
  t.merge_pending();
  EXPECT_NE(t.find({1, 2}), nullptr);
}

TEST(MoverHistoryTable, PruneKeepsOrder) {
  MoverHistoryTable t;
  for (std::int64_t k = 10; k > 0; --k) t.add({k, 100 + k}, th(static_cast<double>(k), k % 2 ? 7u : 6u));
  t.merge_pending();
  t.erase_if([](const MoverHistoryTable::Entry& e) { return e.second.last_pass != 7; });
  EXPECT_EQ(keys_of(t), (std::vector<PairKey>{{1, 101}, {3, 103}, {5, 105}, {7, 107}, {9, 109}}));
}

TEST(MoverHistoryTable, BulkMergesFollowMapSemantics) {
  MoverHistoryTable t;
  t.add({1, 2}, th(1, 0));
  t.add({3, 4}, th(2, 0));
  t.merge_pending();
  t.insert_or_assign({{{3, 4}, th(5, 0)}, {{0, 1}, th(6, 0)}, {{0, 1}, th(7, 0)}});
  EXPECT_EQ(keys_of(t), (std::vector<PairKey>{{0, 1}, {1, 2}, {3, 4}}));
  EXPECT_EQ(t.find({3, 4})->h.xi[0], 5);  // arrival replaces
  EXPECT_EQ(t.find({0, 1})->h.xi[0], 7);  // the later of equal arrivals
  t.emplace({{{1, 2}, th(8, 0)}, {{9, 9}, th(9, 0)}, {{9, 9}, th(10, 0)}});
  EXPECT_EQ(t.find({1, 2})->h.xi[0], 1);  // held entry kept
  EXPECT_EQ(t.find({9, 9})->h.xi[0], 9);  // the first of equal incoming
}

// Random passes against the std::map the table replaced: same contents and order after every pass.
TEST(MoverHistoryTable, RandomPassesMatchStdMap) {
  std::mt19937 rng(12345);
  std::uniform_int_distribution<int> id(0, 40);
  MoverHistoryTable t;
  std::map<PairKey, TrackedHistory> ref;
  for (std::uint32_t pass = 1; pass <= 200; ++pass) {
    for (int mover = 0; mover < 4; ++mover) {
      t.open_group();
      for (int image = 0; image < 2; ++image)  // a mover id visited twice, as two periodic images do
        for (int v = 0; v < 10; ++v) {
          const std::int64_t g = 100 + id(rng);
          const PairKey key{mover, g};
          TrackedHistory* h = t.find(key);
          const auto it = ref.find(key);
          ASSERT_EQ(h != nullptr, it != ref.end());
          if (h) {
            ASSERT_EQ(h->h.xi[0], it->second.h.xi[0]);
            ASSERT_EQ(h->last_pass, it->second.last_pass);
          }
          if (rng() % 3 == 0) continue;  // not touching
          const TrackedHistory w = th(static_cast<double>(rng() % 1000), pass);
          ref[key] = w;
          if (h)
            *h = w;
          else
            t.add(key, w);
        }
    }
    t.merge_pending();
    if (pass % 7 == 0) {
      t.erase_if([&](const MoverHistoryTable::Entry& e) { return e.second.last_pass != pass; });
      std::erase_if(ref, [&](const auto& e) { return e.second.last_pass != pass; });
    }
    ASSERT_EQ(t.size(), ref.size());
    auto r = ref.begin();
    for (const auto& [key, h] : t) {
      ASSERT_EQ(key, r->first);
      ASSERT_EQ(h.h.xi[0], r->second.h.xi[0]);
      ++r;
    }
  }
}

}  // namespace
