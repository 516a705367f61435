// The APR 20 model against values from outside problems/robot_apr20/robot_apr20.cpp: the paper's
// Table 2, a numerical solution of the equilibrium equations (1)-(6), the direct transcription in
// problems/robot_apr20/reference.cpp, and exact invariances of the mechanics.
#include <gfo/problems/robot_apr20.hpp>

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <iomanip>
#include <numbers>
#include <random>

#include <gfo/problems/registry.hpp>
#include <gfo/problems/robot_apr20_reference.hpp>

namespace gfo {
namespace {

constexpr double kPi = std::numbers::pi;

double relative_difference(double a, double b) {
  return std::abs(a - b) / std::max(std::abs(a), std::abs(b));
}

std::vector<double> random_design(const Problem& problem, std::mt19937_64& rng) {
  std::vector<double> x(problem.dimension());
  for (std::size_t i = 0; i < x.size(); ++i)
    x[i] = std::uniform_real_distribution<double>(problem.lower[i], problem.upper[i])(rng);
  return x;
}

// Fx, Fy at C = (x, y) from a numerical solution of the six linear equilibrium equations
// (1)-(6) in (Fx, Fy, Ax, Ay, Bx, By), with the spring moments (5a) and (6a) computed with
// their trigonometry as printed. Independent of the closed form (10)-(11).
std::pair<double, double> equilibrium_force(const RobotApr20Config& c,
                                            const std::vector<double>& design, double x, double y) {
  const double reach = std::hypot(x, y);
  const double phi2 = 2 * std::asin(reach / (2 * c.a_m));
  const double phi1 = kPi / 2 + phi2 / 2 - std::asin(y / reach);
  const double g = c.gravity_m_per_s2;
  const double G5 = c.m5_kg * g, G6 = c.m6_kg * g, G7 = c.m7_kg * g, G8 = c.m8_kg * g;
  const double cf1 = std::cos(phi1), sf1 = std::sin(phi1);
  const double cv = std::cos(phi1 - phi2), sv = std::sin(phi1 - phi2);
  const bool printed = c.arctan == ArctanReading::printed;

  const double k1 = design[0], l01 = design[1], lx1 = design[2], ly1 = design[3];
  const double phi10 = design[4];
  const double b1 = c.e1_m * std::cos(phi1 + phi10) - lx1;
  const double b2 = -c.e1_m * std::sin(phi1 + phi10) + ly1;
  const double beta1 = printed ? std::atan(b1 / b2) : std::atan2(b1, b2);
  const double l1t = std::sqrt(lx1 * lx1 + ly1 * ly1) + c.tm1_m;
  const double m5p =
      -k1 * (l01 - (l1t - std::hypot(b1, b2))) * c.e1_m * std::sin(beta1 + kPi / 2 - phi1 - phi10);
  double m7p = 0.0;
  if (c.spring2) {
    const double k2 = design[5], l02 = design[6], lx2 = design[7], ly2 = design[8];
    const double phi20 = design[9];
    const double angle = 3 * kPi / 2 - phi20 - phi1 + phi2;
    const double a1 = c.e2_m * std::cos(angle) + ly2;
    const double a2 = c.e2_m * std::sin(angle) + lx2;
    const double beta2 = printed ? std::atan(a2 / a1) : std::atan2(a2, a1);
    const double l2t = std::hypot(c.e2_m + ly2, lx2) + c.tm2_m;
    m7p = k2 * (l02 - (l2t - std::hypot(a1, a2))) * c.e2_m * std::sin(angle - beta2);
  }

  const double l5 = c.l5_m, l6 = c.l6_m, l8 = c.l8_m, a = c.a_m, b = c.b_m;
  Eigen::Matrix<double, 6, 6> m = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Matrix<double, 6, 1> rhs;
  enum { Fx, Fy, Ax, Ay, Bx, By };
  m(0, Ax) = 1, m(0, Bx) = 1, m(0, Fx) = 1, rhs(0) = 0;        // (1)
  m(1, Ay) = 1, m(1, By) = 1, m(1, Fy) = 1, rhs(1) = G6 + G8;  // (2)
  m(2, By) = -(l6 * cv - l8 * cf1);                            // (3)
  m(2, Bx) = l8 * sf1 - l6 * sv;
  m(2, Fx) = -l6 * sv;
  m(2, Fy) = -l6 * cv;
  rhs(2) = -G6 * c.q_m * cv - G8 * (l6 * cv - c.c_m * cf1);
  m(3, Bx) = l8 * sf1, m(3, By) = l8 * cf1, rhs(3) = G8 * c.c_m * cf1;   // (4)
  m(4, By) = b * cv, m(4, Bx) = b * sv, rhs(4) = m7p - G7 * c.d_m * cv;  // (5)
  m(5, Bx) = -(l5 * sf1 - b * sv);                                       // (6)
  m(5, By) = -(l5 * cf1 - b * cv);
  m(5, Ax) = -a * sf1;
  m(5, Ay) = -a * cf1;
  rhs(5) = G7 * (l5 * cf1 - c.d_m * cv) + m7p + G5 * c.p_m * cf1 + m5p;
  const Eigen::Matrix<double, 6, 1> z = m.fullPivLu().solve(rhs);
  return {z(Fx), z(Fy)};
}

TEST(RobotApr20, Table2Case1MatchesThePrintedFavToItsThreeDigits) {
  const RobotApr20Model model(robot_apr20_case_config(1));
  const double fav = model.average_force(robot_apr20_table2_design(1));
  EXPECT_NEAR(fav, 3.15, 0.005);  // Table 2 prints 3.15 N
}

TEST(RobotApr20, Table2Case4MatchesThePrintedFav) {
  const RobotApr20Model model(robot_apr20_case_config(4));
  const double fav = model.average_force(robot_apr20_table2_design(4));
  // Table 2 prints 46.09412 N. This model gives 46.0941821 N: equal to 1.35e-6 relative (six
  // significant digits of the seven printed); no reading of the printed data gives the seventh
  // (see robot_apr20.hpp). 46.09418211 is also what virtual work gives
  // (robot_apr20_virtual_work_test.cpp), so it is asserted as the model's value.
  EXPECT_LT(relative_difference(fav, 46.09412), 2e-6) << "fav = " << fav;
  EXPECT_LT(relative_difference(fav, 46.09418211), 1e-9) << std::setprecision(12) << fav;
}

// Calls check(config, model, design) for every case and both readings, at Table 2's design and
// at `random_designs` points drawn uniformly in the box.
template <typename Check>
void for_every_case_and_reading(int random_designs, std::uint64_t seed, Check check) {
  std::mt19937_64 rng(seed);
  for (int case_number = 1; case_number <= 4; ++case_number) {
    for (const auto reading : {ArctanReading::printed, ArctanReading::geometric}) {
      RobotApr20Config config = robot_apr20_case_config(case_number);
      config.arctan = reading;
      const RobotApr20Model model(config);
      const Problem problem = make_problem("robot-apr20-case" + std::to_string(case_number));
      std::vector<std::vector<double>> designs = {robot_apr20_table2_design(case_number)};
      for (int i = 0; i < random_designs; ++i)
        designs.push_back(random_design(problem, rng));
      for (const auto& design : designs)
        check(config, model, design);
    }
  }
}

TEST(RobotApr20, ClosedFormAgreesWithTheEquilibriumEquationsAtEveryGridPoint) {
  for_every_case_and_reading(5, 7, [](const auto& config, const auto& model, const auto& design) {
    for (const GridForce& f : model.force_field(design)) {
      const auto [fx, fy] = equilibrium_force(config, design, f.x_m, f.y_m);
      const double scale = std::max(std::hypot(fx, fy), 1e-6);
      ASSERT_LE(std::abs(f.fx_n - fx) / scale, 1e-9) << "at (" << f.x_m << ", " << f.y_m << ")";
      ASSERT_LE(std::abs(f.fy_n - fy) / scale, 1e-9) << "at (" << f.x_m << ", " << f.y_m << ")";
    }
  });
}

TEST(RobotApr20, AgreesWithTheDirectTranscriptionToOneInTenToTheTwelve) {
  for_every_case_and_reading(
      200, 11, [](const auto& config, const auto& model, const auto& design) {
        const double fast = model.average_force(design);
        const double naive = reference::robot_apr20_average_force(config, design);
        ASSERT_LE(relative_difference(fast, naive), 1e-12) << fast << " vs " << naive;
      });
}

TEST(RobotApr20, ForceFieldAveragesToFav) {
  const RobotApr20Model model(robot_apr20_case_config(1));
  const auto design = robot_apr20_table2_design(1);
  const auto field = model.force_field(design);
  ASSERT_EQ(field.size(), 361u);
  double sum = 0.0;
  for (const auto& f : field)
    sum += std::hypot(f.fx_n, f.fy_n);
  EXPECT_NEAR(sum / 361.0, model.average_force(design), 1e-12);
  // x varies fastest over the paper's 1 cm grid, corners included.
  EXPECT_DOUBLE_EQ(field.front().x_m, 0.115);
  EXPECT_DOUBLE_EQ(field.front().y_m, -0.025);
  EXPECT_NEAR(field[1].x_m, 0.125, 1e-15);
  EXPECT_DOUBLE_EQ(field.back().x_m, 0.295);
  EXPECT_DOUBLE_EQ(field.back().y_m, 0.155);
}

// Scaling a whole spring mechanism (lever e, spring anchor lx, ly, unloaded length l0 and
// deflection tm) by f and its stiffness by 1/f^2 leaves the moment, hence every force, exactly
// unchanged: the moment is k * (spring extension) * e * sin(angle), two lengths times k.
TEST(RobotApr20, SpringMechanismScalingLeavesEveryForceUnchanged) {
  const double f = 1.7;
  const RobotApr20Config config = robot_apr20_case_config(1);
  RobotApr20Config scaled = config;
  scaled.e1_m *= f, scaled.tm1_m *= f, scaled.e2_m *= f, scaled.tm2_m *= f;
  std::vector<double> design = robot_apr20_table2_design(1);
  std::vector<double> scaled_design = design;
  for (int i : {1, 2, 3, 6, 7, 8})
    scaled_design[i] *= f;
  scaled_design[0] /= f * f;
  scaled_design[5] /= f * f;
  const auto field = RobotApr20Model(config).force_field(design);
  const auto scaled_field = RobotApr20Model(scaled).force_field(scaled_design);
  for (std::size_t i = 0; i < field.size(); ++i) {
    EXPECT_NEAR(field[i].fx_n, scaled_field[i].fx_n, 1e-9 * (1 + std::abs(field[i].fx_n)));
    EXPECT_NEAR(field[i].fy_n, scaled_field[i].fy_n, 1e-9 * (1 + std::abs(field[i].fy_n)));
  }
}

// The paper's remark: only e * k matters. The spring's length depends on e too, so the remark
// holds when e is small beside the spring's anchor distance; its error is of order e / |V|.
TEST(RobotApr20, PaperRemarkOnlyEtimesKMattersHoldsForSmallLevers) {
  const std::vector<double> design = robot_apr20_table2_design(1);
  const auto fav_with_lever = [&](double e, double scale) {
    RobotApr20Config config = robot_apr20_case_config(1);
    config.e1_m = e * scale;
    config.e2_m = e * scale;
    std::vector<double> d = design;
    d[0] = design[0] * 0.1 / (e * scale);  // keep e * k at the Table 2 value
    d[5] = design[5] * 0.1 / (e * scale);
    return RobotApr20Model(config).average_force(d);
  };
  const double small = 1e-5;
  EXPECT_LT(relative_difference(fav_with_lever(small, 1.0), fav_with_lever(small, 2.0)), 1e-3);
  // At the paper's e = 0.1 m the remark is only approximate: doubling e changes fav.
  EXPECT_GT(relative_difference(fav_with_lever(0.1, 1.0), fav_with_lever(0.1, 2.0)), 1e-2);
}

TEST(RobotApr20, ForcesAreAffineInTheSpringStiffnesses) {
  // k1 and k2 enter only as factors of M5P and M7P, and (Fx, Fy) is affine in those.
  const RobotApr20Model model(robot_apr20_case_config(2));
  std::vector<double> design = robot_apr20_table2_design(2);
  auto at = [&](double k1, double k2) {
    design[0] = k1;
    design[5] = k2;
    return model.force_field(design);
  };
  const auto f00 = at(0, 0), f10 = at(1e5, 0), f01 = at(0, 2e4), f11 = at(1e5, 2e4);
  for (std::size_t i = 0; i < f00.size(); ++i) {
    EXPECT_NEAR(f11[i].fx_n, f10[i].fx_n + f01[i].fx_n - f00[i].fx_n,
                1e-8 * (1 + std::abs(f11[i].fx_n)));
    EXPECT_NEAR(f11[i].fy_n, f10[i].fy_n + f01[i].fy_n - f00[i].fy_n,
                1e-8 * (1 + std::abs(f11[i].fy_n)));
  }
}

TEST(RobotApr20, UnreachableGridPointIsRefused) {
  RobotApr20Config config = robot_apr20_case_config(1);
  config.x_max_m = 0.5;  // |C| > 2a = 0.36 m
  try {
    RobotApr20Model model(config);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("out of the arm's reach"), std::string::npos)
        << error.what();
  }
  EXPECT_THROW(make_problem("robot-apr20-case1:x_max=0.5"), std::invalid_argument);
}

TEST(RobotApr20, SingularGridPointIsRefused) {
  RobotApr20Config config = robot_apr20_case_config(1);
  config.x_min_m = config.x_max_m = 0.36;  // |C| = 2a: phi2 = pi, sin(phi2) = 0
  config.y_min_m = config.y_max_m = 0.0;
  config.grid_x = config.grid_y = 1;
  EXPECT_THROW(RobotApr20Model{config}, std::invalid_argument);
  config.x_min_m = config.x_max_m = 0.0;  // C at Z: (13) undefined
  EXPECT_THROW(RobotApr20Model{config}, std::invalid_argument);
  config = robot_apr20_case_config(1);
  config.grid_x = 0;
  EXPECT_THROW(RobotApr20Model{config}, std::invalid_argument);
}

TEST(RobotApr20, ZeroArctanDenominatorGivesNaNNotAFiniteNumber) {
  // A design with b2 = 0 at the first grid point: beta1 = arctan(b1/0) is undefined in the
  // printed reading.
  RobotApr20Config config = robot_apr20_case_config(4);
  config.grid_x = config.grid_y = 1;
  const double x = config.x_min_m, y = config.y_min_m;
  const double phi2 = 2 * std::asin(std::hypot(x, y) / (2 * config.a_m));
  const double phi1 = kPi / 2 + phi2 / 2 - std::asin(y / std::hypot(x, y));
  std::vector<double> design = robot_apr20_table2_design(4);
  design[3] = config.e1_m * std::sin(phi1 + design[4]);  // ly1 making b2 = 0
  EXPECT_TRUE(std::isnan(RobotApr20Model(config).average_force(design)));
  // A spring of zero length (anchor V1 on the lever's end) has no direction in either reading.
  config.arctan = ArctanReading::geometric;
  design[2] = config.e1_m * std::cos(phi1 + design[4]);  // lx1 making b1 = 0 too
  EXPECT_FALSE(std::isfinite(RobotApr20Model(config).average_force(design)));
}

TEST(RobotApr20, ReadingsAgreeWhereSignsArePositiveAndDifferElsewhere) {
  // Table 2's designs keep b2 > 0 and a1 > 0 on the grid: both readings give the same fav.
  for (int case_number = 1; case_number <= 4; ++case_number) {
    RobotApr20Config config = robot_apr20_case_config(case_number);
    const double printed =
        RobotApr20Model(config).average_force(robot_apr20_table2_design(case_number));
    config.arctan = ArctanReading::geometric;
    const double geometric =
        RobotApr20Model(config).average_force(robot_apr20_table2_design(case_number));
    EXPECT_LE(relative_difference(printed, geometric), 1e-14);
  }
  // ly1 at its lower bound with phi10 high makes b2 < 0 over part of the grid.
  std::vector<double> design = robot_apr20_table2_design(4);
  design[3] = 0.035;
  design[4] = 0.3491;
  RobotApr20Config config = robot_apr20_case_config(4);
  const double printed = RobotApr20Model(config).average_force(design);
  config.arctan = ArctanReading::geometric;
  const double geometric = RobotApr20Model(config).average_force(design);
  EXPECT_GT(relative_difference(printed, geometric), 1e-3);
}

TEST(RobotApr20, RegistryParametersReachTheModel) {
  const Problem fine = make_problem("robot-apr20-case1:grid=37");
  RobotApr20Config config = robot_apr20_case_config(1);
  config.grid_x = config.grid_y = 37;
  const auto design = robot_apr20_table2_design(1);
  EXPECT_DOUBLE_EQ(fine.objective(design), RobotApr20Model(config).average_force(design));
  EXPECT_EQ(make_problem("robot-apr20-case4").dimension(), 5u);
  EXPECT_EQ(make_problem("robot-apr20-case3").dimension(), 10u);
  const Problem light = make_problem("robot-apr20-case1:m7=87.43,d=0.12236");
  EXPECT_DOUBLE_EQ(light.objective(robot_apr20_table2_design(3)),
                   make_problem("robot-apr20-case3").objective(robot_apr20_table2_design(3)));
  EXPECT_THROW(make_problem("robot-apr20-case1:arctan=sideways"), std::invalid_argument);
  EXPECT_THROW(make_problem("robot-apr20-case1:gird=37"), std::invalid_argument);
  EXPECT_THROW(make_problem("robot-apr20-case1:grid=0"), std::invalid_argument);
}

}  // namespace
}  // namespace gfo

