#pragma once
// Contact histories of kinematic movers against grains, by PairKey: a key-sorted flat table. A force pass
// updates found entries in place and appends new contacts to a pending list that joins the sorted entries
// when the pass ends (merge_pending), so lookups are binary searches over contiguous memory.
#include <algorithm>
#include <cassert>
#include <cstdint>
#include <utility>
#include <vector>

#include "neighbor/neighbor_list.h"

namespace sid {

class MoverHistoryTable {
 public:
  using Entry = std::pair<PairKey, TrackedHistory>;

  // The sorted entries, ascending key (outside a pass there is nothing pending).
  std::vector<Entry>::const_iterator begin() const { return entries_.begin(); }
  std::vector<Entry>::const_iterator end() const { return entries_.end(); }
  std::size_t size() const { return entries_.size() + pending_.size(); }
  bool empty() const { return size() == 0; }
  void clear() {
    entries_.clear();
    pending_.clear();
    group_ = 0;
  }

  // The history stored for k, or nullptr: sorted entries, then those added since open_group() (a contact
  // may be met twice in a pass, through two periodic images of one mover). Valid until the next add().
  TrackedHistory* find(const PairKey& k) {
    const auto it = std::lower_bound(entries_.begin(), entries_.end(), k, key_before);
    if (it != entries_.end() && it->first == k) return &it->second;
    for (auto p = pending_.begin() + static_cast<std::ptrdiff_t>(group_); p != pending_.end(); ++p)
      if (p->first == k) return &p->second;
    return nullptr;
  }
  // A key find() does not know, pending until merge_pending().
  void add(const PairKey& k, const TrackedHistory& h) { pending_.emplace_back(k, h); }
  // Keys added from now on cannot equal those added before (the caller starts a new mover id), so find()
  // scans only the pending entries added since.
  void open_group() { group_ = pending_.size(); }
  // End of a pass: the pending entries join the sorted ones.
  void merge_pending() {
    group_ = 0;
    if (pending_.empty()) return;
    std::sort(pending_.begin(), pending_.end(), entry_before);
    const auto mid = static_cast<std::ptrdiff_t>(entries_.size());
    entries_.insert(entries_.end(), pending_.begin(), pending_.end());
    pending_.clear();
    std::inplace_merge(entries_.begin(), entries_.begin() + mid, entries_.end(), entry_before);
    assert(std::adjacent_find(entries_.begin(), entries_.end(), [](const Entry& a, const Entry& b) {
             return !(a.first < b.first);
           }) == entries_.end());
  }
  // Removes the sorted entries `drop` selects, keeping the order of the others.
  template <class Pred>
  void erase_if(Pred drop) {
    std::erase_if(entries_, drop);
  }
  // Bulk merges, as repeated std::map calls would do: insert_or_assign lets the later of equal keys win
  // (migration's arrivals), emplace keeps what is there and the first of equal incoming keys (restart).
  void insert_or_assign(std::vector<Entry> in) { merge_in(std::move(in), true); }
  void emplace(std::vector<Entry> in) { merge_in(std::move(in), false); }

 private:
  static bool key_before(const Entry& e, const PairKey& k) { return e.first < k; }
  static bool entry_before(const Entry& a, const Entry& b) { return a.first < b.first; }
  void merge_in(std::vector<Entry> in, bool incoming_wins) {
    merge_pending();
    std::stable_sort(in.begin(), in.end(), entry_before);
    std::vector<Entry> out;
    out.reserve(entries_.size() + in.size());
    auto a = entries_.begin();
    for (std::size_t k = 0; k < in.size();) {
      std::size_t last = k;  // the run of equal incoming keys [k, last]
      while (last + 1 < in.size() && in[last + 1].first == in[k].first) ++last;
      const Entry& pick = in[incoming_wins ? last : k];
      while (a != entries_.end() && a->first < pick.first) out.push_back(*a++);
      const bool held = a != entries_.end() && a->first == pick.first;
      out.push_back(held && !incoming_wins ? *a : pick);
      if (held) ++a;
      k = last + 1;
    }
    out.insert(out.end(), a, entries_.end());
    entries_.swap(out);
  }

  std::vector<Entry> entries_;  // ascending key
  std::vector<Entry> pending_;  // added during the pass, in visit order
  std::size_t group_ = 0;       // pending_[group_..] may share keys with the next add()
};

}  // namespace sid
