#pragma once
// Where to cut the chain of sensor columns so that every rank gets about the same work. Input: one
// non-negative cost per column (particles + c * contacts, or measured time). Output: contiguous parts, one
// per rank, as cut column indices in the convention of SlabDecomposition::from_cuts. Pure functions: no MPI
// here.
#include <algorithm>
#include <span>
#include <string>
#include <vector>

namespace sid {

// Size floor per part: a slab must be at least pair cutoff + skin thick (SlabDecomposition::min_columns_*).
struct PartSizeLimits {
  int min_columns = 1;       // every part
  int min_columns_last = 0;  // the last part, which holds the short end column; 0: same as min_columns
};

struct ChainPartition {
  std::vector<int> cuts;           // parts - 1 strictly increasing column indices: where part r + 1 starts
  std::vector<double> part_costs;  // cost of each part
  double max_cost = 0.0;           // the bottleneck: the busiest rank sets the pace of the step
  double mean_cost = 0.0;          // total / parts
  double imbalance = 1.0;          // max_cost / mean_cost; 1 when the total cost is zero
};

// Exact minimum over all valid cut placements of the largest part cost. Parts with zero cost are allowed (a
// rank may own no particles). Deterministic: of the optimal placements, the one whose last cut is rightmost,
// then the cut before it, and so on; an all-zero chain gets equal column counts.
// Throws std::invalid_argument for a negative or non-finite cost, or when the parts do not fit the columns.
ChainPartition optimal_contiguous_partition(std::span<const double> costs, int parts,
                                            PartSizeLimits limits = {});

struct MetisReport {
  int runs = 0;  // maximal runs of one METIS part along the chain (== parts when METIS was contiguous)
  bool repaired = false;  // runs had to be merged/split, or cuts moved to meet the size floor
};

// METIS (k-way, contiguous parts requested) on the path graph of columns; its parts are read off in chain
// order and repaired into exactly `parts` contiguous parts that satisfy the size floor (see
// docs/decomposition.md). Never better than optimal_contiguous_partition(); it is here to compare with and to
// keep if it ever wins. Throws std::runtime_error if METIS reports an error.
ChainPartition metis_contiguous_partition(std::span<const double> costs, int parts,
                                          PartSizeLimits limits = {}, MetisReport* report = nullptr);

enum class Partitioner { kOptimal, kMetis };

struct PartitionChoice {
  ChainPartition optimal;
  ChainPartition metis;  // empty cuts and metis_error set if METIS failed
  MetisReport metis_report;
  std::string metis_error;
  Partitioner winner = Partitioner::kOptimal;  // METIS only if strictly lower max part cost
  const ChainPartition& best() const { return winner == Partitioner::kMetis ? metis : optimal; }
};

PartitionChoice choose_partition(std::span<const double> costs, int parts, PartSizeLimits limits = {});

// One log line: both imbalances, both bottlenecks, and which cuts were kept.
std::string describe(const PartitionChoice& choice);

// Cost of each part for given cuts (the same prefix-sum arithmetic the partitioners use).
std::vector<double> part_costs(std::span<const double> costs, const std::vector<int>& cuts);

// When to recompute the cuts: every `every_rebuilds` neighbour-list rebuilds, or as soon as the measured
// imbalance (max / mean part cost) exceeds `max_imbalance` times the imbalance right after the last
// rebalance. The relative form matters when the size floor keeps even the best cuts far from 1 (a narrow wave
// on many ranks): an absolute threshold would then fire at every check. A zero disables that trigger.
struct RebalancePolicy {
  int every_rebuilds = 50;
  double max_imbalance = 1.2;
  bool should_rebalance(int rebuilds_since, double imbalance, double imbalance_after_last = 1.0) const {
    return (every_rebuilds > 0 && rebuilds_since >= every_rebuilds) ||
           (max_imbalance > 0 && imbalance > max_imbalance * std::max(1.0, imbalance_after_last));
  }
};

}  // namespace sid
