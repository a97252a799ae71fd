#include "io/checkpoint_rows.h"

#include <algorithm>
#include <string>

#include "io/checkpoint.h"

namespace sid {

namespace {

constexpr hsize_t kChunkScalars = 65536;       // rows of a chunk: this many scalars over the width
constexpr std::size_t kPieceBytes = 1u << 20;  // a write: whole chunks, about this many bytes

void need(herr_t e, const std::string& what) {
  if (e < 0) throw CheckpointError("HDF5 error: " + what);
}

}  // namespace

RowWriter::RowWriter(hid_t group, const char* name, hid_t type, hsize_t width, hsize_t rows, hsize_t offset,
                     hsize_t total)
    : type_(type),
      name_(name),
      width_(width),
      rows_(rows),
      offset_(offset),
      total_(total),
      row_bytes_(H5Tget_size(type) * width) {
  const hsize_t dims[2] = {total, width};
  const hid_t fs = H5Screate_simple(2, dims, nullptr), dcpl = H5Pcreate(H5P_DATASET_CREATE);
  herr_t e = 0;
  if (total > 0) {
    const hsize_t chunk[2] = {std::min<hsize_t>(total, std::max<hsize_t>(1, kChunkScalars / width)), width};
    e = std::min(H5Pset_chunk(dcpl, 2, chunk), H5Pset_fletcher32(dcpl));  // a flipped bit fails on read
    const hsize_t chunks_per_piece = std::max<std::size_t>(1, kPieceBytes / (chunk[0] * row_bytes_));
    piece_rows_ = chunk[0] * chunks_per_piece;
    pieces_ = (total + piece_rows_ - 1) / piece_rows_;
  }
  if (e >= 0) dataset_ = H5Dcreate2(group, name, type, fs, H5P_DEFAULT, dcpl, H5P_DEFAULT);
  H5Pclose(dcpl);
  H5Sclose(fs);
  need(dataset_ < 0 ? -1 : 0, name);
}

RowWriter::~RowWriter() {
  if (dataset_ >= 0) H5Dclose(dataset_);
}

hsize_t RowWriter::first(hsize_t piece) const {
  return piece == 0 ? 0 : local_end(piece - 1);
}

hsize_t RowWriter::local_end(hsize_t piece) const {
  const hsize_t end = (piece + 1) * piece_rows_;  // global
  return end <= offset_ ? 0 : std::min(rows_, end - offset_);
}

void RowWriter::append(const void* data, hsize_t n) {
  if (done_ + n > rows_) throw CheckpointError(std::string("writing ") + name_ + ": more rows than declared");
  const auto* p = static_cast<const unsigned char*>(data);
  while (n > 0) {
    const hsize_t end = local_end(piece_);
    if (done_ == end) {  // complete, or a piece before this rank's rows
      write_piece(buf_.data());
      continue;
    }
    const hsize_t take = std::min(n, end - done_);
    if (buf_.empty() && take == end - first(piece_)) {
      write_piece(p);  // all of this rank's part of the piece: straight from the caller's rows
    } else {
      if (buf_.empty()) buf_.reserve(std::min(piece_rows_, rows_) * row_bytes_);  // not a doubling vector
      buf_.insert(buf_.end(), p, p + take * row_bytes_);
    }
    done_ += take;
    p += take * row_bytes_;
    n -= take;
  }
}

void RowWriter::finish() {
  if (done_ != rows_) throw CheckpointError(std::string("writing ") + name_ + ": rows missing");
  while (piece_ < pieces_) write_piece(buf_.data());
}

void RowWriter::write_piece(const void* data) {
  const hsize_t n = local_end(piece_) - first(piece_);
  const hsize_t dims[2] = {total_, width_}, start[2] = {offset_ + first(piece_), 0}, count[2] = {n, width_};
  const hid_t fs = H5Screate_simple(2, dims, nullptr), ms = H5Screate_simple(2, count, nullptr);
  if (n > 0) {
    H5Sselect_hyperslab(fs, H5S_SELECT_SET, start, nullptr, count, nullptr);
  } else {
    H5Sselect_none(fs);
    H5Sselect_none(ms);
  }
  const hid_t x = H5Pcreate(H5P_DATASET_XFER);
  H5Pset_dxpl_mpio(x, H5FD_MPIO_COLLECTIVE);  // filtered datasets need collective writes
  const double dummy = 0;                     // HDF5 refuses a null buffer even for an empty selection
  const herr_t e = H5Dwrite(dataset_, type_, ms, fs, x, n > 0 ? data : &dummy);
  H5Pclose(x);
  H5Sclose(ms);
  H5Sclose(fs);
  need(e, std::string("writing ") + name_);
  buf_.clear();
  ++piece_;
}

void write_rows(hid_t group, const char* name, hid_t type, const void* data, hsize_t rows, hsize_t width,
                hsize_t offset, hsize_t total) {
  RowWriter w(group, name, type, width, rows, offset, total);
  if (rows > 0) w.append(data, rows);
  w.finish();
}

}  // namespace sid
