// Simulation::capture / restore: the engine side of checkpoints (see restart_state.h).
#include <algorithm>
#include <sstream>
#include <type_traits>
#include <unordered_map>

#include "engine/simulation.h"

namespace sid {

RestartState Simulation::capture() const {
  RestartState st = capture_contacts();
  const ParticleStore& s = store_;
  const std::size_t n = s.n_owned();
  for_each_field_with<kCheckpoint>(
      s, [&](const auto& field, const auto& v) { field.of(st).assign(v.begin(), v.begin() + n); });
  st.wall_history = s.wall_history;  // owned particles only, as the fields above
  return st;
}

void Simulation::visit_pair_histories(const PairVisitor& visit) const {
  // Each pair once over all ranks, by the rank owning its lower-id grain.
  const ParticleStore& s = store_;
  const std::size_t n = s.n_owned();
  const NeighborList& nl = nl_;
  for (std::size_t r = 0; r + 1 < nl.row_start.size(); ++r) {
    const std::int32_t a = nl.row_particle[r];
    for (std::int32_t k = nl.row_start[r]; k < nl.row_start[r + 1]; ++k) {
      const std::uint32_t sl = nl.entries[k].slot;
      if (sl == NeighborList::kNoSlot) continue;
      const std::int32_t b = nl.partner_index(k);
      const std::int32_t lo = s.id[a] < s.id[b] ? a : b;
      if (static_cast<std::size_t>(lo) >= n) continue;
      visit(PairRecord{nl.key(s, r, k), nl.histories[sl], nl.touched_pass[sl] == nl.pass});
    }
  }
}

RestartState Simulation::capture_contacts(bool with_pairs) const {
  RestartState st;
  const ParticleStore& s = store_;
  const NeighborList& nl = nl_;
  st.n_walls = s.n_walls;
  if (with_pairs) {
    std::size_t held = 0;  // counted first: growing by doubling held up to twice the records at the peak
    visit_pair_histories([&](const PairRecord&) { ++held; });
    st.pairs.reserve(held);
    visit_pair_histories([&](const PairRecord& p) { st.pairs.push_back(p); });
  }
  // Mover contacts live on the rank owning the free grain (MoverContacts only meets owned grains).
  for (const auto& [key, th] : movers_.histories())
    st.movers.push_back(PairRecord{key, th.h, th.last_pass == nl.pass});
  st.box_lo = settings_.domain.lo;
  st.box_hi = settings_.domain.hi;
  st.step = c_.step;
  st.time = c_.time;
  st.rebuilds = c_.rebuilds;
  st.lost = c_.lost;
  st.movers_removed = c_.movers_removed;
  st.stale_springs = c_.stale_springs;
  return st;
}

void Simulation::restore(const RestartState& all) {
  if (all.n_walls != static_cast<int>(walls_.size())) {
    std::ostringstream m;
    m << "the checkpoint has " << all.n_walls << " walls, this configuration " << walls_.size();
    throw std::invalid_argument(m.str());
  }
  if (store_.size() != 0) throw std::logic_error("restore() needs an empty simulation");
  // 1. This rank's particles at their positions of the last neighbor build, with what a ghost copy of each
  // would get (the kGhostBuild fields).
  for (std::size_t g = 0; g < all.size(); ++g) {
    if (!ex_->owns(all.x_at_build[g])) continue;
    const std::size_t i = store_.append_owned(1);
    copy_particle<kGhostBuild>(all, g, store_, i);
    store_.x[i] = store_.x_at_build[i] = all.x_at_build[g];
  }
  classify_and_size();
  // 2. Replay the build: same owners, order, ghosts, images, lists and wall candidates as the original.
  rebuild();
  // 3. Current state: on owned particles every checkpointed field the build did not set from the checkpoint
  // already (identity fields are set, flags reclassified); on ghosts what their owners forward.
  std::unordered_map<std::int64_t, std::size_t> where;
  where.reserve(all.size() * 2);
  for (std::size_t i = 0; i < all.size(); ++i) where.emplace(all.id[i], i);
  ParticleStore& s = store_;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const auto it = where.find(s.id[i]);
    if (it == where.end()) throw std::logic_error("restore: a ghost without an owner in the checkpoint");
    const std::size_t g = it->second;
    if (i >= s.n_owned()) {
      copy_particle<kGhostForward>(all, g, s, i);
      continue;
    }
    for_each_field_with<kCheckpoint>(s, [&](const auto& field, auto& dst) {
      if constexpr (!std::remove_cvref_t<decltype(field)>::fixed_between_builds) dst[i] = field.of(all)[g];
    });
    s.wall_history.assign(i, all.wall_history, g);
  }
  // 4. Pair histories into the rebuilt list, mover contacts of the grains owned here.
  std::vector<const PairRecord*> sorted;
  sorted.reserve(all.pairs.size());
  for (const PairRecord& p : all.pairs) sorted.push_back(&p);
  std::sort(sorted.begin(), sorted.end(),
            [](const PairRecord* a, const PairRecord* b) { return a->key < b->key; });
  nl_.restore_histories(s, [&](const PairKey& key, ContactHistory& h, bool& touched) {
    auto it = std::lower_bound(sorted.begin(), sorted.end(), key,
                               [](const PairRecord* e, const PairKey& k) { return e->key < k; });
    if (it == sorted.end() || (*it)->key != key) return false;
    h = (*it)->h;
    touched = (*it)->touched;
    return true;
  });
  std::unordered_map<std::int64_t, bool> owned_free;
  for (std::size_t i = 0; i < s.n_owned(); ++i)
    if (!s.frozen(i)) owned_free.emplace(s.id[i], true);
  std::vector<MoverHistoryTable::Entry> mine;
  for (const PairRecord& m : all.movers)
    if (owned_free.count(m.key.lo) || owned_free.count(m.key.hi))
      mine.emplace_back(m.key, TrackedHistory{m.h, m.touched ? nl_.pass : 0});
  movers_.histories().clear();
  movers_.histories().emplace(std::move(mine));
  movers_.skip_next_prune();  // the checkpointed run pruned after this build already
  // 5. Counters (rebuild() above counted one build too many).
  c_.step = all.step;
  c_.time = all.time;
  // A checkpoint taken after a time-step change: the clock goes on from it (otherwise time = step dt,
  // exactly).
  const bool uniform = all.time == static_cast<double>(all.step) * settings_.dt;
  c_.dt_time0 = uniform ? 0.0 : all.time;
  c_.dt_step0 = uniform ? 0 : all.step;
  c_.rebuilds = all.rebuilds;
  // Per-rank counters: the checkpoint holds their totals, which rank 0 carries on (summaries sum the ranks).
  const bool first = ex_->rank() == 0;
  c_.lost = first ? all.lost : 0;
  c_.movers_removed = first ? all.movers_removed : 0;
  c_.stale_springs = first ? all.stale_springs : 0;
  ready_ = true;
}

}  // namespace sid
