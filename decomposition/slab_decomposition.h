#pragma once
// The channel cut along x into one slab per rank. Slab faces sit on sensor-column edges, so a column (and
// any later sensor grid built on the columns) never straddles two ranks. Pure geometry: no MPI here.
#include <string>
#include <vector>

namespace sid {

// The x extent to cut and the two lengths that constrain the cuts.
struct SlabGeometry {
  double x_lo = 0.0;
  double x_hi = 1.0;
  double column_width = 1.0;   // sensor columns [x_lo + k w, x_lo + (k + 1) w); the last one may be shorter
  double min_thickness = 0.0;  // pair cutoff + skin: thinner slabs would need ghosts from non-adjacent ranks
  bool periodic_x = false;     // the first and last slab are neighbours across the x faces
};

class SlabDecomposition {
 public:
  // Equal column counts per slab (as equal as the column grid and the thickness floor allow).
  static SlabDecomposition uniform(const SlabGeometry& g, int ranks);
  // cuts[r] is the first column of slab r + 1: strictly increasing, in (0, columns); ranks = cuts.size() + 1.
  static SlabDecomposition from_cuts(const SlabGeometry& g, std::vector<int> cuts);

  // The most slabs of whole columns, each at least min_thickness thick, that fit into `length` (at least 1).
  static int max_ranks(double length, double min_thickness, double column_width);
  // Number of columns [x_lo + k w) needed to cover `length` (floating-point noise in length / w ignored).
  static int column_count(double length, double column_width);

  // Rank whose slab [lo, hi) holds x; x outside the box (and NaN) goes to the nearer end rank (rank 0 for
  // NaN).
  int owner(double x) const;
  // Column holding x, clamped to [0, columns) like owner(); consistent with column_edge() at exact edges.
  int column_of(double x) const;
  double lo(int rank) const { return column_edge(bounds_[rank]); }
  double hi(int rank) const { return column_edge(bounds_[rank + 1]); }
  double thickness(int rank) const { return hi(rank) - lo(rank); }
  int first_column(int rank) const { return bounds_[rank]; }
  int end_column(int rank) const { return bounds_[rank + 1]; }  // one past the slab's last column
  // Adjacent rank across the lower / upper x face; -1 at a closed end. With periodic x the ends wrap (a
  // single rank is then its own neighbour on both sides, two ranks are each other's neighbour on both sides).
  int left(int rank) const;
  int right(int rank) const;

  int ranks() const { return static_cast<int>(bounds_.size()) - 1; }
  int columns() const { return bounds_.back(); }
  // x_lo + k w, except that edge `columns()` is exactly x_hi.
  double column_edge(int k) const;
  std::vector<int> cuts() const { return {bounds_.begin() + 1, bounds_.end() - 1}; }
  const SlabGeometry& geometry() const { return geo_; }
  int max_ranks() const;  // max_ranks() of this geometry

  // Fewest whole columns a slab needs to reach min_thickness: interior slabs, and the last slab, which holds
  // the short end column. Feed these to the load balancer so its cuts always pass from_cuts().
  int min_columns_per_slab() const { return min_columns_; }
  int min_columns_last_slab() const { return min_columns_last_; }

 private:
  explicit SlabDecomposition(const SlabGeometry& g);  // one slab; validates the geometry
  void set_bounds(std::vector<int> bounds);  // validates: strictly increasing, every slab thick enough
  std::string too_many_ranks_message(int ranks) const;

  SlabGeometry geo_;
  std::vector<int> bounds_;  // ranks + 1 column indices: 0, cuts..., columns
  int min_columns_ = 1;
  int min_columns_last_ = 1;
};

}  // namespace sid
