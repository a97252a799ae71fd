// Grain relations against PHYSICS.md section 0 and the paper's c_m and L_e columns (Tables E_dt_check,
// rho_dt_check, particle_size_timestep, validity).
#include <gtest/gtest.h>

#include "theory/material_relations.h"
#include "theory_rounding.h"

using namespace sid::theory;
using sid::test::RoundsTo;

TEST(TheoryMaterial, BaseCaseDerivedNumbersMatchPhysicsSection0) {
  const double R = 1.25e-3, E = 5e6, nu = 0.2, rho = 2500;
  EXPECT_NEAR(particle_mass(R, rho), 2.045308e-5, 1e-11);
  EXPECT_NEAR(effective_modulus(E, nu), 2.604167e6, 1.0);
  EXPECT_DOUBLE_EQ(effective_radius(R), 6.25e-4);
  EXPECT_NEAR(pair_hertz_stiffness(E, nu, R), 86805.56, 0.01);
  // Wall: R* = R (PHYSICS.md section 0 lists k_wall = 122 761.59).
  EXPECT_NEAR(hertz_stiffness(effective_modulus(E, nu), R), 122761.59, 0.01);
  // Nesterenko's A = E sqrt(2R) / (3 (1 - nu^2)) is the same k (PHYSICS.md 2.2).
  EXPECT_NEAR(pair_hertz_stiffness(E, nu, R), E * std::sqrt(2 * R) / (3 * (1 - nu * nu)), 1e-9);
  EXPECT_NEAR(material_sound_speed(E, nu, rho), 47.1405, 1e-4);
  EXPECT_NEAR(elastic_limit_speed(material_sound_speed(E, nu, rho)), 9.428e-3, 1e-6);
}

// c_m (m/s, one decimal) of the E and rho tables; nu = 0.2.
TEST(TheoryMaterial, MaterialSoundSpeedReproducesPrintedColumns) {
  struct Row {
    double E, rho, printed;
  };
  for (const Row& r :
       {Row{5e6, 2500, 47.1}, Row{50e6, 2500, 149.1}, Row{200e6, 2500, 298.1}, Row{500e6, 2500, 471.4},
        Row{5e9, 2500, 1490.7}, Row{5e6, 800, 83.3}, Row{5e6, 1500, 60.9}, Row{5e6, 5000, 33.3},
        Row{5e6, 10000, 23.6}, Row{5e6, 15000, 19.2}, Row{5e6, 25000, 14.9}})
    EXPECT_TRUE(RoundsTo(material_sound_speed(r.E, 0.2, r.rho), r.printed, 1))
        << "E " << r.E << " rho " << r.rho;
  // E = 20 MPa is printed 94.2: that truncates 94.28 (it would round to 94.3), the only such entry.
  const double c20 = material_sound_speed(20e6, 0.2, 2500);
  EXPECT_FALSE(RoundsTo(c20, 94.2, 1));
  EXPECT_GT(c20, 94.2);
  EXPECT_LT(c20, 94.3);
}

// L_e (mm/s) as printed in the E, rho and R tables and the validity table: every entry is 2e-4 c_m.
TEST(TheoryMaterial, ElasticLimitIsTwoTenThousandthsOfCm) {
  struct Row {
    double E, rho, printed_mm_s;
    int decimals;
  };
  for (const Row& r : {Row{5e6, 2500, 9.4, 1}, Row{5e6, 2500, 9.43, 2}, Row{20e6, 2500, 18.9, 1},
                       Row{50e6, 2500, 29.81, 2}, Row{200e6, 2500, 59.63, 2}, Row{500e6, 2500, 94.28, 2},
                       Row{5e9, 2500, 298.14, 2}, Row{50e9, 2500, 942.81, 2}, Row{5e6, 800, 16.7, 1},
                       Row{5e6, 1500, 12.2, 1}, Row{5e6, 5000, 6.7, 1}, Row{5e6, 10000, 4.7, 1},
                       Row{5e6, 15000, 3.8, 1}, Row{5e6, 25000, 3.0, 1}, Row{500e6, 3000, 86.07, 2}}) {
    const double le = elastic_limit_speed(material_sound_speed(r.E, 0.2, r.rho)) * 1e3;
    EXPECT_TRUE(RoundsTo(le, r.printed_mm_s, r.decimals)) << "E " << r.E << " rho " << r.rho;
  }
}
