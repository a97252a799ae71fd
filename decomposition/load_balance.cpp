#include "decomposition/load_balance.h"

#include <metis.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <functional>
#include <sstream>
#include <stdexcept>

namespace sid {

namespace {

// The chain as every partitioner sees it: validated sizes and prefix sums. A part [s, e) costs
// prefix[e] - prefix[s], computed the same way everywhere so that "optimal" and "max" agree bit for bit.
struct Chain {
  std::vector<double> prefix;
  int n = 0;
  int parts = 1;
  int m = 1;       // min columns per part
  int m_last = 1;  // min columns of the last part
  double cost(int s, int e) const { return prefix[e] - prefix[s]; }
};

Chain make_chain(std::span<const double> costs, int parts, PartSizeLimits limits) {
  Chain c;
  c.n = static_cast<int>(costs.size());
  c.parts = parts;
  c.m = limits.min_columns;
  c.m_last = limits.min_columns_last > 0 ? limits.min_columns_last : limits.min_columns;
  if (parts < 1) throw std::invalid_argument("load balance: the rank count must be at least 1");
  if (c.m < 1 || limits.min_columns_last < 0)
    throw std::invalid_argument("load balance: the minimum columns per part must be at least 1");
  if (parts > c.n) {
    std::ostringstream m;
    m << "load balance: " << parts << " ranks but only " << c.n
      << " sensor columns; every rank needs at least one column (at most " << c.n << " ranks)";
    throw std::invalid_argument(m.str());
  }
  if (static_cast<long long>(parts - 1) * c.m + c.m_last > c.n) {
    std::ostringstream m;
    m << "load balance: " << parts << " ranks need " << static_cast<long long>(parts - 1) * c.m + c.m_last
      << " sensor columns (" << c.m << " per part, " << c.m_last << " for the last) but there are only "
      << c.n << " (at most " << (c.n >= c.m_last ? (c.n - c.m_last) / c.m + 1 : 0) << " ranks)";
    throw std::invalid_argument(m.str());
  }
  c.prefix.assign(c.n + 1, 0.0);
  for (int i = 0; i < c.n; ++i) {
    if (!(std::isfinite(costs[i]) && costs[i] >= 0)) {
      std::ostringstream m;
      m << "load balance: column " << i << " has cost " << costs[i] << "; costs must be finite and >= 0";
      throw std::invalid_argument(m.str());
    }
    c.prefix[i + 1] = c.prefix[i] + costs[i];
  }
  if (!std::isfinite(c.prefix[c.n]))
    throw std::invalid_argument("load balance: the column costs sum to infinity");
  return c;
}

ChainPartition summarize(const Chain& c, std::vector<int> cuts) {
  ChainPartition p;
  p.cuts = std::move(cuts);
  int s = 0;
  for (int r = 0; r < c.parts; ++r) {
    const int e = r + 1 < c.parts ? p.cuts[r] : c.n;
    p.part_costs.push_back(c.cost(s, e));
    s = e;
  }
  p.max_cost = *std::max_element(p.part_costs.begin(), p.part_costs.end());
  p.mean_cost = c.prefix[c.n] / c.parts;
  p.imbalance = p.mean_cost > 0 ? p.max_cost / p.mean_cost : 1.0;  // all-zero cost: every split is balanced
  return p;
}

// Can the chain be cut into exactly `parts` parts of cost <= bound each? reach[r][b] says whether r + 1 parts
// can end exactly at column b. For each end b the admissible starts s form [first s with cost(s, b) <= bound,
// b - min size], so a running count of the previous row answers each b in O(1). Row r only spans the ends
// that leave room for the parts before and after it, which is narrow when the ranks nearly fill the chain.
bool feasible(const Chain& c, double bound, std::vector<std::vector<char>>* reach) {
  std::vector<char> prev(c.n + 1, 0), next(c.n + 1, 0);
  std::vector<int> count(c.n + 2, 0);  // count[i]: members of prev in [prev_lo, i)
  prev[0] = 1;
  int prev_lo = 0, prev_hi = 0;  // prev is zero outside [prev_lo, prev_hi]
  if (reach) reach->assign(c.parts, {});
  for (int r = 0; r < c.parts; ++r) {
    const bool last = r + 1 == c.parts;
    const int size = last ? c.m_last : c.m;
    const int b_lo = last ? c.n : prev_lo + size;
    const int b_hi = last ? c.n : c.n - c.m_last - (c.parts - 2 - r) * c.m;
    count[prev_lo] = 0;
    for (int i = prev_lo; i <= prev_hi; ++i) count[i + 1] = count[i] + prev[i];
    int lo = prev_lo;  // first start with cost(lo, b) <= bound; non-decreasing in b since costs are >= 0
    for (int b = b_lo; b <= b_hi; ++b) {
      while (lo < b && c.cost(lo, b) > bound) ++lo;
      const int hi = std::min(b - size, prev_hi);
      next[b] = lo <= hi && count[hi + 1] - count[lo] > 0;
    }
    std::fill(prev.begin() + prev_lo, prev.begin() + prev_hi + 1, 0);
    prev.swap(next);
    prev_lo = b_lo;
    prev_hi = b_hi;
    if (reach) (*reach)[r] = prev;
  }
  return prev[c.n] != 0;
}

// Non-negative doubles order like their bit patterns, so bisection on the bits finds the smallest feasible
// double in at most 64 steps; feasibility only changes at part costs, so that double is the optimum itself.
double min_feasible_bound(const Chain& c) {
  if (feasible(c, 0.0, nullptr)) return 0.0;
  std::uint64_t lo = std::bit_cast<std::uint64_t>(0.0);            // infeasible
  std::uint64_t hi = std::bit_cast<std::uint64_t>(c.prefix[c.n]);  // one part per size floor always fits
  while (hi - lo > 1) {
    const std::uint64_t mid = lo + (hi - lo) / 2;
    (feasible(c, std::bit_cast<double>(mid), nullptr) ? hi : lo) = mid;
  }
  return std::bit_cast<double>(hi);
}

// Equal column counts, within the size floor: what every placement ties with when nothing costs anything.
std::vector<int> uniform_cuts(const Chain& c) {
  std::vector<int> cuts(c.parts - 1);
  for (int r = 1; r < c.parts; ++r)
    cuts[r - 1] = static_cast<int>((2LL * r * c.n + c.parts) / (2LL * c.parts));  // round(r n / parts)
  return cuts;
}

// Enforces the size floor with the fewest moves: push cuts right where a part is too small, then pull them
// left where the parts after them would not fit. The second pass never undoes the first: a cut pulled left
// stays at or above (index + 1) * floor, because the chain has room for all parts.
bool clamp_to_size_floor(const Chain& c, std::vector<int>& cuts) {
  bool moved = false;
  int prev = 0;
  for (int& b : cuts) {
    if (b < prev + c.m) b = prev + c.m, moved = true;
    prev = b;
  }
  int next = c.n;
  int size = c.m_last;
  for (auto it = cuts.rbegin(); it != cuts.rend(); ++it) {
    if (*it > next - size) *it = next - size, moved = true;
    next = *it;
    size = c.m;
  }
  return moved;
}

// Turns METIS' labels into exactly `parts` runs along the chain: merge the cheapest adjacent pair of runs
// while there are too many, split the costliest splittable run at its best point while there are too few.
std::vector<int> runs_to_cuts(const Chain& c, const std::vector<idx_t>& label, MetisReport& report) {
  std::vector<int> bounds = {0};
  for (int i = 1; i < c.n; ++i)
    if (label[i] != label[i - 1]) bounds.push_back(i);
  bounds.push_back(c.n);
  report.runs = static_cast<int>(bounds.size()) - 1;
  while (static_cast<int>(bounds.size()) - 1 > c.parts) {
    std::size_t best = 1;  // drop bounds[best]: merges runs best - 1 and best
    for (std::size_t j = 2; j + 1 < bounds.size(); ++j)
      if (c.cost(bounds[j - 1], bounds[j + 1]) < c.cost(bounds[best - 1], bounds[best + 1])) best = j;
    bounds.erase(bounds.begin() + static_cast<std::ptrdiff_t>(best));
  }
  while (static_cast<int>(bounds.size()) - 1 < c.parts) {
    std::size_t run = bounds.size();  // the costliest run with at least two columns
    for (std::size_t j = 0; j + 1 < bounds.size(); ++j)
      if (bounds[j + 1] - bounds[j] >= 2 &&
          (run == bounds.size() || c.cost(bounds[j], bounds[j + 1]) > c.cost(bounds[run], bounds[run + 1])))
        run = j;
    int split = bounds[run] + 1;
    for (int s = split + 1; s < bounds[run + 1]; ++s)
      if (std::max(c.cost(bounds[run], s), c.cost(s, bounds[run + 1])) <
          std::max(c.cost(bounds[run], split), c.cost(split, bounds[run + 1])))
        split = s;
    bounds.insert(bounds.begin() + static_cast<std::ptrdiff_t>(run) + 1, split);
  }
  return {bounds.begin() + 1, bounds.end() - 1};
}

// Water-filling: min(cost, cap) with cap = the mean part weight of the capped chain. METIS' recursive
// bisection cannot place a vertex heavier than one part ("Cannot bisect a graph with 0 vertices", printed on
// stdout), while a column at the cap already fills its part, which is all METIS needs to know.
std::vector<double> cap_at_fair_share(std::span<const double> costs, int parts) {
  std::vector<double> desc(costs.begin(), costs.end());
  std::sort(desc.begin(), desc.end(), std::greater<>());
  double rest = 0.0;  // total of desc[j..)
  for (double x : desc) rest += x;
  double cap = rest / parts;
  // Smallest j with desc[j] <= (sum of desc[j..]) / (parts - j); j = parts - 1 always qualifies.
  for (int j = 0; j < parts && j < static_cast<int>(desc.size()); ++j) {
    cap = rest / (parts - j);
    if (desc[j] <= cap) break;
    rest -= desc[j];
  }
  std::vector<double> capped(costs.begin(), costs.end());
  for (double& x : capped) x = std::min(x, cap);
  return capped;
}

}  // namespace

ChainPartition optimal_contiguous_partition(std::span<const double> costs, int parts, PartSizeLimits limits) {
  const Chain c = make_chain(costs, parts, limits);
  if (c.prefix[c.n] == 0) {  // an empty channel: any cuts are optimal, so keep the slabs even
    std::vector<int> cuts = uniform_cuts(c);
    clamp_to_size_floor(c, cuts);
    return summarize(c, std::move(cuts));
  }
  const double bound = min_feasible_bound(c);
  std::vector<std::vector<char>> reach;
  feasible(c, bound, &reach);
  // Walk back from the end: each cut is the rightmost start that can still be reached with one part fewer.
  std::vector<int> cuts(parts - 1);
  int end = c.n;
  int size = c.m_last;
  for (int r = parts - 2; r >= 0; --r) {
    int s = end - size;
    while (s >= 0 && !(reach[r][s] && c.cost(s, end) <= bound)) --s;
    if (s < 0)
      throw std::logic_error("optimal_contiguous_partition: no cut reaches the bound it was built for");
    cuts[r] = end = s;
    size = c.m;
  }
  return summarize(c, std::move(cuts));
}

ChainPartition metis_contiguous_partition(std::span<const double> costs, int parts, PartSizeLimits limits,
                                          MetisReport* report) {
  const Chain c = make_chain(costs, parts, limits);
  MetisReport local;
  MetisReport& rep = report ? *report : local;
  rep = {};
  if (parts == 1) {
    rep.runs = 1;
    return summarize(c, {});
  }
  // Integer vertex weights summing to about 1e8 (idx_t is 32 bit), at least 1 so that no vertex is free to
  // move anywhere; an all-zero chain is balanced by column count.
  const std::vector<double> capped = cap_at_fair_share(costs, parts);
  double total = 0.0;
  for (double w : capped) total += w;
  const double scale = total > 0 ? 1e8 / total : 0.0;
  std::vector<idx_t> vwgt(c.n);
  for (int i = 0; i < c.n; ++i)
    vwgt[i] = std::max<idx_t>(1, static_cast<idx_t>(std::llround(capped[i] * scale)));
  // Path graph; an edge weighs like the ghosts crossing that face: the mean weight of the two columns.
  std::vector<idx_t> xadj(c.n + 1), adjncy, adjwgt;
  for (int i = 0; i < c.n; ++i) {
    for (int j : {i - 1, i + 1}) {
      if (j < 0 || j >= c.n) continue;
      adjncy.push_back(j);
      adjwgt.push_back(1 + (vwgt[i] + vwgt[j]) / 2);
    }
    xadj[i + 1] = static_cast<idx_t>(adjncy.size());
  }
  idx_t options[METIS_NOPTIONS];
  METIS_SetDefaultOptions(options);
  options[METIS_OPTION_CONTIG] = 1;   // connected parts, which on a path are intervals
  options[METIS_OPTION_UFACTOR] = 1;  // 0.1 % balance tolerance: balance matters far more than the cut here
  options[METIS_OPTION_SEED] = 1;     // reproducible
  idx_t nvtxs = c.n, ncon = 1, nparts = parts, objval = 0;
  std::vector<idx_t> label(c.n, 0);
  const int status =
      METIS_PartGraphKway(&nvtxs, &ncon, xadj.data(), adjncy.data(), vwgt.data(), nullptr, adjwgt.data(),
                          &nparts, nullptr, nullptr, options, &objval, label.data());
  if (status != METIS_OK) {
    std::ostringstream m;
    m << "METIS_PartGraphKway failed with status " << status << " (" << c.n << " columns, " << parts
      << " parts)";
    throw std::runtime_error(m.str());
  }
  std::vector<int> cuts = runs_to_cuts(c, label, rep);
  const bool moved = clamp_to_size_floor(c, cuts);
  rep.repaired = rep.runs != parts || moved;
  return summarize(c, std::move(cuts));
}

PartitionChoice choose_partition(std::span<const double> costs, int parts, PartSizeLimits limits) {
  PartitionChoice choice;
  choice.optimal = optimal_contiguous_partition(costs, parts, limits);
  try {
    choice.metis = metis_contiguous_partition(costs, parts, limits, &choice.metis_report);
  } catch (const std::runtime_error& e) {
    choice.metis_error = e.what();  // a METIS failure costs us nothing: the exact answer is already here
  }
  const bool metis_ran = choice.metis_error.empty();
  choice.winner = metis_ran && choice.metis.max_cost < choice.optimal.max_cost ? Partitioner::kMetis
                                                                               : Partitioner::kOptimal;
  return choice;
}

std::string describe(const PartitionChoice& choice) {
  std::ostringstream m;
  m << "load balance over " << choice.optimal.part_costs.size() << " ranks: optimal max/mean "
    << choice.optimal.imbalance << " (max " << choice.optimal.max_cost << ", mean "
    << choice.optimal.mean_cost << "), ";
  if (choice.metis_error.empty())
    m << "metis max/mean " << choice.metis.imbalance << " (max " << choice.metis.max_cost << ")";
  else
    m << "metis failed: " << choice.metis_error;
  m << "; kept " << (choice.winner == Partitioner::kMetis ? "metis" : "optimal");
  return m.str();
}

std::vector<double> part_costs(std::span<const double> costs, const std::vector<int>& cuts) {
  const Chain c = make_chain(costs, static_cast<int>(cuts.size()) + 1, {});
  for (std::size_t r = 0; r < cuts.size(); ++r)
    if (cuts[r] <= (r == 0 ? 0 : cuts[r - 1]) || cuts[r] >= c.n)
      throw std::invalid_argument(
          "part_costs: cuts must be strictly increasing column indices in (0, columns)");
  return summarize(c, cuts).part_costs;
}

}  // namespace sid
