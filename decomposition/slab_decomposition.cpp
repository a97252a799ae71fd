#include "decomposition/slab_decomposition.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <stdexcept>

namespace sid {

namespace {

// Relative slack on length ratios: 2.0 / 3.125e-3 must count as 640, not 639.9999999999999.
constexpr double kRelTol = 1e-9;
constexpr double kMaxColumns = 1e8;  // column indices are int; far beyond any channel we model

// How many columns cover the length, and how many of them a slab needs to be thick enough.
struct ColumnCounts {
  int columns = 1;
  int min_columns = 1;       // slabs of full-width columns
  int min_columns_last = 1;  // the last slab, whose end column may be short
};

ColumnCounts count_columns(double length, double min_thickness, double column_width) {
  if (!(std::isfinite(length) && length > 0))
    throw std::invalid_argument("slab decomposition: the x extent must be positive and finite");
  if (!(std::isfinite(column_width) && column_width > 0))
    throw std::invalid_argument("slab decomposition: the sensor column width must be positive and finite");
  if (!(std::isfinite(min_thickness) && min_thickness >= 0))
    throw std::invalid_argument(
        "slab decomposition: the minimum slab thickness (pair cutoff + skin) must be non-negative and "
        "finite");
  const double q = length / column_width;
  if (q > kMaxColumns)
    throw std::invalid_argument(
        "slab decomposition: more than 1e8 sensor columns; the column width is too small");
  ColumnCounts c;
  c.columns = std::max(1, static_cast<int>(std::ceil(q - kRelTol)));
  c.min_columns = std::max(1, static_cast<int>(std::ceil(min_thickness / column_width - kRelTol)));
  const double last_width = length - (c.columns - 1) * column_width;
  const double missing = (min_thickness - last_width) / column_width;  // full columns the end column lacks
  c.min_columns_last = 1 + std::max(0, static_cast<int>(std::ceil(missing - kRelTol)));
  return c;
}

// Greedy from the left is optimal: every slab but the last has only full columns, so needs min_columns.
int max_slabs(const ColumnCounts& c) {
  if (c.columns < c.min_columns_last) return 1;  // thinner than one slab: only a rank without neighbours
  return (c.columns - c.min_columns_last) / c.min_columns + 1;
}

}  // namespace

int SlabDecomposition::column_count(double length, double column_width) {
  return count_columns(length, 0.0, column_width).columns;
}

int SlabDecomposition::max_ranks(double length, double min_thickness, double column_width) {
  return max_slabs(count_columns(length, min_thickness, column_width));
}

SlabDecomposition::SlabDecomposition(const SlabGeometry& g) : geo_(g) {
  const ColumnCounts c = count_columns(g.x_hi - g.x_lo, g.min_thickness, g.column_width);
  bounds_ = {0, c.columns};
  // A box thinner than one slab still runs on one rank; the balancer then needs all columns in that slab.
  min_columns_ = std::min(c.min_columns, c.columns);
  min_columns_last_ = std::min(c.min_columns_last, c.columns);
}

SlabDecomposition SlabDecomposition::uniform(const SlabGeometry& g, int ranks) {
  SlabDecomposition d(g);
  if (ranks < 1) throw std::invalid_argument("slab decomposition: the rank count must be at least 1");
  if (ranks > d.max_ranks()) throw std::invalid_argument(d.too_many_ranks_message(ranks));
  const std::int64_t n = d.columns(), k = ranks, m = d.min_columns_, m_last = d.min_columns_last_;
  std::vector<int> bounds(ranks + 1);
  bounds[ranks] = d.columns();
  for (std::int64_t r = 1; r < k; ++r) {
    const std::int64_t ideal = (2 * r * n + k) / (2 * k);  // round(r n / k)
    // The window [r m, n - m_last - (k - 1 - r) m] slides by m per rank and ideal by >= m: gaps stay >= m.
    const std::int64_t lowest = r * m;
    const std::int64_t highest = n - m_last - (k - 1 - r) * m;
    bounds[r] = static_cast<int>(std::clamp(ideal, lowest, highest));
  }
  d.set_bounds(std::move(bounds));
  return d;
}

SlabDecomposition SlabDecomposition::from_cuts(const SlabGeometry& g, std::vector<int> cuts) {
  SlabDecomposition d(g);
  const int ranks = static_cast<int>(cuts.size()) + 1;
  if (ranks > d.max_ranks()) throw std::invalid_argument(d.too_many_ranks_message(ranks));
  std::vector<int> bounds;
  bounds.reserve(cuts.size() + 2);
  bounds.push_back(0);
  bounds.insert(bounds.end(), cuts.begin(), cuts.end());
  bounds.push_back(d.columns());
  d.set_bounds(std::move(bounds));
  return d;
}

void SlabDecomposition::set_bounds(std::vector<int> bounds) {
  const int n = bounds.back();
  for (std::size_t r = 1; r < bounds.size(); ++r) {
    if (bounds[r] > bounds[r - 1]) continue;
    std::ostringstream m;
    m << "slab decomposition: cuts must be strictly increasing column indices in (0, " << n << "), got {";
    for (std::size_t i = 1; i + 1 < bounds.size(); ++i) m << (i > 1 ? ", " : "") << bounds[i];
    m << "}";
    throw std::invalid_argument(m.str());
  }
  bounds_ = std::move(bounds);
  if (ranks() == 1) return;  // no neighbour rank, so no inter-rank halo to keep within one slab
  for (int r = 0; r < ranks(); ++r) {
    if (thickness(r) >= geo_.min_thickness * (1 - kRelTol)) continue;
    std::ostringstream m;
    m << "slab decomposition: slab " << r << " [" << lo(r) << ", " << hi(r) << ") m is " << thickness(r)
      << " m thick, thinner than " << geo_.min_thickness
      << " m (pair cutoff + skin): its ghosts would come from non-adjacent ranks";
    throw std::invalid_argument(m.str());
  }
}

int SlabDecomposition::max_ranks() const {
  return max_ranks(geo_.x_hi - geo_.x_lo, geo_.min_thickness, geo_.column_width);
}

std::string SlabDecomposition::too_many_ranks_message(int ranks) const {
  std::ostringstream m;
  m << ranks << " ranks requested but a " << geo_.x_hi - geo_.x_lo << " m channel with slabs of at least "
    << geo_.min_thickness << " m (pair cutoff + skin) snapped to " << geo_.column_width
    << " m columns (the sensor pitch, or the interaction range without sensors) allows at most "
    << max_ranks() << " (each slab needs " << min_columns_ << " whole columns, the last one "
    << min_columns_last_ << "): run on at most " << max_ranks() << " ranks, or lengthen [domain] length";
  return m.str();
}

double SlabDecomposition::column_edge(int k) const {
  return k >= columns() ? geo_.x_hi : geo_.x_lo + k * geo_.column_width;
}

int SlabDecomposition::column_of(double x) const {
  const int n = columns();
  if (!(x >= geo_.x_lo)) return 0;  // below the box, or NaN
  if (x >= geo_.x_hi) return n - 1;
  int k = std::clamp(static_cast<int>(std::floor((x - geo_.x_lo) / geo_.column_width)), 0, n - 1);
  // The division can land one column off at an edge; column_edge() is the definition lo()/hi() use.
  while (k > 0 && x < column_edge(k)) --k;
  while (k < n - 1 && x >= column_edge(k + 1)) ++k;
  return k;
}

int SlabDecomposition::owner(double x) const {
  const int k = column_of(x);
  return static_cast<int>(std::upper_bound(bounds_.begin() + 1, bounds_.end() - 1, k) -
                          (bounds_.begin() + 1));
}

int SlabDecomposition::left(int rank) const {
  if (rank > 0) return rank - 1;
  return geo_.periodic_x ? ranks() - 1 : -1;
}

int SlabDecomposition::right(int rank) const {
  if (rank < ranks() - 1) return rank + 1;
  return geo_.periodic_x ? 0 : -1;
}

}  // namespace sid
