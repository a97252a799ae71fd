// The decks' dump pair (io/post_dump.h): a frame written and read back bit for bit, the authors' axes, the
// authors' exact column headers, a LIGGGHTS 3.8.0 file as it writes them, malformed files, and the contacts
// from positions against LIGGGHTS' own pair/gran/local.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/post_dump.h"
#include "sensors/grain_frame.h"

namespace sid {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("sid_post_dump_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

GrainFrame sample_frame() {
  GrainFrame f;
  f.timestep = 1250;
  f.lo = Vec3(0, -0.01, 0);
  f.hi = Vec3(0.2, 0.01, 0.05);
  for (int k = 0; k < 3; ++k) {
    GrainState g;
    g.id = 3 - k;  // unsorted on purpose: written sorted
    g.type = 1 + k % 2;
    g.x = Vec3(0.1 + k / 3.0, -0.2 * k + 1e-17, 0.3);
    g.v = Vec3(1.0 / 7.0, -2.0 / 3.0, k);
    g.f = Vec3(1e-9 / 3.0, 4.0, -0.1);
    g.radius = 1.25e-3;
    g.mass = 2.0453e-5 / 3.0;
    g.stress = {1.0 / 3.0, 2.0 / 3.0, 3.0, 4.0 / 7.0, 5.0 / 11.0, 6.0 / 13.0};
    f.grains.push_back(g);
  }
  std::sort(f.grains.begin(), f.grains.end(), [](auto& a, auto& b) { return a.id < b.id; });
  f.contacts = {{1, 2, 1.0 / 3.0 * 1e-5}, {2, 3, 2.5e-6}};
  f.has_contacts = true;
  return f;
}

void expect_same(const GrainFrame& a, const GrainFrame& b) {
  EXPECT_EQ(a.timestep, b.timestep);
  EXPECT_EQ(a.bounds, b.bounds);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(a.lo[k], b.lo[k]);
    EXPECT_EQ(a.hi[k], b.hi[k]);
  }
  ASSERT_EQ(a.grains.size(), b.grains.size());
  for (std::size_t i = 0; i < a.grains.size(); ++i) {
    const GrainState &p = a.grains[i], &q = b.grains[i];
    EXPECT_EQ(p.id, q.id);
    EXPECT_EQ(p.type, q.type);
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(p.x[k], q.x[k]);
      EXPECT_EQ(p.v[k], q.v[k]);
      EXPECT_EQ(p.f[k], q.f[k]);
    }
    EXPECT_EQ(p.radius, q.radius);
    EXPECT_EQ(p.mass, q.mass);
    EXPECT_EQ(p.stress, q.stress);
  }
  ASSERT_EQ(a.contacts.size(), b.contacts.size());
  for (std::size_t k = 0; k < a.contacts.size(); ++k) {
    EXPECT_EQ(a.contacts[k].id1, b.contacts[k].id1);
    EXPECT_EQ(a.contacts[k].id2, b.contacts[k].id2);
    EXPECT_EQ(a.contacts[k].delta, b.contacts[k].delta);
  }
}

std::vector<std::string> lines_of(const fs::path& p) {
  std::ifstream in(p);
  std::vector<std::string> out;
  for (std::string s; std::getline(in, s);) out.push_back(s);
  return out;
}

TEST(PostDump, FrameRoundTripsBitForBit) {
  const fs::path d = scratch("roundtrip");
  const GrainFrame f = sample_frame();
  write_post_pair(d.string(), f, PostAxes::kSid);
  EXPECT_EQ(list_post_steps(d.string()), std::vector<std::uint64_t>{1250});
  expect_same(f, read_post_pair(d.string(), 1250, PostAxes::kSid));
  fs::remove_all(d);
}

