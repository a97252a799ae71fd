#include "decomposition/mpi_slab_exchange.h"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <map>
#include <stdexcept>
#include <string>

#include "core/field_packing.h"
#include "decomposition/halo_plan.h"
#include "decomposition/migration_plan.h"

namespace sid {

namespace {

struct HistoryRecord {
  PairKey key;
  ContactHistory h;
  std::uint32_t last_pass;  // mover contacts: the last pass that touched (pass numbers agree on all ranks)
};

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
std::vector<T> all_to_all(MPI_Comm comm, int size, const std::vector<std::vector<T>>& out,
                          std::vector<int>* bytes_from = nullptr) {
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
  if (bytes_from) *bytes_from = rc;
  return in;
}

using Bytes = std::vector<std::byte>;

// The Bit fields (core/particle_fields.h) of particles idx as one message.
template <unsigned Bit>
Bytes pack(const ParticleStore& s, const std::vector<std::int32_t>& idx) {
  Bytes b(packed_bytes_per_particle<Bit>(s.n_walls) * idx.size());
  pack_fields<Bit>(s, idx.data(), idx.size(), b.data());
  return b;
}

// Appends the particles of a message made by pack<Bit>, as owned particles or as ghosts; returns the first.
template <unsigned Bit>
std::size_t append_from(ParticleStore& s, const std::byte* in, std::size_t bytes, bool owned) {
  const std::size_t n = bytes / packed_bytes_per_particle<Bit>(s.n_walls);
  const std::size_t first = owned ? s.append_owned(n) : s.append_ghosts(n);
  unpack_fields<Bit>(s, in, first, n);
  return first;
}
}  // namespace

void MpiSlabExchange::migrate(ParticleStore& s, SavedHistories& saved, MoverHistories& movers) {
  if (s.n_ghost() != 0) throw std::logic_error("migrate with ghosts present");
  if (s.n_walls != n_walls_) throw std::logic_error("migrate: the store and the exchange count walls apart");
  const MigrationPlan plan = plan_migration(s, slabs_, rank_);
  std::vector<Bytes> out(size_);
  std::vector<std::vector<HistoryRecord>> out_hist(size_), out_mhist(size_);
  std::map<std::int64_t, int> leaving;       // id -> destination
  std::map<std::int64_t, int> leaving_free;  // the same without movers: mover histories follow the free side
  for (int dest = 0; dest < size_; ++dest) {
    out[dest] = pack<kMigrate>(s, plan.to[dest]);
    for (const std::int32_t i : plan.to[dest]) {
      if (!s.mover(i)) leaving_free[s.id[i]] = dest;
      leaving[s.id[i]] = dest;
    }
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
  s.remove_owned(plan.leaving);
  std::vector<int> bytes_from;
  const Bytes in = all_to_all(comm_, size_, out, &bytes_from);
  const std::vector<HistoryRecord> in_hist = all_to_all(comm_, size_, out_hist);
  const std::vector<HistoryRecord> in_mhist = all_to_all(comm_, size_, out_mhist);
  for (std::size_t r = 0, at = 0; r < bytes_from.size(); at += bytes_from[r++])
    append_from<kMigrate>(s, in.data() + at, bytes_from[r], true);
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
  plan_ = plan_halo(s, slabs_.lo(rank_), slabs_.hi(rank_), range, left_ >= 0, right_ >= 0);
  const Bytes from_right = exchange_with(comm_, left_, pack<kGhostBuild>(s, plan_.to_left), right_, 70);
  const Bytes from_left = exchange_with(comm_, right_, pack<kGhostBuild>(s, plan_.to_right), left_, 80);
  first_ghost_left_ = append_from<kGhostBuild>(s, from_left.data(), from_left.size(), false);
  ghosts_from_left_ = s.size() - first_ghost_left_;
  first_ghost_right_ = append_from<kGhostBuild>(s, from_right.data(), from_right.size(), false);
  ghosts_from_right_ = s.size() - first_ghost_right_;
  // Every rank keeps a copy of every mover: they are few and cross slab faces between rebuilds.
  const Bytes mine = pack<kGhostBuild>(s, plan_.movers);
  const int n_mine = static_cast<int>(mine.size());
  std::vector<int> counts(size_), displs(size_, 0);
  MPI_Allgather(&n_mine, 1, MPI_INT, counts.data(), 1, MPI_INT, comm_);
  for (int r = 1; r < size_; ++r) displs[r] = displs[r - 1] + counts[r - 1];
  Bytes all(displs[size_ - 1] + counts[size_ - 1]);
  MPI_Allgatherv(mine.data(), n_mine, MPI_BYTE, all.data(), counts.data(), displs.data(), MPI_BYTE, comm_);
  mover_ghosts_.clear();
  for (int r = 0; r < size_; ++r) {
    if (r == rank_) continue;
    const std::size_t first = append_from<kGhostBuild>(s, all.data() + displs[r], counts[r], false);
    for (std::size_t g = first; g < s.size(); ++g) mover_ghosts_.push_back(static_cast<std::int32_t>(g));
  }
}

void MpiSlabExchange::forward_to(ParticleStore& s, const std::vector<std::int32_t>& send, int to, int from,
                                 std::size_t first, std::size_t n, int tag) {
  sbuf_.resize(send.size() * kForwardBytesPerGhost);
  pack_fields<kGhostForward>(s, send.data(), send.size(), sbuf_.data());
  rbuf_.resize(n * kForwardBytesPerGhost);
  MPI_Sendrecv(sbuf_.data(), static_cast<int>(sbuf_.size()), MPI_BYTE, to < 0 ? MPI_PROC_NULL : to, tag,
               rbuf_.data(), static_cast<int>(rbuf_.size()), MPI_BYTE, from < 0 ? MPI_PROC_NULL : from, tag,
               comm_, MPI_STATUS_IGNORE);
  unpack_fields<kGhostForward>(s, rbuf_.data(), first, n);
}

void MpiSlabExchange::forward(ParticleStore& s, double dt) {
  // To the left neighbor (it receives them as its right ghosts), from the right neighbor; then the reverse.
  forward_to(s, plan_.to_left, left_, right_, first_ghost_right_, ghosts_from_right_, 90);
  forward_to(s, plan_.to_right, right_, left_, first_ghost_left_, ghosts_from_left_, 91);
  // Mover copies drift exactly as their owners do (their force is zero, so v and omega never change).
  for (const std::int32_t g : mover_ghosts_) s.x[g] += dt * s.v[g];
}

std::unique_ptr<MpiSlabExchange> MpiSlabExchange::channel(MPI_Comm comm, const Domain& d, double range,
                                                          int n_walls, const RebalancePolicy& policy,
                                                          double column_width) {
  int ranks = 1;
  MPI_Comm_size(comm, &ranks);
  const SlabGeometry geo{d.lo[0], d.hi[0], column_width > 0 ? column_width : range, range, d.periodic[0]};
  auto ex = std::make_unique<MpiSlabExchange>(comm, SlabDecomposition::uniform(geo, ranks), n_walls);
  ex->set_policy(policy);
  return ex;
}

}  // namespace sid
