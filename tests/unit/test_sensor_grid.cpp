// Sensor grid pieces (issue 11) against independent references: the per-sensor means against a brute-force
// pass written from the authors' definitions, the detectors on synthetic signals with a known answer, and the
// speed fit with an outlier.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "sensors/sensor_grid.h"
#include "sensors/wave_detectors.h"
#include "sensors/wave_fits.h"

using namespace sid;

TEST(SensorGrid, MeansMatchABruteForcePassOverTheAuthorsRule) {
  const double R = 1.25e-3, pitch = 4 * R, W = 8 * R;
  const SensorGeometry g(0.0, 0.1, 0.0, 0.03, pitch);  // 20 columns, rows from z = 0.03 down
  ASSERT_EQ(g.columns(), 20);
  ASSERT_EQ(g.rows(), 6);  // 0.03 / 5 mm, the last stretched to the floor
  ParticleStore s;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> ux(0, 0.1), uy(0, W), uz(0, 0.032), uf(-1e-3, 1e-3), uv(-0.5, 0.5);
  for (int k = 0; k < 3000; ++k)
    s.add_owned(k + 1, 0, R * (0.8 + 0.4 * (k % 5) / 4.0), 2e-5, Vec3(ux(rng), uy(rng), uz(rng)),
                Vec3(uv(rng), uv(rng), uv(rng)), Vec3::Zero());
  for (std::size_t i = 0; i < s.n_owned(); ++i) s.f[i] = Vec3(uf(rng), uf(rng), uf(rng));
  GrainContactSums cs;
  cs.reset(s.n_owned());
  for (std::size_t i = 0; i < s.n_owned(); ++i) {
    cs.contacts[i] = static_cast<int>(i % 4);
    cs.overlap_sum[i] = cs.contacts[i] * 1e-6 * (1 + 0.1 * (i % 7));
    for (int c = 0; c < 6; ++c) cs.virial[i][c] = 1e-7 * (c + 1) * ((i % 3) - 1.0);
  }
  const SensorQuanta q = sensor_quanta(R, 4e-3, 10.0);
  const auto got = sample_sensors(s, cs, g, SensorMembership::kWhole, 0, g.columns(), W, q);
  // Brute force: a grain belongs to the bin whose edges are all at least r from its centre (x and z).
  for (int c = 0; c < g.columns(); ++c)
    for (int r = 0; r < g.rows(); ++r) {
      double n = 0, fabs = 0, fx = 0, vz = 0, ov = 0, sxx = 0, vol = 0;
      for (std::size_t i = 0; i < s.n_owned(); ++i) {
        const Vec3& x = s.x[i];
        const double rad = s.radius[i];
        const double x0 = g.x_edge(c), x1 = g.x_edge(c + 1), z1 = g.z_edge(r), z0 = g.z_edge(r + 1);
        if (!(x[0] - x0 >= rad && x1 - x[0] >= rad && x[2] - z0 >= rad && z1 - x[2] >= rad)) continue;
        n += 1, fabs += s.f[i].norm(), fx += s.f[i][0], vz += s.v[i][2];
        ov += cs.contacts[i] ? cs.overlap_sum[i] / cs.contacts[i] : 0.0;
        sxx += -(s.mass[i] * s.v[i][0] * s.v[i][0] + cs.virial[i][0]);
        vol += 4.0 / 3.0 * M_PI * rad * rad * rad;
      }
      const SensorSample& a = got[c * g.rows() + r];
      ASSERT_EQ(a.count, static_cast<int>(n)) << c << " " << r;
      EXPECT_NEAR(a.packing, vol / g.volume(c * g.rows() + r, W), 1e-9);
      if (n == 0) continue;
      EXPECT_NEAR(a.force_abs, fabs / n, 1e-12 * 4e-3 * 10);
      EXPECT_NEAR(a.force[0], fx / n, 1e-12 * 4e-3 * 10);
      EXPECT_NEAR(a.velocity[2], vz / n, 1e-12 * 10 * 10);
      EXPECT_NEAR(a.overlap, ov / n, 1e-12 * R * 10);
      EXPECT_NEAR(a.stress[0], sxx / n, 1e-12 * 4e-3 * R * 10);
    }
}

