#pragma once
// Collective writes of a checkpoint's row datasets ({total, width}, chunked, Fletcher32) in pieces of whole
// chunks, the same global rows on every rank. HDF5 holds the filtered chunks of one collective write at
// once: a column of pair histories written whole (56 MB at 589k grains) cost as much again inside HDF5.
#include <hdf5.h>

#include <cstddef>
#include <vector>

namespace sid {

class RowWriter {
 public:
  // Creates dataset `name` of `group`; this rank gives rows [offset, offset + rows) of the `total`.
  RowWriter(hid_t group, const char* name, hid_t type, hsize_t width, hsize_t rows, hsize_t offset,
            hsize_t total);
  RowWriter(const RowWriter&) = delete;
  RowWriter& operator=(const RowWriter&) = delete;
  ~RowWriter();
  // This rank's next n rows, `width` scalars of `type` each. A piece is written (collectively) once this
  // rank's part of it is complete, so no two writers may be fed in one pass.
  void append(const void* data, hsize_t n = 1);
  // Collective: writes the pieces left (every rank writes every piece, an empty part where it has no rows).
  void finish();

 private:
  hsize_t first(hsize_t piece) const;      // this rank's rows before `piece`
  hsize_t local_end(hsize_t piece) const;  // this rank's rows up to the end of `piece`
  void write_piece(const void* data);  // this rank's part of the current piece (from `data`), then the next
  hid_t dataset_ = -1, type_;
  const char* name_;
  hsize_t width_, rows_, offset_, total_, piece_rows_ = 1, pieces_ = 0;
  std::size_t row_bytes_;
  hsize_t piece_ = 0, done_ = 0;    // the piece being filled; this rank's rows given so far
  std::vector<unsigned char> buf_;  // the current piece's rows given so far, unless written straight
};

// This rank's rows in one block of memory.
void write_rows(hid_t group, const char* name, hid_t type, const void* data, hsize_t rows, hsize_t width,
                hsize_t offset, hsize_t total);

}  // namespace sid
