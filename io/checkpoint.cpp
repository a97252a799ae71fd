#include "io/checkpoint.h"

#include <hdf5.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <numeric>
#include <type_traits>

#include "core/particle_fields.h"
#include "io/checkpoint_rows.h"

namespace sid {

namespace {

// 2: pair keys are ids alone (1 also stored a periodic image code, which is ignored), mover touch flags.
// 3: the metadata attributes again as a checksummed dataset (`metadata`), compared on read.
// 4: wall histories as rows of the grains touching a wall (`wall_contacts`), not particles/wall_history (one
//    entry per wall for every grain, 144 B per grain in the channel, nearly all zero).
constexpr int kFormatVersion = 4;
constexpr int kOldestReadable = 1;
constexpr const char* kFormat = "sid-checkpoint";

// RAII for HDF5 handles (closing order matters less than never leaking them on an exception).
struct H {
  hid_t id = -1;
  herr_t (*close)(hid_t) = nullptr;
  H(hid_t i, herr_t (*c)(hid_t)) : id(i), close(c) {}
  H(const H&) = delete;
  H& operator=(const H&) = delete;
  ~H() {
    if (id >= 0 && close) close(id);
  }
  operator hid_t() const { return id; }
};

void need(herr_t e, const std::string& what) {
  if (e < 0) throw CheckpointError("HDF5 error: " + what);
}
hid_t need_id(hid_t h, const std::string& what) {
  if (h < 0) throw CheckpointError("HDF5 error: " + what);
  return h;
}

template <class T>
void attr(hid_t obj, const char* name, hid_t type, const T& v) {
  H sp(H5Screate(H5S_SCALAR), H5Sclose);
  H a(need_id(H5Acreate2(obj, name, type, sp, H5P_DEFAULT, H5P_DEFAULT), name), H5Aclose);
  need(H5Awrite(a, type, &v), name);
}
void vec_attr(hid_t obj, const char* name, const Vec3& v) {
  const hsize_t three = 3;
  const double a[3] = {v[0], v[1], v[2]};
  H sp(H5Screate_simple(1, &three, nullptr), H5Sclose);
  H at(need_id(H5Acreate2(obj, name, H5T_NATIVE_DOUBLE, sp, H5P_DEFAULT, H5P_DEFAULT), name), H5Aclose);
  need(H5Awrite(at, H5T_NATIVE_DOUBLE, a), name);
}
Vec3 read_vec_attr(hid_t obj, const char* name, const std::string& path) {
  if (H5Aexists(obj, name) <= 0)
    throw CheckpointError(path + ": attribute " + std::string(name) + " is missing");
  H at(H5Aopen(obj, name, H5P_DEFAULT), H5Aclose);
  double a[3] = {0, 0, 0};
  if (at < 0 || H5Aread(at, H5T_NATIVE_DOUBLE, a) < 0)
    throw CheckpointError(path + ": attribute " + std::string(name) + " unreadable");
  return Vec3(a[0], a[1], a[2]);
}
void string_attr(hid_t obj, const char* name, const std::string& value) {
  H t(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(t, std::max<std::size_t>(1, value.size()));
  H sp(H5Screate(H5S_SCALAR), H5Sclose);
  H a(need_id(H5Acreate2(obj, name, t, sp, H5P_DEFAULT, H5P_DEFAULT), name), H5Aclose);
  need(H5Awrite(a, t, value.empty() ? "" : value.data()), name);
}

template <class T>
std::vector<T> read_all(hid_t group, const char* name, hid_t type, hsize_t rows, hsize_t width,
                        const std::string& path) {
  std::vector<T> out(rows * width);
  const hid_t d = H5Dopen2(group, name, H5P_DEFAULT);
  if (d < 0)
    throw CheckpointError(path + ": dataset " + name + " is missing (not a complete sid checkpoint)");
  H dh(d, H5Dclose);
  H fs(H5Dget_space(d), H5Sclose);
  hsize_t dims[2] = {0, 0};
  if (H5Sget_simple_extent_ndims(fs) != 2 || H5Sget_simple_extent_dims(fs, dims, nullptr) < 0 ||
      dims[0] != rows || dims[1] != width)
    throw CheckpointError(path + ": dataset " + std::string(name) + " has the wrong shape");
  if (rows == 0) return out;
  if (H5Dread(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) < 0)
    throw CheckpointError(path + ": dataset " + std::string(name) +
                          " fails its checksum or cannot be read: the file is corrupt");
  return out;
}

template <class T>
T read_attr(hid_t obj, const char* name, hid_t type, const std::string& path) {
  if (H5Aexists(obj, name) <= 0)
    throw CheckpointError(path + ": attribute " + std::string(name) + " is missing");
  H a(H5Aopen(obj, name, H5P_DEFAULT), H5Aclose);
  T v{};
  if (a < 0 || H5Aread(a, type, &v) < 0)
    throw CheckpointError(path + ": attribute " + std::string(name) + " unreadable");
  return v;
}
std::string read_string_attr(hid_t obj, const char* name, const std::string& path) {
  if (H5Aexists(obj, name) <= 0) return {};
  H a(H5Aopen(obj, name, H5P_DEFAULT), H5Aclose);
  H t(H5Aget_type(a), H5Tclose);
  const std::size_t n = H5Tget_size(t);
  std::string s(n, '\0');
  H mt(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(mt, n);
  if (H5Aread(a, mt, s.data()) < 0)
    throw CheckpointError(path + ": attribute " + std::string(name) + " unreadable");
  while (!s.empty() && s.back() == '\0') s.pop_back();
  return s;
}

// The HDF5 type of a field scalar (core/particle_fields.h EntryScalars).
template <class T>
hid_t h5_type() {
  if constexpr (std::is_same_v<T, double>)
    return H5T_NATIVE_DOUBLE;
  else if constexpr (std::is_same_v<T, std::int64_t>)
    return H5T_NATIVE_INT64;
  else if constexpr (std::is_same_v<T, std::int32_t>)
    return H5T_NATIVE_INT32;
  else if constexpr (std::is_same_v<T, std::uint8_t>)
    return H5T_NATIVE_UINT8;
  else if constexpr (std::is_same_v<T, std::int8_t>)
    return H5T_NATIVE_INT8;
  else
    static_assert(sizeof(T) == 0, "no HDF5 type for this field scalar");
}
// A history as its 6 scalars in file order: xi, then Mh.
std::array<double, 6> flat(const ContactHistory& h) {
  return {h.xi[0], h.xi[1], h.xi[2], h.Mh[0], h.Mh[1], h.Mh[2]};
}
std::vector<ContactHistory> unflat_h(const std::vector<double>& o) {
  std::vector<ContactHistory> v(o.size() / 6);
  for (std::size_t i = 0; i < v.size(); ++i) {
    v[i].xi = Vec3(o[6 * i], o[6 * i + 1], o[6 * i + 2]);
    v[i].Mh = Vec3(o[6 * i + 3], o[6 * i + 4], o[6 * i + 5]);
  }
  return v;
}

// Offset of this rank's rows and the total, for n local rows.
void layout(MPI_Comm comm, hsize_t n, hsize_t& offset, hsize_t& total) {
  unsigned long long mine = n, off = 0, tot = 0;
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  MPI_Exscan(&mine, &off, 1, MPI_UNSIGNED_LONG_LONG, MPI_SUM, comm);
  if (rank == 0) off = 0;
  MPI_Allreduce(&mine, &tot, 1, MPI_UNSIGNED_LONG_LONG, MPI_SUM, comm);
  offset = off;
  total = tot;
}

struct Silence {  // HDF5 prints its error stack by default; our messages say what went wrong
  H5E_auto2_t f = nullptr;
  void* data = nullptr;
  Silence() {
    H5Eget_auto2(H5E_DEFAULT, &f, &data);
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  }
  ~Silence() { H5Eset_auto2(H5E_DEFAULT, f, data); }
};

// The attributes a resume trusts (counts, box, step, time, counters, configuration, RNG) as one text, hex
// floats for exactness. Stored again as a Fletcher32 dataset: an attribute edited by hand, or flipped on
// disk, no longer matches it.
struct MetaScalars {
  int version = kFormatVersion;  // format 4 added the wall contact count
  std::uint64_t particles = 0, pairs = 0, movers = 0, extra_bytes = 0, wall_contacts = 0;
  int walls = 0;
  Vec3 box_lo, box_hi;
  std::uint64_t step = 0;
  double time = 0;
  std::uint64_t rebuilds = 0, lost = 0, movers_removed = 0, stale_springs = 0;
  std::string config, rng;
};

std::string metadata_record(const MetaScalars& m) {
  char buf[512];
  auto u = [](std::uint64_t v) { return static_cast<unsigned long long>(v); };
  std::snprintf(
      buf, sizeof buf,
      "particles %llu\npairs %llu\nmover_contacts %llu\nextra_bytes %llu\nwalls %d\nbox_lo %a %a %a\n"
      "box_hi %a %a %a\nstep %llu\ntime %a\nrebuilds %llu\nlost %llu\nmovers_removed %llu\n"
      "stale_springs %llu\n",
      u(m.particles), u(m.pairs), u(m.movers), u(m.extra_bytes), m.walls, m.box_lo.x(), m.box_lo.y(),
      m.box_lo.z(), m.box_hi.x(), m.box_hi.y(), m.box_hi.z(), u(m.step), m.time, u(m.rebuilds), u(m.lost),
      u(m.movers_removed), u(m.stale_springs));
  const std::string walls = m.version >= 4 ? "wall_contacts " + std::to_string(m.wall_contacts) + "\n" : "";
  return std::string(buf) + walls + "rng_state " + m.rng + "\nconfig\n" + m.config;
}

// One column at a time, streamed in pieces (io/checkpoint_rows.h) from one pass over the source each: a
// settled bed holds about 2 pair records per grain, and a whole column of histories was 48 B per pair.
// Returns this rank's record count.
std::uint64_t write_pair_records(hid_t f, const char* name, const PairSource& each, MPI_Comm comm) {
  hsize_t np = 0;
  each([&](const PairRecord&) { ++np; });
  hsize_t off = 0, total = 0;
  layout(comm, np, off, total);
  H g(H5Gcreate2(f, name, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
  const auto column = [&](const char* dataset, hid_t type, hsize_t width, auto&& row_of) {
    RowWriter w(g, dataset, type, width, np, off, total);
    each([&](const PairRecord& p) {
      const auto row = row_of(p);
      w.append(&row);
    });
    w.finish();
  };
  column("lo", H5T_NATIVE_INT64, 1, [](const PairRecord& p) { return p.key.lo; });
  column("hi", H5T_NATIVE_INT64, 1, [](const PairRecord& p) { return p.key.hi; });
  column("touched", H5T_NATIVE_UINT8, 1,
         [](const PairRecord& p) { return static_cast<std::uint8_t>(p.touched ? 1 : 0); });
  column("history", H5T_NATIVE_DOUBLE, 6, [](const PairRecord& p) { return flat(p.h); });
  attr(f, name, H5T_NATIVE_UINT64, static_cast<std::uint64_t>(total));
  return np;
}

// The wall histories that are not zero, one row each: the particle's row in particles/, the wall, xi and Mh.
// Returns the total over the ranks.
std::uint64_t write_wall_contacts(hid_t f, const WallHistoryTable& table, std::size_t n_owned,
                                  hsize_t first_row, MPI_Comm comm) {
  const auto each = [&](auto&& visit) {
    table.for_each_held([&](std::size_t i, int k, const ContactHistory& h) {
      if (i < n_owned) visit(i, k, h);
    });
  };
  hsize_t nw = 0;
  each([&](std::size_t, int, const ContactHistory&) { ++nw; });
  hsize_t off = 0, total = 0;
  layout(comm, nw, off, total);
  H g(H5Gcreate2(f, "wall_contacts", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
  const auto column = [&](const char* dataset, hid_t type, hsize_t width, auto&& row_of) {
    RowWriter w(g, dataset, type, width, nw, off, total);
    each([&](std::size_t i, int k, const ContactHistory& h) {
      const auto row = row_of(i, k, h);
      w.append(&row);
    });
    w.finish();
  };
  column("particle", H5T_NATIVE_INT64, 1,
         [&](std::size_t i, int, const ContactHistory&) { return static_cast<std::int64_t>(first_row + i); });
  column("wall", H5T_NATIVE_UINT8, 1,
         [](std::size_t, int k, const ContactHistory&) { return static_cast<std::uint8_t>(k); });
  column("history", H5T_NATIVE_DOUBLE, 6, [](std::size_t, int, const ContactHistory& h) { return flat(h); });
  attr(f, "wall_contacts", H5T_NATIVE_UINT64, static_cast<std::uint64_t>(total));
  return total;
}

// Formats 4 on: the rows write_wall_contacts made, into the table of the n particles read.
void read_wall_contacts(hid_t f, WallHistoryTable& table, std::uint64_t n, const std::string& path) {
  const auto nw = read_attr<std::uint64_t>(f, "wall_contacts", H5T_NATIVE_UINT64, path);
  H g(H5Gopen2(f, "wall_contacts", H5P_DEFAULT), H5Gclose);
  if (g < 0) throw CheckpointError(path + ": group wall_contacts is missing");
  const auto row = read_all<std::int64_t>(g, "particle", H5T_NATIVE_INT64, nw, 1, path);
  const auto wall = read_all<std::uint8_t>(g, "wall", H5T_NATIVE_UINT8, nw, 1, path);
  const auto h = unflat_h(read_all<double>(g, "history", H5T_NATIVE_DOUBLE, nw, 6, path));
  for (std::size_t k = 0; k < nw; ++k) {
    if (row[k] < 0 || static_cast<std::uint64_t>(row[k]) >= n || wall[k] >= table.n_walls())
      throw CheckpointError(path + ": wall_contacts row " + std::to_string(k) + " names no particle or wall");
    table.set(static_cast<std::size_t>(row[k]), wall[k], h[k]);
  }
}

// Formats 1 to 3: one entry per wall for every particle (one zero entry each without walls).
void read_dense_wall_history(hid_t particles, WallHistoryTable& table, std::uint64_t n,
                             const std::string& path) {
  const int nw = table.n_walls();
  const auto h = unflat_h(read_all<double>(particles, "wall_history", H5T_NATIVE_DOUBLE, n,
                                           6 * static_cast<hsize_t>(std::max(nw, 1)), path));
  for (std::size_t i = 0; i < n; ++i)
    for (int k = 0; k < nw; ++k) table.set(i, k, h[i * nw + k]);
}

PairSource records_of(const std::vector<PairRecord>& recs) {
  return [&recs](const PairVisitor& visit) {
    for (const PairRecord& p : recs) visit(p);
  };
}

}  // namespace

void write_checkpoint(const std::string& path, const CheckpointSource& src, const CheckpointMeta& meta,
                      MPI_Comm comm) {
  const ParticleFields& particles = src.particles;
  const RestartState& st = src.rest;
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  const std::string tmp = path + ".tmp";
  {
    H fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
    H5Pset_fapl_mpio(fapl, comm, MPI_INFO_NULL);
    H f(need_id(H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl), "creating " + tmp), H5Fclose);
    const hsize_t n = src.n_owned;
    hsize_t off = 0, total = 0;
    layout(comm, n, off, total);
    {
      H g(H5Gcreate2(f, "particles", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
      for_each_field_with<kCheckpoint>(particles, [&](const auto& field, const auto& v) {
        using F = std::remove_cvref_t<decltype(field)>;
        write_rows(g, field.name, h5_type<typename F::scalar_type>(), v.data(), n, F::scalars, off, total);
      });
    }
    const std::uint64_t n_wall_contacts = write_wall_contacts(f, particles.wall_history, n, off, comm);
    const std::uint64_t n_pairs = write_pair_records(f, "pairs", src.pairs, comm);
    write_pair_records(f, "mover_contacts", records_of(st.movers), comm);
    layout(comm, n, off, total);
    string_attr(f, "format", kFormat);
    attr(f, "format_version", H5T_NATIVE_INT, kFormatVersion);
    string_attr(f, "sid_version", "0.1.0");
    // Counters that each rank keeps for its own grains are stored as their totals (restore gives them to rank
    // 0).
    MetaScalars m;
    m.particles = total, m.walls = particles.n_walls, m.box_lo = st.box_lo, m.box_hi = st.box_hi;
    m.step = st.step, m.time = st.time, m.rebuilds = st.rebuilds;
    std::uint64_t sums[5] = {st.lost, st.movers_removed, st.stale_springs, n_pairs, st.movers.size()};
    MPI_Allreduce(MPI_IN_PLACE, sums, 5, MPI_UINT64_T, MPI_SUM, comm);
    m.lost = sums[0], m.movers_removed = sums[1], m.stale_springs = sums[2], m.pairs = sums[3],
    m.movers = sums[4];
    m.config = meta.config_text, m.rng = meta.rng_state, m.wall_contacts = n_wall_contacts;
    attr(f, "particles", H5T_NATIVE_UINT64, m.particles);
    attr(f, "walls", H5T_NATIVE_INT, m.walls);
    vec_attr(f, "box_lo", m.box_lo);
    vec_attr(f, "box_hi", m.box_hi);
    attr(f, "step", H5T_NATIVE_UINT64, m.step);
    attr(f, "time", H5T_NATIVE_DOUBLE, m.time);
    attr(f, "rebuilds", H5T_NATIVE_UINT64, m.rebuilds);
    attr(f, "lost", H5T_NATIVE_UINT64, m.lost);
    attr(f, "movers_removed", H5T_NATIVE_UINT64, m.movers_removed);
    attr(f, "stale_springs", H5T_NATIVE_UINT64, m.stale_springs);
    string_attr(f, "config", meta.config_text);
    string_attr(f, "rng_state", meta.rng_state);
    // The command's state (a runner with its stages: detectors of a sensor grid can be megabytes) as a
    // checksummed dataset; attributes are limited to 64 kB. Rank 0's text: only it holds the detectors.
    std::string extra = meta.extra_json;
    unsigned long long n_extra = extra.size();
    MPI_Bcast(&n_extra, 1, MPI_UNSIGNED_LONG_LONG, 0, comm);
    extra.resize(n_extra);
    MPI_Bcast(extra.data(), static_cast<int>(n_extra), MPI_CHAR, 0, comm);
    attr(f, "extra_bytes", H5T_NATIVE_UINT64, static_cast<std::uint64_t>(n_extra));
    write_rows(f, "extra", H5T_NATIVE_CHAR, extra.data(), rank == 0 ? n_extra : 0, 1, 0, n_extra);
    {
      m.extra_bytes = n_extra;
      const std::string rec = metadata_record(m);
      attr(f, "metadata_bytes", H5T_NATIVE_UINT64, static_cast<std::uint64_t>(rec.size()));
      write_rows(f, "metadata", H5T_NATIVE_CHAR, rec.data(), rank == 0 ? rec.size() : 0, 1, 0, rec.size());
    }
    // Everything above is on disk before `complete` exists: a file without it was cut short.
    need(H5Fflush(f, H5F_SCOPE_GLOBAL), "flushing " + tmp);
    attr(f, "complete", H5T_NATIVE_INT, 1);
  }
  MPI_Barrier(comm);  // the file is closed on every rank
  int ok = 1;
  if (rank == 0) ok = std::rename(tmp.c_str(), path.c_str()) == 0;
  MPI_Bcast(&ok, 1, MPI_INT, 0, comm);
  if (!ok) throw CheckpointError(path + ": cannot rename the finished checkpoint into place");
}

std::string checkpoint_problem(const std::string& path) {
  Silence quiet;
  if (!std::filesystem::exists(path)) return "no such file";
  if (H5Fis_hdf5(path.c_str()) <= 0) return "not an HDF5 file (or its header is damaged)";
  const hid_t fid = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (fid < 0) return "cannot be opened as HDF5 (truncated or damaged)";
  H f(fid, H5Fclose);
  if (read_string_attr(f, "format", path) != kFormat) return "not a sid checkpoint";
  if (H5Aexists(f, "complete") <= 0) return "incomplete: the writer stopped before finishing it";
  int complete = 0, version = 0;
  {
    H a(H5Aopen(f, "complete", H5P_DEFAULT), H5Aclose);
    if (a < 0 || H5Aread(a, H5T_NATIVE_INT, &complete) < 0 || complete != 1) return "incomplete";
  }
  {
    H a(H5Aopen(f, "format_version", H5P_DEFAULT), H5Aclose);
    if (a < 0 || H5Aread(a, H5T_NATIVE_INT, &version) < 0) return "no format version";
  }
  if (version < kOldestReadable || version > kFormatVersion)
    return "format version " + std::to_string(version) + " (this sid reads " +
           std::to_string(kOldestReadable) + " to " + std::to_string(kFormatVersion) + ")";
  return {};
}

RestartState read_checkpoint(const std::string& path, MPI_Comm comm, CheckpointMeta* meta) {
  // Every rank validates the same file the same way, so they throw together.
  const std::string problem = checkpoint_problem(path);
  if (!problem.empty()) throw CheckpointError(path + ": refused: " + problem);
  Silence quiet;
  H fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
  H5Pset_fapl_mpio(fapl, comm, MPI_INFO_NULL);
  const hid_t fid = H5Fopen(path.c_str(), H5F_ACC_RDONLY, fapl);
  if (fid < 0) throw CheckpointError(path + ": refused: cannot be opened");
  H f(fid, H5Fclose);
  RestartState st;
  const auto n = read_attr<std::uint64_t>(f, "particles", H5T_NATIVE_UINT64, path);
  st.n_walls = read_attr<int>(f, "walls", H5T_NATIVE_INT, path);
  st.box_lo = read_vec_attr(f, "box_lo", path);
  st.box_hi = read_vec_attr(f, "box_hi", path);
  st.step = read_attr<std::uint64_t>(f, "step", H5T_NATIVE_UINT64, path);
  st.time = read_attr<double>(f, "time", H5T_NATIVE_DOUBLE, path);
  st.rebuilds = read_attr<std::uint64_t>(f, "rebuilds", H5T_NATIVE_UINT64, path);
  st.lost = read_attr<std::uint64_t>(f, "lost", H5T_NATIVE_UINT64, path);
  st.movers_removed = read_attr<std::uint64_t>(f, "movers_removed", H5T_NATIVE_UINT64, path);
  const int version = read_attr<int>(f, "format_version", H5T_NATIVE_INT, path);
  if (version >= 2) st.stale_springs = read_attr<std::uint64_t>(f, "stale_springs", H5T_NATIVE_UINT64, path);
  // Read errors are collected so that every rank reports the same outcome.
  std::string error;
  try {
    H g(H5Gopen2(f, "particles", H5P_DEFAULT), H5Gclose);
    if (g < 0) throw CheckpointError(path + ": group particles is missing");
    for_each_field_with<kCheckpoint>(st, [&](const auto& field, auto& v) {
      using F = std::remove_cvref_t<decltype(field)>;
      const auto flat = read_all<typename F::scalar_type>(g, field.name, h5_type<typename F::scalar_type>(),
                                                          n, F::scalars, path);
      v.resize(n);
      if (n > 0) std::memcpy(static_cast<void*>(v.data()), flat.data(), flat.size() * sizeof(flat[0]));
    });
    st.wall_history.reset(st.n_walls, n);
    if (version >= 4)
      read_wall_contacts(f, st.wall_history, n, path);
    else
      read_dense_wall_history(g, st.wall_history, n, path);
    {
      const auto np = read_attr<std::uint64_t>(f, "pairs", H5T_NATIVE_UINT64, path);
      H p(H5Gopen2(f, "pairs", H5P_DEFAULT), H5Gclose);
      if (p < 0) throw CheckpointError(path + ": group pairs is missing");
      const auto lo = read_all<std::int64_t>(p, "lo", H5T_NATIVE_INT64, np, 1, path);
      const auto hi = read_all<std::int64_t>(p, "hi", H5T_NATIVE_INT64, np, 1, path);
      const auto touched = read_all<std::uint8_t>(p, "touched", H5T_NATIVE_UINT8, np, 1, path);
      const auto h = unflat_h(read_all<double>(p, "history", H5T_NATIVE_DOUBLE, np, 6, path));
      st.pairs.resize(np);
      for (std::size_t k = 0; k < np; ++k) st.pairs[k] = PairRecord{{lo[k], hi[k]}, h[k], touched[k] != 0};
    }
    {
      const auto nm = read_attr<std::uint64_t>(f, "mover_contacts", H5T_NATIVE_UINT64, path);
      H p(H5Gopen2(f, "mover_contacts", H5P_DEFAULT), H5Gclose);
      if (p < 0) throw CheckpointError(path + ": group mover_contacts is missing");
      const auto lo = read_all<std::int64_t>(p, "lo", H5T_NATIVE_INT64, nm, 1, path);
      const auto hi = read_all<std::int64_t>(p, "hi", H5T_NATIVE_INT64, nm, 1, path);
      // Format 1 had no mover touch flags; its mover contacts were all kept (touching).
      const auto touched = version >= 2 ? read_all<std::uint8_t>(p, "touched", H5T_NATIVE_UINT8, nm, 1, path)
                                        : std::vector<std::uint8_t>(nm, 1);
      const auto h = unflat_h(read_all<double>(p, "history", H5T_NATIVE_DOUBLE, nm, 6, path));
      for (std::size_t k = 0; k < nm; ++k)
        st.movers.push_back(PairRecord{{lo[k], hi[k]}, h[k], touched[k] != 0});
    }
    if (version >= 3) {
      const std::string config = read_string_attr(f, "config", path),
                        rng = read_string_attr(f, "rng_state", path);
      const auto nb = read_attr<std::uint64_t>(f, "metadata_bytes", H5T_NATIVE_UINT64, path);
      const auto bytes = read_all<char>(f, "metadata", H5T_NATIVE_CHAR, nb, 1, path);
      MetaScalars m;
      m.version = version;
      if (version >= 4)
        m.wall_contacts = read_attr<std::uint64_t>(f, "wall_contacts", H5T_NATIVE_UINT64, path);
      m.particles = n, m.walls = st.n_walls, m.box_lo = st.box_lo, m.box_hi = st.box_hi, m.step = st.step;
      m.time = st.time, m.rebuilds = st.rebuilds, m.lost = st.lost, m.movers_removed = st.movers_removed;
      m.stale_springs = st.stale_springs, m.config = config, m.rng = rng;
      m.pairs = read_attr<std::uint64_t>(f, "pairs", H5T_NATIVE_UINT64, path);
      m.movers = read_attr<std::uint64_t>(f, "mover_contacts", H5T_NATIVE_UINT64, path);
      m.extra_bytes = read_attr<std::uint64_t>(f, "extra_bytes", H5T_NATIVE_UINT64, path);
      if (metadata_record(m) != std::string(bytes.begin(), bytes.end()))
        throw CheckpointError(path +
                              ": refused: its attributes (step, time, counters, configuration) differ "
                              "from their checksummed copy: the file was edited or damaged");
    }
    if (meta) {
      meta->config_text = read_string_attr(f, "config", path);
      meta->rng_state = read_string_attr(f, "rng_state", path);
      if (H5Aexists(f, "extra_bytes") > 0) {  // since the runner state: a dataset
        const auto n = read_attr<std::uint64_t>(f, "extra_bytes", H5T_NATIVE_UINT64, path);
        const auto bytes = read_all<char>(f, "extra", H5T_NATIVE_CHAR, n, 1, path);
        meta->extra_json.assign(bytes.begin(), bytes.end());
      } else {
        meta->extra_json = read_string_attr(f, "extra", path);
      }
    }
  } catch (const CheckpointError& e) {
    error = e.what();
  }
  int bad = error.empty() ? 0 : 1;
  MPI_Allreduce(MPI_IN_PLACE, &bad, 1, MPI_INT, MPI_MAX, comm);
  if (bad) throw CheckpointError(error.empty() ? path + ": refused: another rank could not read it" : error);
  return st;
}

std::vector<std::string> list_checkpoints(const std::string& run_dir) {
  namespace fs = std::filesystem;
  std::vector<std::string> out;
  const fs::path dir = fs::path(run_dir) / "checkpoints";
  if (!fs::is_directory(dir)) return out;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("step_", 0) == 0 && e.path().extension() == ".h5") out.push_back(e.path().string());
  }
  std::sort(out.rbegin(), out.rend());  // zero-padded step numbers: newest first
  return out;
}

}  // namespace sid
