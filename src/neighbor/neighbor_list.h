#pragma once
// Verlet half list in deterministic order, with per-pair contact history that survives rebuilds.
//
// Rows follow the ordering key (cell of the binned position, global id). A row holds the partners with a
// larger key, ascending. Processing rows in order therefore adds every contribution to a particle in
// ascending key of its partner, whatever the rank count. Pairs of two ghosts, two frozen particles, or
// involving a mover are left out (movers are handled by MoverContacts).
#include <cassert>
#include <cstdint>
#include <vector>

#include "core/domain.h"
#include "core/particle_store.h"
#include "neighbor/cell_grid.h"
#include "physics/contact_law.h"

namespace sid {

// Identity of a contact independent of storage, rank and periodic wrapping: the ordered global ids. The
// periodic lengths exceed twice the interaction range, so a pair interacts through one image at most.
struct PairKey {
  std::int64_t lo, hi;
  auto operator<=>(const PairKey&) const = default;
};

// A history with the number of the last force pass in which its contact touched (mover contacts).
struct TrackedHistory {
  ContactHistory h;
  std::uint32_t last_pass = 0;
};

// The shift code of an entry: partner image code b seen from row grain a, one base-3 digit per axis
// (0 none, 1 one period up, 2 one period down). A listed pair holds an owned grain (code 0), so each
// difference is -1, 0 or +1.
inline std::uint32_t image_shift_code(const ImageCode& a, const ImageCode& b) {
  std::uint32_t code = 0;
  for (int ax = 2; ax >= 0; --ax) code = 3 * code + static_cast<std::uint32_t>((b[ax] - a[ax] + 3) % 3);
  return code;
}

// Per shift code, the offset (x, y, z, 0) that places the partner at its image in the row grain's frame.
struct ImageShifts {
  alignas(32) double offset[32][4] = {};
  explicit ImageShifts(const Domain& d) {
    for (int code = 0; code < 27; ++code)
      for (int ax = 0, c = code; ax < 3; ++ax, c /= 3)
        offset[code][ax] = c % 3 == 0 ? 0.0 : c % 3 == 1 ? d.length(ax) : -d.length(ax);
  }
};

class NeighborList {
 public:
  // Rows and entries.
  std::vector<std::int32_t> row_particle;  // particle of each row
  std::vector<std::int32_t> row_start;     // CSR offsets, rows + 1
  // One entry per listed pair: its second particle and its history slot side by side, so the force pass's
  // scan of the partners also brings the slots of the pairs it keeps into cache.
  struct Entry {
    // The top bit is set when the partner has the lower global id, so the force loop orients the canonical
    // contact without loading ids.
    std::uint32_t partner;
    std::uint32_t slot;  // index into histories, or kNoSlot
  };
  std::vector<Entry> entries;
  std::size_t longest_row = 0;  // entries of the longest row (sizes the force pass's candidate window)
  // Every listed grain has this radius and mass (a monodisperse bed): the force pass then need not gather
  // them per pair. Radius and mass do not change between builds (they are copied into ghosts at a build).
  bool same_grains = false;
  double grain_radius = 0, grain_mass = 0;
  double min_radius = 0;  // of the listed grains
  static constexpr std::uint32_t kLowerId = 0x80000000u;
  // Bits 26-30: the periodic image under which the row grain sees its partner (their image codes differ;
  // fixed between builds), so the force pass's scan places the partner without loading the codes. The code
  // is sum over axes of 3^a * (img_partner - img_row mod 3); 0 is no image (image_shift_code()).
  static constexpr int kShiftShift = 26;
  static constexpr std::uint32_t kShiftMask = 0x7c000000u;
  static constexpr std::uint32_t kIndexMask = 0x03ffffffu;  // the partner's index: at most 2^26 per rank
  std::int32_t partner_index(std::size_t k) const {
    return static_cast<std::int32_t>(entries[k].partner & kIndexMask);
  }
  // Contact history lives in compact slots: only pairs that have touched since the last build own one, so an
  // entry holds a 4-byte slot instead of a 48-byte history (the 100k-particle bed no longer spills from L3).
  static constexpr std::uint32_t kNoSlot = 0xffffffffu;
  std::vector<ContactHistory> histories;  // oriented from the lower to the higher global id
  // Per slot: number of the last force pass in which the pair touched (a rebuild that carries a history
  // counts as that pass), so separation needs no per-step clearing. HistoryMode::kContact treats a slot
  // not touched at the previous pass as a new contact (its springs start from zero); kLiggghts keeps it.
  std::vector<std::uint32_t> touched_pass;
  std::uint32_t pass = 1;  // incremented by every force pass
  // A slot per entry, reserved at build: the force loop never reallocates; unused pages stay untouched.
  void reserve_slots() {
    histories.reserve(entries.size());
    touched_pass.reserve(entries.size());
  }
  // A bump into the reserved slots.
  std::uint32_t new_slot(const ContactHistory& h) {
    assert(histories.size() < histories.capacity() && touched_pass.size() < touched_pass.capacity());
    histories.push_back(h);
    touched_pass.push_back(0);
    return static_cast<std::uint32_t>(histories.size() - 1);
  }