TEST(PostDump, TheAuthorsHeaderLines) {
  const fs::path d = scratch("header");
  write_post_pair(d.string(), sample_frame(), PostAxes::kSid);
  const auto atoms = lines_of(d / "post" / "dump1250.post");
  ASSERT_EQ(atoms.size(), 9u + 3u);  // 9 header lines, then a grain a line
  EXPECT_EQ(atoms[0], "ITEM: TIMESTEP");
  EXPECT_EQ(atoms[1], "1250");
  EXPECT_EQ(atoms[2], "ITEM: NUMBER OF ATOMS");
  EXPECT_EQ(atoms[3], "3");
  EXPECT_EQ(atoms[4], "ITEM: BOX BOUNDS ff pp fm");
  // The column list of the decks' `dump custom` (in.shock), with LIGGGHTS' trailing space.
  EXPECT_EQ(atoms[8],
            "ITEM: ATOMS id type x y z vx vy vz radius fx fy fz mass c_stressed[1] c_stressed[2] "
            "c_stressed[3] c_stressed[4] c_stressed[5] c_stressed[6] ");
  EXPECT_EQ(atoms[9].substr(0, 4), "1 1 ");
  const auto local = lines_of(d / "post_computes" / "dump_computes1250.post");
  ASSERT_EQ(local.size(), 9u + 2u);
  EXPECT_EQ(local[2], "ITEM: NUMBER OF ENTRIES");
  EXPECT_EQ(local[8], "ITEM: ENTRIES c_deltas[1] c_deltas[2] c_deltas[4] ");
  EXPECT_EQ(local[10].substr(0, 4), "2 3 ");
  fs::remove_all(d);
}

TEST(PostDump, TheAuthorsAxesSwapXAndY) {
  const fs::path d = scratch("axes");
  const GrainFrame f = sample_frame();
  write_post_pair(d.string(), f, PostAxes::kAuthors);
  const GrainFrame file = read_post_atoms((d / "post" / "dump1250.post").string());
  EXPECT_EQ(file.bounds[0], "pp");  // the decks' `boundary p f fm`: x the periodic width
  EXPECT_EQ(file.bounds[1], "ff");
  EXPECT_EQ(file.lo[0], f.lo[1]);
  EXPECT_EQ(file.hi[1], f.hi[0]);
  for (std::size_t i = 0; i < f.grains.size(); ++i) {
    const GrainState &s = f.grains[i], &a = file.grains[i];
    EXPECT_EQ(a.x[0], s.x[1]);
    EXPECT_EQ(a.x[1], s.x[0]);
    EXPECT_EQ(a.x[2], s.x[2]);
    EXPECT_EQ(a.v[1], s.v[0]);
    EXPECT_EQ(a.f[0], s.f[1]);
    EXPECT_EQ(a.stress[0], s.stress[1]);  // xx <-> yy
    EXPECT_EQ(a.stress[1], s.stress[0]);
    EXPECT_EQ(a.stress[2], s.stress[2]);
    EXPECT_EQ(a.stress[3], s.stress[3]);  // xy stays
    EXPECT_EQ(a.stress[4], s.stress[5]);  // xz <-> yz
    EXPECT_EQ(a.stress[5], s.stress[4]);
  }
  // Read in the authors' axes: sid's frame again.
  expect_same(f, read_post_pair(d.string(), 1250, PostAxes::kAuthors));
  fs::remove_all(d);
}

// Two files as LIGGGHTS 3.8.0 wrote them (a 5-grain deck of this test's author: ids in processor order,
// %g numbers, trailing spaces, a contact through the periodic y boundary listed as "4 3").
TEST(PostDump, ReadsLiggghtsFiles) {
  const fs::path d = scratch("liggghts");
  fs::create_directories(d / "post");
  fs::create_directories(d / "post_computes");
  std::ofstream(d / "post" / "dump0.post")
      << "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n3\nITEM: BOX BOUNDS ff pp fm\n0 0.02\n0 0.01\n0 0.02\n"
         "ITEM: ATOMS id type x y z vx vy vz radius fx fy fz mass c_stressed[1] c_stressed[2] c_stressed[3] "
         "c_stressed[4] c_stressed[5] c_stressed[6] \n"
         "4 1 0.0151 0.0097 0.0036 0 0 0 0.00125 0 -1 -0.000200645 2.04531e-05 -0 -0.1 -0 -0 -0 -0 \n"
         "1 1 0.005 0.005 0.00124 0 0 0 0.00125 0 0 0.0012445 2.04531e-05 -0 -0 -1.30204e-08 -0 -0 -0 \n"
         "3 1 0.0151 0.0003 0.0036 0 0 0 0.00125 0 1 -0.000200645 2.04531e-05 -0 -0.1 -0 -0 -0 -0 \n";
  std::ofstream(d / "post_computes" / "dump_computes0.post")
      << "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ENTRIES\n1\nITEM: BOX BOUNDS ff pp fm\n0 0.02\n0 0.01\n0 0.02\n"
         "ITEM: ENTRIES c_deltas[1] c_deltas[2] c_deltas[4] \n4 3 0.0019 \n";
  const GrainFrame f = read_post_pair(d.string(), 0, PostAxes::kSid);
  ASSERT_EQ(f.grains.size(), 3u);
  EXPECT_EQ(f.grains[0].id, 1);
  EXPECT_EQ(f.grains[2].id, 4);
  EXPECT_DOUBLE_EQ(f.grains[2].stress[1], -0.1);
  EXPECT_DOUBLE_EQ(f.grains[0].stress[2], -1.30204e-08);
  ASSERT_TRUE(f.has_contacts);
  ASSERT_EQ(f.contacts.size(), 1u);
  EXPECT_EQ(f.contacts[0].id1, 3);
  EXPECT_EQ(f.contacts[0].id2, 4);
  // LIGGGHTS' overlap of that periodic pair: 2 R - (0.01 - 0.0097 + 0.0003) = 0.0019 m. From positions alone:
  const std::vector<GrainContact> c = contacts_from_positions(f);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].id1, 3);
  EXPECT_EQ(c[0].id2, 4);
  EXPECT_NEAR(c[0].delta, 0.0019, 1e-12);
  fs::remove_all(d);
}

