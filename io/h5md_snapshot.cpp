#include "io/h5md_snapshot.h"

#include <hdf5.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <stdexcept>
#include <vector>

namespace sid {

namespace {

void check(herr_t e, const char* what) {
  if (e < 0) throw std::runtime_error(std::string("HDF5 error: ") + what);
}
hid_t checked(hid_t h, const char* what) {
  if (h < 0) throw std::runtime_error(std::string("HDF5 error: ") + what);
  return h;
}

void string_attr(hid_t obj, const char* name, const std::string& value) {
  const hid_t t = H5Tcopy(H5T_C_S1);
  H5Tset_size(t, value.size() + 1);
  const hid_t sp = H5Screate(H5S_SCALAR);
  const hid_t a = checked(H5Acreate2(obj, name, t, sp, H5P_DEFAULT, H5P_DEFAULT), name);
  check(H5Awrite(a, t, value.c_str()), name);
  H5Aclose(a);
  H5Sclose(sp);
  H5Tclose(t);
}

// A dataset of shape {frames = 1, N, width} (or {1, N}) holding this rank's rows at `offset`.
template <class T>
void write_rows(hid_t group, const char* name, hid_t mem_type, const std::vector<T>& local, int width,
                hsize_t offset, hsize_t total, const char* unit, bool time_dependent) {
  const hid_t g =
      time_dependent ? checked(H5Gcreate2(group, name, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), name) : group;
  const char* dname = time_dependent ? "value" : name;
  const int rank = (time_dependent ? 1 : 0) + 1 + (width > 1 ? 1 : 0);
  hsize_t dims[3], start[3], count[3];
  int k = 0;
  if (time_dependent) dims[k] = 1, start[k] = 0, count[k] = 1, ++k;
  dims[k] = total, start[k] = offset, count[k] = local.size() / width, ++k;
  if (width > 1) dims[k] = width, start[k] = 0, count[k] = width, ++k;
  const hid_t fs = H5Screate_simple(rank, dims, nullptr);
  const hid_t d = checked(H5Dcreate2(g, dname, mem_type, fs, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), dname);
  check(H5Sselect_hyperslab(fs, H5S_SELECT_SET, start, nullptr, count, nullptr), "hyperslab");
  const hid_t ms = H5Screate_simple(rank, count, nullptr);
  const hid_t x = H5Pcreate(H5P_DATASET_XFER);
  H5Pset_dxpl_mpio(x, H5FD_MPIO_COLLECTIVE);
  check(H5Dwrite(d, mem_type, ms, fs, x, local.data()), dname);
  if (unit) string_attr(d, "unit", unit);
  H5Pclose(x);
  H5Sclose(ms);
  H5Sclose(fs);
  H5Dclose(d);
  if (time_dependent) H5Gclose(g);
}

template <class T>
void scalar_dataset(hid_t g, const char* name, hid_t type, T value, const char* unit) {
  hsize_t one = 1;
  const hid_t sp = H5Screate_simple(1, &one, nullptr);
  const hid_t d = checked(H5Dcreate2(g, name, type, sp, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), name);
  check(H5Dwrite(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, &value), name);
  if (unit) string_attr(d, "unit", unit);
  H5Dclose(d);
  H5Sclose(sp);
}

}  // namespace

void write_h5md_snapshot(const std::string& path, const Simulation& sim, MPI_Comm comm,
                         const std::string& config_text) {
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  const ParticleStore& s = sim.store();
  std::vector<std::size_t> order(s.n_owned());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return s.id[a] < s.id[b]; });
  const long long n_local = static_cast<long long>(order.size());
  long long offset = 0, total = 0;
  MPI_Exscan(&n_local, &offset, 1, MPI_LONG_LONG, MPI_SUM, comm);
  if (rank == 0) offset = 0;
  MPI_Allreduce(&n_local, &total, 1, MPI_LONG_LONG, MPI_SUM, comm);

  std::vector<double> pos, vel, frc, omg, rad;
  std::vector<long long> ids;
  std::vector<int> species;
  for (std::size_t i : order) {
    for (int c = 0; c < 3; ++c) {
      pos.push_back(s.x[i][c]);
      vel.push_back(s.v[i][c]);
      frc.push_back(s.f[i][c]);
      omg.push_back(s.w[i][c]);
    }
    rad.push_back(s.radius[i]);
    ids.push_back(s.id[i]);
    species.push_back(s.species[i]);
  }
  const std::string tmp = path + ".tmp";
  const hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
  H5Pset_fapl_mpio(fapl, comm, MPI_INFO_NULL);
  const hid_t f = checked(H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl), tmp.c_str());
  H5Pclose(fapl);
  // /h5md: version 1.1, author and creator.
  const hid_t h5md = H5Gcreate2(f, "h5md", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  {
    const int version[2] = {1, 1};
    hsize_t two = 2;
    const hid_t sp = H5Screate_simple(1, &two, nullptr);
    const hid_t a = H5Acreate2(h5md, "version", H5T_NATIVE_INT, sp, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(a, H5T_NATIVE_INT, version);
    H5Aclose(a);
    H5Sclose(sp);
    const hid_t author = H5Gcreate2(h5md, "author", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    string_attr(author, "name", "sid user");
    H5Gclose(author);
    const hid_t creator = H5Gcreate2(h5md, "creator", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    string_attr(creator, "name", "sid");
    string_attr(creator, "version", "0.1.0");
    H5Gclose(creator);
  }
  H5Gclose(h5md);
  const hid_t particles = H5Gcreate2(f, "particles", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  const hid_t all = H5Gcreate2(particles, "all", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  {
    const Domain& d = sim.settings().domain;
    const hid_t box = H5Gcreate2(all, "box", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    const int dim = 3;
    const hid_t sp1 = H5Screate(H5S_SCALAR);
    const hid_t a = H5Acreate2(box, "dimension", H5T_NATIVE_INT, sp1, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(a, H5T_NATIVE_INT, &dim);
    H5Aclose(a);
    H5Sclose(sp1);
    // H5MD boundary attribute: a fixed-length string per axis.
    const char bnd[3][9] = {"", "", ""};
    char b[3][9];
    for (int k = 0; k < 3; ++k) std::snprintf(b[k], 9, "%s", d.periodic[k] ? "periodic" : "none");
    (void)bnd;
    hsize_t three = 3;
    const hid_t t = H5Tcopy(H5T_C_S1);
    H5Tset_size(t, 9);
    const hid_t sp3 = H5Screate_simple(1, &three, nullptr);
    const hid_t ab = H5Acreate2(box, "boundary", t, sp3, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(ab, t, b);
    H5Aclose(ab);
    H5Tclose(t);
    const double edges[3] = {d.length(0), d.length(1), d.length(2)};
    const hid_t de = H5Dcreate2(box, "edges", H5T_NATIVE_DOUBLE, sp3, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    H5Dwrite(de, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, edges);
    string_attr(de, "unit", "m");
    H5Dclose(de);
    const double lo[3] = {d.lo[0], d.lo[1], d.lo[2]};
    const hid_t dl = H5Dcreate2(box, "offset", H5T_NATIVE_DOUBLE, sp3, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    H5Dwrite(dl, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, lo);
    string_attr(dl, "unit", "m");
    H5Dclose(dl);
    H5Sclose(sp3);
    H5Gclose(box);
  }
  const hsize_t off = static_cast<hsize_t>(offset), tot = static_cast<hsize_t>(total);
  write_rows(all, "position", H5T_NATIVE_DOUBLE, pos, 3, off, tot, "m", true);
  write_rows(all, "velocity", H5T_NATIVE_DOUBLE, vel, 3, off, tot, "m s-1", true);
  write_rows(all, "force", H5T_NATIVE_DOUBLE, frc, 3, off, tot, "N", true);
  write_rows(all, "angular_velocity", H5T_NATIVE_DOUBLE, omg, 3, off, tot, "rad s-1", true);
  write_rows(all, "radius", H5T_NATIVE_DOUBLE, rad, 1, off, tot, "m", false);
  write_rows(all, "id", H5T_NATIVE_LLONG, ids, 1, off, tot, nullptr, false);
  write_rows(all, "species", H5T_NATIVE_INT, species, 1, off, tot, nullptr, false);
  // step and time of the single frame, in every time-dependent group.
  for (const char* name : {"position", "velocity", "force", "angular_velocity"}) {
    const hid_t g = H5Gopen2(all, name, H5P_DEFAULT);
    scalar_dataset(g, "step", H5T_NATIVE_LLONG, static_cast<long long>(sim.counters().step), nullptr);
    scalar_dataset(g, "time", H5T_NATIVE_DOUBLE, sim.counters().time, "s");
    H5Gclose(g);
  }
  H5Gclose(all);
  H5Gclose(particles);
  const hid_t params = H5Gcreate2(f, "parameters", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  string_attr(params, "config", config_text);
  string_attr(params, "sid_version", "0.1.0");
  H5Gclose(params);
  check(H5Fclose(f), "close");
  if (rank == 0) {
    std::filesystem::rename(tmp, path);
    // XDMF 2 sidecar for ParaView: a polyvertex cloud with the per-particle arrays as attributes.
    const std::string h5 = std::filesystem::path(path).filename().string();
    std::ofstream x(std::filesystem::path(path).replace_extension(".xdmf2"));
    x.precision(17);  // the frame time in full: ParaView shows and sorts frames by it
    x << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"2.0\">\n <Domain>\n  <Grid Name=\"particles\" "
         "GridType=\"Uniform\">\n"
      << "   <Time Value=\"" << sim.counters().time << "\"/>\n"
      << "   <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << total << "\"/>\n"
      << "   <Geometry GeometryType=\"XYZ\">\n    <DataItem Dimensions=\"1 " << total
      << " 3\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" << h5
      << ":/particles/all/position/value</DataItem>\n   </Geometry>\n";
    for (const char* name : {"velocity", "force", "angular_velocity"})
      x << "   <Attribute Name=\"" << name
        << "\" AttributeType=\"Vector\" Center=\"Node\">\n    <DataItem Dimensions=\"1 " << total
        << " 3\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" << h5 << ":/particles/all/" << name
        << "/value</DataItem>\n   </Attribute>\n";
    x << "   <Attribute Name=\"radius\" AttributeType=\"Scalar\" Center=\"Node\">\n    <DataItem "
         "Dimensions=\""
      << total << "\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" << h5
      << ":/particles/all/radius</DataItem>\n   </Attribute>\n";
    x << "   <Attribute Name=\"id\" AttributeType=\"Scalar\" Center=\"Node\">\n    <DataItem Dimensions=\""
      << total << "\" NumberType=\"Int\" Precision=\"8\" Format=\"HDF\">" << h5
      << ":/particles/all/id</DataItem>\n   </Attribute>\n";
    x << "  </Grid>\n </Domain>\n</Xdmf>\n";
  }
  MPI_Barrier(comm);
}

}  // namespace sid
