#include "core/wall_history_table.h"

namespace sid {

void WallHistoryTable::reset(int n_walls, std::size_t n) {
  n_walls_ = n_walls;
  block_.assign(n, kNone);
  entries_.clear();
  entries_.shrink_to_fit();
}

void WallHistoryTable::select(const std::vector<std::size_t>& keep) {
  std::vector<std::int32_t> block(keep.size(), kNone);
  std::vector<ContactHistory> entries;
  std::size_t held = 0;
  for (const std::size_t g : keep) held += block_[g] != kNone;
  entries.reserve(held * n_walls_);
  for (std::size_t k = 0; k < keep.size(); ++k) {
    const std::int32_t b = block_[keep[k]];
    if (b == kNone) continue;
    const ContactHistory* from = entries_.data() + static_cast<std::size_t>(b) * n_walls_;
    bool any = false;
    for (int q = 0; q < n_walls_; ++q) any = any || !is_zero(from[q]);
    if (!any) continue;
    block[k] = static_cast<std::int32_t>(entries.size() / n_walls_);
    entries.insert(entries.end(), from, from + n_walls_);
  }
  block_.swap(block);
  entries_.swap(entries);
}

}  // namespace sid
