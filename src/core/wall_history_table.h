#pragma once
// Wall-contact histories held only for the grains that touch a wall. One entry per wall for every owned
// grain was 144 B per grain in the channel, whose end walls and floor touch a few percent of the grains.
// A grain's histories are a block of n_walls entries, made when it first touches a wall; a grain without
// a block reads zeros, exactly what the dense table held for it.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include "core/contact_history.h"

namespace sid {

class WallHistoryTable {
 public:
  // n grains, none with a history.
  void reset(int n_walls, std::size_t n);
  int n_walls() const { return n_walls_; }
  std::size_t size() const { return block_.size(); }
  void append(std::size_t n) { block_.resize(block_.size() + n, kNone); }
  void reserve(std::size_t n) { block_.reserve(n); }

  // Grain i's history with wall k: zero when the grain holds none.
  const ContactHistory& get(std::size_t i, int k) const {
    const std::int32_t b = block_[i];
    return b == kNone ? kZero : entries_[static_cast<std::size_t>(b) * n_walls_ + k];
  }
  // The same to update: the grain gets its block (every wall zero) at its first touch.
  ContactHistory& at(std::size_t i, int k) {
    if (block_[i] == kNone) {
      block_[i] = static_cast<std::int32_t>(entries_.size() / n_walls_);
      entries_.resize(entries_.size() + n_walls_);
    }
    return entries_[static_cast<std::size_t>(block_[i]) * n_walls_ + k];
  }
  // Zeroes grain i's history with wall k (its block, if any, goes at the next select()).
  void clear(std::size_t i, int k) {
    if (block_[i] != kNone) entries_[static_cast<std::size_t>(block_[i]) * n_walls_ + k].clear();
  }
  // Sets grain i's history with wall k to h (a zero h makes no block).
  void set(std::size_t i, int k, const ContactHistory& h) {
    if (block_[i] != kNone || !is_zero(h)) at(i, k) = h;
  }
  // Grain i takes grain g's histories of `from`.
  void assign(std::size_t i, const WallHistoryTable& from, std::size_t g) {
    for (int k = 0; k < n_walls_; ++k) set(i, k, from.get(g, k));
  }
  // Keeps grains keep[0..) in that order. Blocks are laid out again in that order, and blocks of zeros
  // (every contact of the grain separated since) are dropped: the table holds the grains touching now.
  void select(const std::vector<std::size_t>& keep);

  // f(i, k, h) for every history that is not zero, by grain, then wall.
  template <class F>
  void for_each_held(F&& f) const {
    for (std::size_t i = 0; i < block_.size(); ++i)
      if (block_[i] != kNone)
        for (int k = 0; k < n_walls_; ++k)
          if (const ContactHistory& h = get(i, k); !is_zero(h)) f(i, k, h);
  }
  std::size_t blocks() const { return n_walls_ ? entries_.size() / n_walls_ : 0; }

  // All bits zero: -0.0 is kept, so what a grain reads back never changes sign.
  static bool is_zero(const ContactHistory& h) {
    return std::memcmp(static_cast<const void*>(&h), static_cast<const void*>(&kZero), sizeof h) == 0;
  }

 private:
  static constexpr std::int32_t kNone = -1;
  static inline const ContactHistory kZero{};
  int n_walls_ = 0;
  std::vector<std::int32_t> block_;      // per grain: its block, or kNone
  std::vector<ContactHistory> entries_;  // block b: [b * n_walls, (b + 1) * n_walls)
};

}  // namespace sid
