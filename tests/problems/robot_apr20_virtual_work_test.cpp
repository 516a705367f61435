// The closed form of problems/robot_apr20/robot_apr20.cpp against virtual work: the force at C is
// the gradient of the potential energy of gravity and springs, written from the geometry alone in
// tests/problems/robot_apr20_virtual_work.cpp and differentiated numerically.
//
// What is found. In the geometric reading of the arctans the closed form is the gradient of the
// energy at every grid point of every design tried, to about 1e-9 relative. In the printed
// reading it is the gradient only where, at that position, each spring's anchor lies above its
// lever end (b2 > 0 for spring 1, a1 > 0 for spring 2, i.e. V1 above T, V2 above W). Where an
// anchor lies below, the printed one-argument arctan puts beta in the opposite quadrant and the
// force of that spring comes out reversed: the closed form is then gravity's gradient plus
// sign(b2) times spring 1's plus sign(a1) times spring 2's, which is the gradient of no energy
// (the sign jumps where the anchor passes the lever's height). Table 2's designs keep every
// anchor above its lever over the whole grid, so both readings are the gradient there.
#include "tests/problems/robot_apr20_virtual_work.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <iomanip>
#include <random>
#include <string>

#include <gfo/problems/registry.hpp>
#include <gfo/problems/robot_apr20.hpp>