std::string error_of(const std::string& path) {
  try {
    read_post_atoms(path);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(PostDump, MalformedFilesGiveTheLine) {
  const fs::path d = scratch("malformed");
  const std::string head =
      "ITEM: TIMESTEP\n5\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS ff pp fm\n0 1\n0 1\n0 1\n";
  const std::string cols = "ITEM: ATOMS id type x y z vx vy vz radius fx fy fz\n";
  const std::string good = "1 1 0.5 0.5 0.5 0 0 0 0.1 0 0 0\n";
  const fs::path p = d / "bad.post";
  std::ofstream(p) << head << cols << good << "2 1 0.5 0.5\n";
  EXPECT_NE(error_of(p.string()).find("bad.post:11: short line"), std::string::npos) << error_of(p.string());
  std::ofstream(p) << head << cols << good;
  EXPECT_NE(error_of(p.string()).find("bad.post:11: file ends"), std::string::npos) << error_of(p.string());
  std::ofstream(p) << head << "ITEM: ATOMS id type x y z vx vy vz radius\n" << good << good;
  EXPECT_NE(error_of(p.string()).find("bad.post:9: no fx column"), std::string::npos) << error_of(p.string());
  std::ofstream(p) << head << cols << good << "2.5 1 0.5 0.5 0.5 0 0 0 0.1 0 0 0\n";
  EXPECT_NE(error_of(p.string()).find("bad.post:11: not an integer id"), std::string::npos)
      << error_of(p.string());
  std::ofstream(p) << head << cols << good << "1 1 0.5 0.5 0.5 0 0 0 0.1 0 0 x\n";
  EXPECT_NE(error_of(p.string()).find("bad.post:11: not a number: \"x\""), std::string::npos)
      << error_of(p.string());
  std::ofstream(p) << "ITEM: TIMESTEP\n5\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS xy xz yz ff pp ff\n";
  EXPECT_NE(error_of(p.string()).find("bad.post:5: a triclinic"), std::string::npos) << error_of(p.string());
  std::ofstream(p) << head << cols << good << good;
  EXPECT_NE(error_of(p.string()).find("grain id 1 appears twice"), std::string::npos) << error_of(p.string());
  // A LIGGGHTS local dump of a large bed: %g ids.
  std::ofstream(p)
      << "ITEM: TIMESTEP\n5\nITEM: NUMBER OF ENTRIES\n1\nITEM: BOX BOUNDS ff pp fm\n0 1\n0 1\n0 1\n"
         "ITEM: ENTRIES c_deltas[1] c_deltas[2] c_deltas[4] \n1.23457e+06 17 1e-06 \n";
  std::string e;
  try {
    read_post_contacts(p.string());
  } catch (const std::exception& x) {
    e = x.what();
  }
  EXPECT_NE(e.find("bad.post:10: id \"1.23457e+06\" in exponent notation"), std::string::npos) << e;
  fs::remove_all(d);
}

}  // namespace
}  // namespace sid
