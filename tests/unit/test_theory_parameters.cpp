// Parameter table, validation messages, and the aggregate prediction of `sid predict`.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "theory/parameters.h"
#include "theory/predictions.h"

using namespace sid::theory;

TEST(TheoryParameters, NamesAndDefaultsAreThePaperBaseCase) {
  const char* names[] = {"youngs_modulus",          "poisson_ratio",       "density",        "radius",
                         "piston_velocity",         "packing_fraction",    "gravity",        "friction",
                         "cohesion_energy_density", "scaling_coefficient", "wavefront_angle"};
  ASSERT_EQ(parameter_table().size(), std::size(names));
  for (std::size_t i = 0; i < std::size(names); ++i) EXPECT_EQ(parameter_table()[i].name, names[i]);
  const Parameters p;
  const double expected[] = {5e6, 0.2, 2500, 1.25e-3, 10, 0.62, 1.625, 1.0, 1000, 7.3e-3, 1.0};
  for (std::size_t i = 0; i < std::size(names); ++i)
    EXPECT_DOUBLE_EQ(cli_value(p, parameter_table()[i]), expected[i]) << names[i];
  EXPECT_EQ(find_parameter("nope"), nullptr);
  EXPECT_TRUE(validate(p).empty());
}

TEST(TheoryParameters, ValidationNamesTheParameter) {
  const auto one = [](double Parameters::*m, double v) {
    Parameters p;
    p.*m = v;
    return validate(p);
  };
  struct Case {
    double Parameters::*m;
    double v;
    const char* name;
  };
  for (const Case& c :
       {Case{&Parameters::poisson_ratio, 0.5, "poisson_ratio"}, Case{&Parameters::radius, -1e-3, "radius"},
        Case{&Parameters::youngs_modulus, 0, "youngs_modulus"},
        Case{&Parameters::density, std::nan(""), "density"},
        Case{&Parameters::packing_fraction, 1.0, "packing_fraction"},
        Case{&Parameters::gravity, -1, "gravity"}, Case{&Parameters::friction, -0.1, "friction"},
        Case{&Parameters::piston_velocity, 0, "piston_velocity"},
        Case{&Parameters::scaling_coefficient, 0, "scaling_coefficient"},
        Case{&Parameters::cohesion_energy_density, -1, "cohesion_energy_density"},
        Case{&Parameters::wavefront_angle, 2.0, "wavefront_angle"}}) {
    const auto errors = one(c.m, c.v);
    ASSERT_EQ(errors.size(), 1u) << c.name;
    EXPECT_EQ(errors[0].rfind(c.name, 0), 0u) << errors[0];
  }
}

// The aggregate agrees with the paper's base-case numbers (PHYSICS.md section 0, V2, V7, V11).
TEST(TheoryParameters, PredictionOfTheBaseCase) {
  const Prediction pr = predict(Parameters{});
  EXPECT_NEAR(pr.mass, 2.045308e-5, 1e-11);
  EXPECT_NEAR(pr.k_hertz, 86805.56, 0.01);
  EXPECT_NEAR(pr.c_m, 47.1405, 1e-4);
  EXPECT_NEAR(pr.L_e, 9.428e-3, 1e-6);
  EXPECT_NEAR(pr.tau_c, 2.165628e-4, 1e-10);
  EXPECT_NEAR(pr.tau_c_hertz, 2.168040e-4, 1e-10);
  EXPECT_NEAR(pr.c0_mean, 8.183, 5e-4);
  EXPECT_NEAR(pr.F_p_1d, 1.474442, 1e-6);
  EXPECT_NEAR(pr.F_m3d * 1e3, 19.20, 0.005);
  ASSERT_TRUE(pr.z_LD.value && pr.R_c.value);
  EXPECT_NEAR(*pr.z_LD.value * 100, 2.42, 0.005);
  EXPECT_NEAR(*pr.R_c.value * 1e3, 12.5, 0.05);
  // C_1 +- sigma brackets the answer.
  ASSERT_TRUE(pr.z_LD_low.value && pr.z_LD_high.value && pr.R_c_low.value && pr.R_c_high.value);
  EXPECT_LT(*pr.z_LD_low.value, *pr.z_LD.value);
  EXPECT_GT(*pr.z_LD_high.value, *pr.z_LD.value);
  EXPECT_LT(*pr.R_c_low.value, *pr.R_c.value);
  EXPECT_GT(*pr.R_c_high.value, *pr.R_c.value);
  // The paper's conventions: g rows (2.69 cm at g = 1.625) and the R_c column (12.6 mm).
  EXPECT_NEAR(*pr.z_LD_no_self_weight.value * 100, 2.69, 0.005);
  EXPECT_NEAR(*pr.R_c_no_cohesion.value * 1e3, 12.6, 0.05);
  EXPECT_TRUE(pr.warnings.empty());
}