namespace gfo {
namespace {

using virtual_work::Apr20Energy;
using virtual_work::Force;
using virtual_work::Vec2;

constexpr double kTolerance = 1e-6;  // relative to |F| at the point
constexpr int kRandomDesigns = 40;   // per case and reading, besides Table 2's

std::vector<double> random_design(const Problem& problem, std::mt19937_64& rng) {
  std::vector<double> x(problem.dimension());
  for (std::size_t i = 0; i < x.size(); ++i)
    x[i] = std::uniform_real_distribution<double>(problem.lower[i], problem.upper[i])(rng);
  return x;
}

double distance(Vec2 u, double x, double y) {
  return std::hypot(u.x - x, u.y - y);
}

struct Worst {
  double relative = 0.0;
  std::string where;
  void offer(double value, const std::string& text) {
    if (value > relative) relative = value, where = text;
  }
};

std::string place(int case_number, const char* reading, const std::string& design,
                  const GridForce& f) {
  char text[200];
  std::snprintf(text, sizeof text, "case %d, %s, %s, C = (%.3f, %.3f) m, |F| = %.6g N", case_number,
                reading, design.c_str(), f.x_m, f.y_m, std::hypot(f.fx_n, f.fy_n));
  return text;
}

// Calls check(case, design name, closed-form field, energy) for Table 2's design and
// kRandomDesigns uniform designs of Table 1's box, per case, in the given reading.
template <typename Check>
void for_every_design(ArctanReading reading, std::uint64_t seed, Check check) {
  std::mt19937_64 rng(seed);
  for (int case_number = 1; case_number <= 4; ++case_number) {
    RobotApr20Config config = robot_apr20_case_config(case_number);
    config.arctan = reading;
    const RobotApr20Model model(config);
    const Problem problem = make_problem("robot-apr20-case" + std::to_string(case_number));
    for (int i = -1; i < kRandomDesigns; ++i) {
      const std::vector<double> design =
          i < 0 ? robot_apr20_table2_design(case_number) : random_design(problem, rng);
      const std::string name = i < 0 ? "Table 2" : "random design " + std::to_string(i);
      check(case_number, name, model.force_field(design), Apr20Energy(config, design));
    }
  }
}

TEST(RobotApr20VirtualWork, PoseClosesTheParallelogram) {
  const RobotApr20Config config = robot_apr20_case_config(1);
  const Apr20Energy energy(config, robot_apr20_table2_design(1));
  for (const GridForce& f : RobotApr20Model(config).force_field(robot_apr20_table2_design(1))) {
    const auto p = energy.pose({f.x_m, f.y_m});
    EXPECT_NEAR(std::hypot(p.a.x, p.a.y), config.a_m, 1e-15);
    EXPECT_NEAR(distance(p.a, p.c.x, p.c.y), config.l6_m, 1e-15);
    EXPECT_NEAR(distance(p.b, p.c.x, p.c.y), config.l8_m, 1e-14);  // link 8, C to B
    EXPECT_NEAR(distance(p.t8, p.c.x, p.c.y), config.c_m, 1e-14);
    EXPECT_NEAR(distance(p.lever1, 0, 0), config.e1_m, 1e-15);
    EXPECT_NEAR(distance(p.lever2, 0, 0), config.e2_m, 1e-15);
  }
}

TEST(RobotApr20VirtualWork, GeometricReadingIsTheEnergyGradientEverywhere) {
  Worst worst, worst_absolute;
  double largest_error_estimate = 0.0;
  int points = 0;
  for_every_design(
      ArctanReading::geometric, 21,
      [&](int case_number, const std::string& name, const auto& field, const Apr20Energy& energy) {
        for (const GridForce& f : field) {
          const Force vw = energy.force({f.x_m, f.y_m});
          const Vec2 total = vw.total();
          const double size = std::hypot(total.x, total.y);
          const double relative = std::hypot(f.fx_n - total.x, f.fy_n - total.y) / size;
          worst.offer(relative, place(case_number, "geometric", name, f));
          worst_absolute.offer(std::hypot(f.fx_n - total.x, f.fy_n - total.y),
                               place(case_number, "geometric", name, f));
          largest_error_estimate = std::max(
              largest_error_estimate, std::hypot(vw.error_estimate.x, vw.error_estimate.y) / size);
          // The extrapolation's own error estimate, far below what is checked.
          ASSERT_LE(std::hypot(vw.error_estimate.x, vw.error_estimate.y) / size, 1e-7)
              << place(case_number, "geometric", name, f);
          ASSERT_LE(relative, kTolerance)
              << place(case_number, "geometric", name, f) << ": closed form (" << f.fx_n << ", "
              << f.fy_n << "), energy gradient (" << total.x << ", " << total.y << ")";
          ++points;
        }
      });
  std::printf(
      "geometric reading, %d points: largest relative difference %.3g at %s; largest absolute "
      "difference %.3g N at %s; largest Richardson error estimate %.3g of |F|\n",
      points, worst.relative, worst.where.c_str(), worst_absolute.relative,
      worst_absolute.where.c_str(), largest_error_estimate);
}

TEST(RobotApr20VirtualWork, PrintedReadingIsTheEnergyGradientWhereAnchorsLieAboveLevers) {
  Worst agreeing, reversed_fit;
  int points = 0, reversed_points = 0, table2_reversed_points = 0, far_points = 0;
  for_every_design(
      ArctanReading::printed, 21,
      [&](int case_number, const std::string& name, const auto& field, const Apr20Energy& energy) {
        for (const GridForce& f : field) {
          const auto pose = energy.pose({f.x_m, f.y_m});
          // The printed arctan's denominators b2, a1: the anchor's height above the lever end.
          const double sign1 = pose.anchor1.y > pose.lever1.y ? 1.0 : -1.0;
          const double sign2 = !energy.has_spring2() || pose.anchor2.y > pose.lever2.y ? 1.0 : -1.0;
          const Force vw = energy.force({f.x_m, f.y_m});
          const Vec2 total = vw.total();
          const std::string where = place(case_number, "printed", name, f);
          ++points;
          if (sign1 > 0 && sign2 > 0) {
            const double relative =
                std::hypot(f.fx_n - total.x, f.fy_n - total.y) / std::hypot(total.x, total.y);
            agreeing.offer(relative, where);
            ASSERT_LE(relative, kTolerance) << where;
            continue;
          }
          ++reversed_points;
          if (name == "Table 2") ++table2_reversed_points;
          const Vec2 flipped{vw.gravity.x + sign1 * vw.spring1.x + sign2 * vw.spring2.x,
                             vw.gravity.y + sign1 * vw.spring1.y + sign2 * vw.spring2.y};
          const double relative =
              std::hypot(f.fx_n - flipped.x, f.fy_n - flipped.y) / std::hypot(flipped.x, flipped.y);
          reversed_fit.offer(relative, where);
          ASSERT_LE(relative, kTolerance) << where << ": not the gradient with reversed springs";
          // So it misses the gradient of the energy by twice the reversed springs' forces:
          // by little only where those springs are near their free length.
          const double gap =
              std::hypot(f.fx_n - total.x, f.fy_n - total.y) / std::hypot(total.x, total.y);
          if (gap > 1e-2) ++far_points;
        }
      });
  std::printf(
      "printed reading, %d points: largest relative difference %.3g at %s; %d points "
      "with an anchor below its lever, where the closed form is the gradient with that "
      "spring reversed to %.3g (at %s), and at %d of them differs from the energy's "
      "gradient by more than 1%% of |F|\n",
      points, agreeing.relative, agreeing.where.c_str(), reversed_points, reversed_fit.relative,
      reversed_fit.where.c_str(), far_points);
  EXPECT_EQ(table2_reversed_points, 0);
  EXPECT_GT(reversed_points, points / 10);  // random designs do put anchors below levers
  EXPECT_GT(far_points, reversed_points * 9 / 10);
}

// The comparison sees a small change of the mechanism: moving one centre of gravity (or a
// spring's lever) by 1 mm in the closed form alone puts it far outside the tolerance.
TEST(RobotApr20VirtualWork, AMillimetreChangeInTheClosedFormIsSeen) {
  const RobotApr20Config config = robot_apr20_case_config(1);
  const std::vector<double> design = robot_apr20_table2_design(1);
  const Apr20Energy energy(config, design);
  for (double RobotApr20Config::*length :
       {&RobotApr20Config::p_m, &RobotApr20Config::q_m, &RobotApr20Config::c_m,
        &RobotApr20Config::d_m, &RobotApr20Config::e1_m, &RobotApr20Config::e2_m}) {
    RobotApr20Config changed = config;
    changed.*length += 1e-3;
    double largest = 0.0;
    for (const GridForce& f : RobotApr20Model(changed).force_field(design)) {
      const Vec2 total = energy.force({f.x_m, f.y_m}).total();
      largest = std::max(
          largest, std::hypot(f.fx_n - total.x, f.fy_n - total.y) / std::hypot(total.x, total.y));
    }
    EXPECT_GT(largest, 1e3 * kTolerance);
  }
}

// Case 4 at Table 2's design: the mean of |grad V| over the grid, an independent route to fav,
// gives the closed form's 46.0941821 N, not the printed 46.09412 N (see robot_apr20.hpp).
TEST(RobotApr20VirtualWork, Case4Table2FavFromTheEnergy) {
  const RobotApr20Config config = robot_apr20_case_config(4);
  const Apr20Energy energy(config, robot_apr20_table2_design(4));
  const auto field = RobotApr20Model(config).force_field(robot_apr20_table2_design(4));
  double sum = 0.0;
  for (const GridForce& f : field) {
    const Vec2 total = energy.force({f.x_m, f.y_m}).total();
    sum += std::hypot(total.x, total.y);
  }
  const double fav = sum / static_cast<double>(field.size());
  EXPECT_LT(std::abs(fav - 46.09418211) / 46.09418211, 1e-9) << std::setprecision(12) << fav;
  EXPECT_LT(std::abs(fav - 46.09412) / 46.09412, 2e-6);  // Table 2's printed value
  EXPECT_GT(std::abs(fav - 46.09412) / 46.09412, 1e-6);  // but not its seventh digit
}

}  // namespace
}  // namespace gfo