  // Binning of the last build (also used to find movers' partners).
  CellGrid grid;
  double skin = 0;
  std::vector<std::int32_t> cell_start;  // into `binned`, size cells + 1
  std::vector<std::int32_t> binned;      // particle indices sorted by (cell, id)

  // Builds the list for all non-mover particles of `s` (owned and ghost). `skin` widens the pair cutoff.
  // Saved histories are carried over by PairKey: kContact into every listed pair (a saved pair touched at
  // the last pass), kLiggghts only into pairs touching at the build positions (LIGGGHTS 3.8.0's rule).
  void build(const ParticleStore& s, const Domain& d, const CellGrid& g, double skin, HistoryMode mode);
  // Saves, by PairKey, the histories a rebuild may carry (call before the store is reordered): kContact
  // those touching at the last pass, kLiggghts every history held (touched since the last build or carried).
  void save_histories(const ParticleStore& s, HistoryMode mode);
  // The saved histories between save_histories() and build() (migration adds those of arriving particles).
  std::vector<std::pair<PairKey, ContactHistory>>& saved() { return saved_; }
  std::size_t pairs() const { return entries.size(); }
  // Identity of entry k of row r.
  PairKey key(const ParticleStore& s, std::size_t r, std::size_t k) const;
  // Restart: gives every entry whose key `find` knows that history; `touched` marks it as touching at the
  // last pass. Call right after build() with nothing saved.
  template <class Lookup>
  void restore_histories(const ParticleStore& s, const Lookup& find) {
    for (std::size_t r = 0; r + 1 < row_start.size(); ++r)
      for (std::int32_t k = row_start[r]; k < row_start[r + 1]; ++k) {
        bool touched = false;
        ContactHistory h;
        if (!find(key(s, r, k), h, touched)) continue;
        entries[k].slot = new_slot(h);
        touched_pass[entries[k].slot] = touched ? pass : 0;
      }
  }
  // A candidate of the force pass: its entry index, its row grain and a copy of the entry (whose shift code
  // says whether it is an image pair), so the pass's gather does not wait on reloading it.
  struct Candidate {
    std::uint32_t entry;
    std::int32_t row;
    Entry pair;
  };
  // Work array of the force loop (kept to avoid reallocation every step).
  std::vector<Candidate> scratch_candidates;

 private:
  // build()'s last phase: the saved histories into the new entries (pos: the binned image positions).
  void carry_histories(const ParticleStore& s, const std::vector<Vec3>& pos, HistoryMode mode);
  std::vector<std::pair<PairKey, ContactHistory>> saved_;
};

}  // namespace sid