namespace gfo {
namespace {

TEST(RobotApr20, EstablishedDesignsLieInTheBoxAndBeatTable2) {
  for (int case_number = 1; case_number <= 4; ++case_number) {
    const Problem problem = make_problem("robot-apr20-case" + std::to_string(case_number));
    const EstablishedDesign established = robot_apr20_established_design(case_number);
    ASSERT_EQ(established.design.size(), problem.dimension());
    for (std::size_t i = 0; i < problem.dimension(); ++i) {
      EXPECT_GE(established.design[i], problem.lower[i]);
      EXPECT_LE(established.design[i], problem.upper[i]);
    }
    ASSERT_TRUE(problem.best_known.has_value());
    EXPECT_EQ(problem.best_known->x, established.design);
    EXPECT_LT(problem.best_known->value, problem.objective(robot_apr20_table2_design(case_number)));
  }
  // Case 4 below the paper's printed 46.09412 N.
  EXPECT_LT(make_problem("robot-apr20-case4").best_known->value, 46.09412);
}

// With l0 = lT a spring is zero-free-length: its force is proportional to its length, the
// classical condition for exact static balance. Cases 1-3 then reach the paper's ideal of zero
// force everywhere (Section 1), up to rounding of forces of about 1000 N.
TEST(RobotApr20, ZeroFreeLengthDesignsBalanceExactly) {
  for (int case_number = 1; case_number <= 3; ++case_number) {
    const RobotApr20Config config = robot_apr20_case_config(case_number);
    const std::vector<double> x = robot_apr20_established_design(case_number).design;
    EXPECT_NEAR(x[1], std::hypot(x[2], x[3]) + config.tm1_m, 1e-12);                // (15)
    EXPECT_NEAR(x[6], std::hypot(config.e2_m + x[8], x[7]) + config.tm2_m, 1e-12);  // (16)
    const auto field = RobotApr20Model(config).force_field(x);
    for (const auto& f : field)
      EXPECT_LT(std::hypot(f.fx_n, f.fy_n), 1e-9);
    EXPECT_LT(reference::robot_apr20_average_force(config, x), 1e-9);
  }
}

TEST(RobotApr20, CaseAndConfigurationOfAnId) {
  EXPECT_EQ(robot_apr20_case_of("robot-apr20-case1"), 1);
  EXPECT_EQ(robot_apr20_case_of("robot-apr20-case4:grid=7"), 4);
  EXPECT_EQ(robot_apr20_case_of("robot-apr20-case5"), std::nullopt);
  EXPECT_EQ(robot_apr20_case_of("branin"), std::nullopt);
  EXPECT_THROW(robot_apr20_config_of("branin"), std::invalid_argument);
  EXPECT_THROW(robot_apr20_config_of("robot-apr20-case1:colour=red"), std::invalid_argument);
}

TEST(RobotApr20, ConfigurationOfAnIdGivesTheRegistrysObjective) {
  for (const std::string id :
       {"robot-apr20-case1", "robot-apr20-case2:grid=7,arctan=geometric",
        "robot-apr20-case3:grid_x=5,grid_y=9,m7=90,x_max=0.3", "robot-apr20-case4:grid=11"}) {
    const Problem problem = make_problem(id);
    const RobotApr20Model model(robot_apr20_config_of(id));
    const int case_number = *robot_apr20_case_of(id);
    const std::vector<double> design = robot_apr20_table2_design(case_number);
    EXPECT_EQ(model.dimension(), problem.dimension()) << id;
    EXPECT_DOUBLE_EQ(model.average_force(design), problem.objective(design)) << id;
    EXPECT_EQ(model.force_field(design).size(), model.grid_points());
  }
}

// GOOD's narrowed intervals as parameters: Table 1's box (printed in the paper) by default,
// each end within it, the objective unchanged.
TEST(RobotApr20, IntervalParametersNarrowTable1sBox) {
  const Problem table1 = make_problem("robot-apr20-case1");
  EXPECT_EQ(table1.lower,
            (std::vector<double>{0, 0.15, -0.08, 0.035, -0.3491, 0, 0.1, -0.04, 0.024, 2.7925}));
  EXPECT_EQ(table1.upper,
            (std::vector<double>{4e6, 0.4, 0.08, 0.234, 0.3491, 6e5, 0.45, 0.04, 0.18, 3.4906}));
  const std::string id = "robot-apr20-case1:k1_max=2e6,phi20_min=3,l01_min=0.2,l01_max=0.3";
  const Problem narrowed = make_problem(id);
  EXPECT_EQ(narrowed.upper[0], 2e6);
  EXPECT_EQ(narrowed.lower[1], 0.2);
  EXPECT_EQ(narrowed.upper[1], 0.3);
  EXPECT_EQ(narrowed.lower[9], 3.0);
  EXPECT_EQ(narrowed.lower[0], table1.lower[0]);
  const std::vector<double> design = robot_apr20_table2_design(1);
  EXPECT_EQ(narrowed.objective(design), table1.objective(design));
  EXPECT_EQ(RobotApr20Model(robot_apr20_config_of(id)).average_force(design),
            table1.objective(design));
  EXPECT_EQ(make_problem("robot-apr20-case4:k1_max=1e6").dimension(), 5u);
  EXPECT_THROW(make_problem("robot-apr20-case4:k2_max=1e5"), std::invalid_argument);  // no spring 2
}

TEST(RobotApr20, IntervalParametersOutsideTable1AreRefused) {
  const auto message = [](const std::string& id) {
    try {
      make_problem(id);
    } catch (const std::invalid_argument& error) {
      return std::string(error.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message("robot-apr20-case1:k1_max=5e6").find("k1_max"), std::string::npos);
  EXPECT_NE(message("robot-apr20-case2:l01_min=0.1").find("l01_min"), std::string::npos);
  const std::string crossed = message("robot-apr20-case1:l01_min=0.3,l01_max=0.2");
  EXPECT_NE(crossed.find("'l01_min' is '0.3'; expected at most l01_max = 0.2"), std::string::npos)
      << crossed;
}

TEST(RobotApr20, ABestKnownDesignOutsideTheNarrowedBoxIsNotGiven) {
  const Problem table1 = make_problem("robot-apr20-case1");
  ASSERT_TRUE(table1.best_known);
  const double k1 = table1.best_known->x[0];
  const Problem around = make_problem("robot-apr20-case1:k1_min=" + format_real(k1 / 2));
  ASSERT_TRUE(around.best_known);
  EXPECT_EQ(around.best_known->value, table1.best_known->value);
  EXPECT_FALSE(make_problem("robot-apr20-case1:k1_min=" + format_real(k1 * 2)).best_known);
}

}  // namespace
}  // namespace gfo