TEST(SensorGrid, SumsDoNotDependOnTheOrderOfTheGrains) {
  const double R = 1.25e-3;
  const SensorGeometry g(0.0, 0.05, 0.0, 0.02, 4 * R);
  ParticleStore a, b;
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<std::array<double, 6>> rows;
  for (int k = 0; k < 500; ++k)
    rows.push_back({u(rng) * 0.05, u(rng) * 0.01, u(rng) * 0.02, u(rng), u(rng), u(rng)});
  for (int k = 0; k < 500; ++k)
    a.add_owned(k + 1, 0, R, 2e-5, Vec3(rows[k][0], rows[k][1], rows[k][2]), Vec3(rows[k][3], rows[k][4], 0),
                Vec3::Zero());
  for (int k = 499; k >= 0; --k)
    b.add_owned(k + 1, 0, R, 2e-5, Vec3(rows[k][0], rows[k][1], rows[k][2]), Vec3(rows[k][3], rows[k][4], 0),
                Vec3::Zero());
  for (std::size_t i = 0; i < 500; ++i) a.f[i] = a.v[i] * 1e-3, b.f[i] = b.v[i] * 1e-3;
  GrainContactSums cs;
  cs.reset(500);
  const SensorQuanta q = sensor_quanta(R, 4e-3, 10.0);
  const auto sa = sample_sensors(a, cs, g, SensorMembership::kCentre, 0, g.columns(), 0.01, q);
  const auto sb = sample_sensors(b, cs, g, SensorMembership::kCentre, 0, g.columns(), 0.01, q);
  for (std::size_t k = 0; k < sa.size(); ++k) {
    EXPECT_EQ(sa[k].count, sb[k].count);
    EXPECT_EQ(sa[k].force_abs, sb[k].force_abs);  // bit for bit
    EXPECT_EQ(sa[k].speed, sb[k].speed);
  }
}

TEST(WaveDetectors, AuthorsPeakTakesTheFirstQualifyingMaximumTheFilteredOneTheProminentPulse) {
  // Baseline 1e-3 N; an early one-sample spike to 0.2 N (rise 199 > 100) at t = 5, then the real pulse,
  // a smooth bump peaking at 1 N at t = 20.
  DetectorSettings set;
  SensorDetector d;
  for (int k = 0; k < 40; ++k) {
    double f = 1e-3 + std::exp(-0.5 * std::pow((k - 20) / 2.0, 2));
    if (k == 5) f += 0.2;
    SensorSample s;
    s.force = Vec3(f, 0, 0);
    s.force_abs = f;
    s.overlap = 1e-6 * (1 + f);
    s.velocity = Vec3(0.1 * f, 0, 0);
    d.add(k * 1.0, s, set);
  }
  d.finish(set);
  EXPECT_EQ(d.peak_time, 5.0) << "the authors' detector takes the early spike (the paper's stated problem)";
  EXPECT_EQ(d.filtered_time, 20.0) << "the filtered detector finds the pulse";
  EXPECT_NEAR(d.f_max_time, 20.0, 0);
  EXPECT_NEAR(d.delta_0, 1e-6 * (1 + 1e-3), 1e-18);
  EXPECT_GT(d.arrival_time, 0);
  EXPECT_LE(d.arrival_time, 5.0);
}

TEST(WaveFits, SlopeWithOneOutlierDropped) {
  std::vector<double> t, x;
  for (int k = 0; k < 20; ++k)
    t.push_back(1e-3 * k), x.push_back(0.01 + 10.0 * 1e-3 * k + 1e-5 * ((k * 7) % 3 - 1));
  t[7] = 1e-4;  // a misidentified early peak
  const SpeedFit f = fit_speed(t, x);
  EXPECT_EQ(f.dropped, 1);
  EXPECT_NEAR(f.speed, 10.0, 0.05);
  EXPECT_GT(f.stderr_speed, 0);
  EXPECT_LT(f.stderr_speed, 0.05);
}
