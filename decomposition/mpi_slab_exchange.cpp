#include "decomposition/mpi_slab_exchange.h"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <map>
#include <set>
#include <stdexcept>
#include <string>

namespace sid {

namespace {

// What travels with a particle: its identity and kinematic state (wall histories follow separately).
struct ParticleRecord {
  std::int64_t id;
  std::int32_t species;
  std::uint8_t flags, wall_touch, pad[2];
  double radius, mass, x[3], v[3], w[3];
};
struct HistoryRecord {
  PairKey key;
  ContactHistory h;
  std::uint32_t last_pass;  // mover contacts: the last pass that touched (pass numbers agree on all ranks)
};

ParticleRecord record_of(const ParticleStore& s, std::size_t i) {
  ParticleRecord r{};
  r.id = s.id[i];
  r.species = s.species[i];
  r.flags = s.flags[i];
  r.wall_touch = i < s.wall_touch.size() ? s.wall_touch[i] : 0;
  r.radius = s.radius[i];
  r.mass = s.mass[i];
  for (int k = 0; k < 3; ++k) {
    r.x[k] = s.x[i][k];
    r.v[k] = s.v[i][k];
    r.w[k] = s.w[i][k];
  }
  return r;
}

template <class T>
std::vector<T> exchange_with(MPI_Comm comm, int peer_send, const std::vector<T>& out, int peer_recv,
                             int tag) {
  // Counts first, then payloads as bytes (all ranks run the same binary, so layouts agree).
  long n_out = static_cast<long>(out.size()), n_in = 0;
  MPI_Sendrecv(&n_out, 1, MPI_LONG, peer_send < 0 ? MPI_PROC_NULL : peer_send, tag, &n_in, 1, MPI_LONG,
               peer_recv < 0 ? MPI_PROC_NULL : peer_recv, tag, comm, MPI_STATUS_IGNORE);
  if (peer_recv < 0) n_in = 0;
  std::vector<T> in(static_cast<std::size_t>(n_in));
  MPI_Sendrecv(out.data(), static_cast<int>(out.size() * sizeof(T)), MPI_BYTE,
               peer_send < 0 ? MPI_PROC_NULL : peer_send, tag + 1, in.data(),
               static_cast<int>(in.size() * sizeof(T)), MPI_BYTE, peer_recv < 0 ? MPI_PROC_NULL : peer_recv,
               tag + 1, comm, MPI_STATUS_IGNORE);
  return in;
}

}  // namespace

MpiSlabExchange::MpiSlabExchange(MPI_Comm comm, SlabDecomposition slabs, int n_walls)
    : comm_(comm), mpi_(comm), slabs_(std::move(slabs)), n_walls_(n_walls) {
  MPI_Comm_rank(comm_, &rank_);
  MPI_Comm_size(comm_, &size_);
  if (slabs_.ranks() != size_) throw std::invalid_argument("slab count differs from the rank count");
  if (slabs_.geometry().periodic_x && size_ > 1)
    throw std::invalid_argument("periodic x across several ranks is not supported yet");
  left_ = slabs_.left(rank_);
  right_ = slabs_.right(rank_);
}

std::vector<double> MpiSlabExchange::slab_faces() const {
  std::vector<double> f;
  for (int r = 0; r < slabs_.ranks(); ++r) f.push_back(slabs_.lo(r));
  f.push_back(slabs_.hi(slabs_.ranks() - 1));
  return f;
}

namespace {
// Sends out[r] to every rank r and returns what arrived, concatenated in rank order (rank order makes the
// arrival order independent of timing).
template <class T>
std::vector<T> all_to_all(MPI_Comm comm, int size, const std::vector<std::vector<T>>& out) {
  std::vector<int> sc(size), rc(size), sd(size, 0), rd(size, 0);
  for (int r = 0; r < size; ++r) sc[r] = static_cast<int>(out[r].size() * sizeof(T));
  MPI_Alltoall(sc.data(), 1, MPI_INT, rc.data(), 1, MPI_INT, comm);
  std::vector<char> send;
  for (int r = 0; r < size; ++r) {
    sd[r] = static_cast<int>(send.size());
    const char* p = reinterpret_cast<const char*>(out[r].data());
    send.insert(send.end(), p, p + sc[r]);
  }
  for (int r = 1; r < size; ++r) rd[r] = rd[r - 1] + rc[r - 1];
  std::vector<T> in((rd[size - 1] + rc[size - 1]) / sizeof(T));
  MPI_Alltoallv(send.data(), sc.data(), sd.data(), MPI_BYTE, in.data(), rc.data(), rd.data(), MPI_BYTE, comm);
  return in;
}
}  // namespace

void MpiSlabExchange::migrate(ParticleStore& s, SavedHistories& saved, MoverHistories& movers) {
  if (s.n_ghost() != 0) throw std::logic_error("migrate with ghosts present");
  // Any destination is allowed: after a rebalance a particle may belong several slabs away.
  std::vector<std::vector<ParticleRecord>> out(size_);
  std::vector<std::vector<ContactHistory>> out_walls(size_);
  std::vector<std::vector<HistoryRecord>> out_hist(size_), out_mhist(size_);
  std::map<std::int64_t, int> leaving;       // id -> destination
  std::map<std::int64_t, int> leaving_free;  // the same without movers: mover histories follow the free side
  std::vector<std::size_t> gone;
  for (std::size_t i = 0; i < s.n_owned(); ++i) {
    const int dest = slabs_.owner(s.x[i][0]);
    if (dest == rank_) continue;
    if (!s.mover(i)) leaving_free[s.id[i]] = dest;
    out[dest].push_back(record_of(s, i));
    for (int q = 0; q < n_walls_; ++q) out_walls[dest].push_back(s.wall_history[i * n_walls_ + q]);
    leaving[s.id[i]] = dest;
    gone.push_back(i);
  }
  // Every history that involves a leaving particle travels with it (to both destinations if both leave).
  auto route = [](const PairKey& key, const ContactHistory& h, std::uint32_t last_pass,
                  const std::map<std::int64_t, int>& who, std::vector<std::vector<HistoryRecord>>& dst) {
    auto a = who.find(key.lo), b = who.find(key.hi);
    if (a != who.end()) dst[a->second].push_back({key, h, last_pass});
    if (b != who.end() && (a == who.end() || b->second != a->second))
      dst[b->second].push_back({key, h, last_pass});
  };
  if (!leaving.empty()) {
    for (const auto& [key, h] : saved) route(key, h, 0, leaving, out_hist);
    // A mover's contact history lives with the free particle it touches, never with the mover.
    const auto moves = [&](const PairKey& k) { return leaving_free.count(k.lo) || leaving_free.count(k.hi); };
    for (const auto& [key, th] : movers)
      if (moves(key)) route(key, th.h, th.last_pass, leaving_free, out_mhist);
    movers.erase_if([&](const MoverHistories::Entry& e) { return moves(e.first); });
  }
  s.remove_owned(gone);
  const std::vector<ParticleRecord> in = all_to_all(comm_, size_, out);
  const std::vector<ContactHistory> in_walls = all_to_all(comm_, size_, out_walls);
  const std::vector<HistoryRecord> in_hist = all_to_all(comm_, size_, out_hist);
  const std::vector<HistoryRecord> in_mhist = all_to_all(comm_, size_, out_mhist);
  for (std::size_t k = 0; k < in.size(); ++k) {
    const ParticleRecord& r = in[k];
    const std::size_t i = s.add_owned(r.id, r.species, r.radius, r.mass, Vec3(r.x[0], r.x[1], r.x[2]),
                                      Vec3(r.v[0], r.v[1], r.v[2]), Vec3(r.w[0], r.w[1], r.w[2]), r.flags);
    s.wall_touch[i] = r.wall_touch;
    for (int q = 0; q < n_walls_; ++q) s.wall_history[i * n_walls_ + q] = in_walls[k * n_walls_ + q];
  }
  // Copies of a contact held by two ranks are identical, so duplicates are simply dropped.
  for (const HistoryRecord& hr : in_hist) saved.emplace_back(hr.key, hr.h);
  std::vector<MoverHistories::Entry> arrived;
  arrived.reserve(in_mhist.size());
  for (const HistoryRecord& hr : in_mhist) arrived.emplace_back(hr.key, TrackedHistory{hr.h, hr.last_pass});
  movers.insert_or_assign(std::move(arrived));
  std::sort(saved.begin(), saved.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  saved.erase(std::unique(saved.begin(), saved.end(),
                          [](const auto& a, const auto& b) { return a.first == b.first; }),
              saved.end());
}

void MpiSlabExchange::maybe_rebalance(const ParticleStore& s, std::uint64_t step) {
  ++rebuilds_since_;
  if (size_ == 1) return;
  // Load per column: owned free particles count 1, frozen ones (no pair work among themselves) 1/4.
  // Integer quarter-counts summed exactly, so every rank sees the same costs.
  const int nc = slabs_.columns();
  std::vector<long long> local(nc, 0), global(nc, 0);
  for (std::size_t i = 0; i < s.n_owned(); ++i) local[slabs_.column_of(s.x[i][0])] += s.frozen(i) ? 1 : 4;
  MPI_Allreduce(local.data(), global.data(), nc, MPI_LONG_LONG, MPI_SUM, comm_);
  std::vector<double> cost(global.begin(), global.end());
  const std::vector<double> now = part_costs(cost, slabs_.cuts());
  double mx = 0, sum = 0;
  for (double c : now) mx = std::max(mx, c), sum += c;
  imbalance_ = sum > 0 ? mx / (sum / size_) : 1.0;
  if (!policy_.should_rebalance(rebuilds_since_, imbalance_, imbalance_after_last_)) return;
  const PartitionChoice choice = choose_partition(
      cost, size_, PartSizeLimits{slabs_.min_columns_per_slab(), slabs_.min_columns_last_slab()});
  std::vector<int> cuts = choice.best().cuts;
  // Rank 0 decides so that every rank applies the very same cuts.
  MPI_Bcast(cuts.data(), static_cast<int>(cuts.size()), MPI_INT, 0, comm_);
  const double before = imbalance_;
  slabs_ = SlabDecomposition::from_cuts(slabs_.geometry(), cuts);
  left_ = slabs_.left(rank_);
  right_ = slabs_.right(rank_);
  imbalance_ = imbalance_after_last_ = choice.best().imbalance;
  rebuilds_since_ = 0;
  if (rank_ == 0) {
    char line[256];
    std::snprintf(line, sizeof line, "step %llu: rebalanced, imbalance %.3f -> %.3f (%s)",
                  static_cast<unsigned long long>(step), before, imbalance_, describe(choice).c_str());
    log_.push_back(line);
  }
}

void MpiSlabExchange::build_halo(ParticleStore& s, double range) {
  send_left_.clear();
  send_right_.clear();
  const double lo = slabs_.lo(rank_), hi = slabs_.hi(rank_);
  std::vector<ParticleRecord> out_l, out_r, mine_movers;
  for (std::size_t i = 0; i < s.n_owned(); ++i) {
    if (s.mover(i)) {
      mine_movers.push_back(record_of(s, i));
      continue;
    }
    if (left_ >= 0 && s.x[i][0] < lo + range) {
      send_left_.push_back(static_cast<std::int32_t>(i));
      out_l.push_back(record_of(s, i));
    }
    if (right_ >= 0 && s.x[i][0] >= hi - range) {
      send_right_.push_back(static_cast<std::int32_t>(i));
      out_r.push_back(record_of(s, i));
    }
  }
  const std::vector<ParticleRecord> from_right = exchange_with(comm_, left_, out_l, right_, 70);
  const std::vector<ParticleRecord> from_left = exchange_with(comm_, right_, out_r, left_, 80);
  auto add = [&](const ParticleRecord& r) {
    s.add_remote_ghost(r.id, r.species, r.flags, r.radius, r.mass, Vec3(r.x[0], r.x[1], r.x[2]),
                       Vec3(r.v[0], r.v[1], r.v[2]), Vec3(r.w[0], r.w[1], r.w[2]));
  };
  first_ghost_left_ = s.size();
  for (const auto& r : from_left) add(r);
  ghosts_from_left_ = from_left.size();
  first_ghost_right_ = s.size();
  for (const auto& r : from_right) add(r);
  ghosts_from_right_ = from_right.size();
  // Every rank keeps a copy of every mover: they are few and cross slab faces between rebuilds.
  int n_mine = static_cast<int>(mine_movers.size() * sizeof(ParticleRecord));
  std::vector<int> counts(size_), displs(size_, 0);
  MPI_Allgather(&n_mine, 1, MPI_INT, counts.data(), 1, MPI_INT, comm_);
  for (int r = 1; r < size_; ++r) displs[r] = displs[r - 1] + counts[r - 1];
  std::vector<ParticleRecord> all((displs[size_ - 1] + counts[size_ - 1]) / sizeof(ParticleRecord));
  MPI_Allgatherv(mine_movers.data(), n_mine, MPI_BYTE, all.data(), counts.data(), displs.data(), MPI_BYTE,
                 comm_);
  mover_ghosts_.clear();
  const std::size_t mine_begin = displs[rank_] / sizeof(ParticleRecord);
  const std::size_t mine_end = mine_begin + mine_movers.size();
  for (std::size_t k = 0; k < all.size(); ++k) {
    if (k >= mine_begin && k < mine_end) continue;
    mover_ghosts_.push_back(static_cast<std::int32_t>(s.size()));
    add(all[k]);
  }
}

void MpiSlabExchange::forward(ParticleStore& s, double dt) {
  auto pack = [&](const std::vector<std::int32_t>& idx) {
    sbuf_.resize(idx.size() * 9);
    for (std::size_t k = 0; k < idx.size(); ++k) {
      const std::size_t i = idx[k];
      for (int c = 0; c < 3; ++c) {
        sbuf_[9 * k + c] = s.x[i][c];
        sbuf_[9 * k + 3 + c] = s.v[i][c];
        sbuf_[9 * k + 6 + c] = s.w[i][c];
      }
    }
  };
  auto unpack = [&](std::size_t first, std::size_t n) {
    for (std::size_t k = 0; k < n; ++k) {
      const std::size_t g = first + k;
      for (int c = 0; c < 3; ++c) {
        s.x[g][c] = rbuf_[9 * k + c];
        s.v[g][c] = rbuf_[9 * k + 3 + c];
        s.w[g][c] = rbuf_[9 * k + 6 + c];
      }
    }
  };
  // To the left neighbor (it receives them as its right ghosts), from the right neighbor.
  pack(send_left_);
  rbuf_.resize(ghosts_from_right_ * 9);
  MPI_Sendrecv(sbuf_.data(), static_cast<int>(sbuf_.size()), MPI_DOUBLE, left_ < 0 ? MPI_PROC_NULL : left_,
               90, rbuf_.data(), static_cast<int>(rbuf_.size()), MPI_DOUBLE,
               right_ < 0 ? MPI_PROC_NULL : right_, 90, comm_, MPI_STATUS_IGNORE);
  unpack(first_ghost_right_, ghosts_from_right_);
  pack(send_right_);
  rbuf_.resize(ghosts_from_left_ * 9);
  MPI_Sendrecv(sbuf_.data(), static_cast<int>(sbuf_.size()), MPI_DOUBLE, right_ < 0 ? MPI_PROC_NULL : right_,
               91, rbuf_.data(), static_cast<int>(rbuf_.size()), MPI_DOUBLE,
               left_ < 0 ? MPI_PROC_NULL : left_, 91, comm_, MPI_STATUS_IGNORE);
  unpack(first_ghost_left_, ghosts_from_left_);
  // Mover copies drift exactly as their owners do (their force is zero, so v and omega never change).
  for (const std::int32_t g : mover_ghosts_) s.x[g] += dt * s.v[g];
}

std::unique_ptr<MpiSlabExchange> MpiSlabExchange::channel(MPI_Comm comm, const Domain& d, double range,
                                                          int n_walls, const RebalancePolicy& policy) {
  int ranks = 1;
  MPI_Comm_size(comm, &ranks);
  const SlabGeometry geo{d.lo[0], d.hi[0], range, range, d.periodic[0]};
  auto ex = std::make_unique<MpiSlabExchange>(comm, SlabDecomposition::uniform(geo, ranks), n_walls);
  ex->set_policy(policy);
  return ex;
}

}  // namespace sid
