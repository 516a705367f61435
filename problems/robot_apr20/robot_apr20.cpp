#include <gfo/problems/robot_apr20.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include <gfo/common/fixed_order_sum.hpp>
#include <gfo/problems/registry.hpp>

namespace gfo {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// |b2|, |a1| or a spring length below this times the lever e counts as zero.
constexpr double kSingularRelative = 1e-12;

std::string position_text(double x, double y) {
  return "(" + format_real(x) + ", " + format_real(y) + ") m";
}

}  // namespace

RobotApr20Config robot_apr20_case_config(int case_number) {
  RobotApr20Config config;  // Section 4.1
  switch (case_number) {
    case 1:  // the existing robot
      break;
    case 2:  // centre of gravity T7 at joint D
      config.d_m = 0.0;
      break;
    case 3:  // no payload
      config.m7_kg = 87.43;
      config.d_m = 0.12236;
      break;
    case 4:  // only the spring of link 5
      config.d_m = 0.0;
      config.spring2 = false;
      break;
    default:
      throw std::invalid_argument("robot-apr20: case " + std::to_string(case_number) +
                                  " does not exist; expected 1, 2, 3 or 4");
  }
  return config;
}

std::vector<double> robot_apr20_table2_design(int case_number) {
  switch (case_number) {  // Table 2, rows k1 .. phi20
    case 1:
      return {64957.72, 0.3595802, -0.04250812, 0.2047589,  0.2047383,
              23157.98, 0.299869,  -0.01765858, 0.08741526, 3.331267};
    case 2:
      return {77470.14, 0.325919,  0.01328951,  0.1753409,  -0.07568362,
              6885.527, 0.1778149, 0.001941306, 0.02669327, 3.143471};
    case 3:
      return {60332.34, 0.3582281, 0.07142384,  0.1961656,  -0.3489188,
              9764.061, 0.331819,  0.004234375, 0.09313436, 3.061444};
    case 4:
      return {58951.69, 0.3801751, 0.03219239, 0.2276097, -0.1374789};
    default:
      robot_apr20_case_config(case_number);  // throws
      return {};
  }
}

EstablishedDesign robot_apr20_established_design(int case_number) {
  switch (case_number) {
    case 1:
      return {{68860.80018617187, 0.3479503076517732, 0.06722549633516577, 0.1861855443956976,
               -0.34650003321032635, 63299.86227055419, 0.23485088783060598, 0.005726974617572203,
               0.034729223668929374, 2.978159864208165},
              "nlopt-isres, budget 1000000, seed 4 (best of crs2, isres and mc-reduce over seeds "
              "1-5); l01 = l1T and l02 = l2T: zero-free-length springs balance exactly"};
    case 2:
      return {{94222.88653690634, 0.2946677880820478, 0.042698844378105644, 0.13822292717681323,
               -0.29961357031264835, 2175.9549584787937, 0.24559309463292797, -0.01165976927342995,
               0.045125459466219583, 3.394447949034758},
              "nlopt-isres, budget 1000000, seed 3 (best of crs2, isres and mc-reduce over seeds "
              "1-5); l01 = l1T and l02 = l2T: zero-free-length springs balance exactly"};
    case 3:
      return {{67341.4950848388, 0.33642114443975824, -0.026957641371833166, 0.18446172683214487,
               0.14511491318409417, 9625.768364473166, 0.3191487177527942, -0.014708551430577806,
               0.11865456548516895, 3.2649246088350807},
              "nlopt-isres, budget 1000000, seed 3 (best of crs2, isres and mc-reduce over seeds "
              "1-5); l01 = l1T and l02 = l2T: zero-free-length springs balance exactly"};
    case 4:
      return {{94185.79435595617, 0.2941040454346795, -0.01633718290983817, 0.14310434175553596,
               0.11668180891418711},
              "nlopt-crs2, budget 1000000, seed 2 (best of crs2, isres and mc-reduce over seeds "
              "1-5; crs2 reached it with 4 seeds of 5)"};
    default:
      robot_apr20_case_config(case_number);  // throws
      return {};
  }
}

double robot_apr20_table2_fav(int case_number) {
  robot_apr20_case_config(case_number);  // validates the case
  if (case_number == 1) return 3.15;
  if (case_number == 4) return 46.09412;
  return kNaN;  // withheld by the paper
}

RobotApr20Model::RobotApr20Model(const RobotApr20Config& config) : config_(config) {
  const RobotApr20Config& c = config_;
  if (c.grid_x < 1 || c.grid_y < 1)
    throw std::invalid_argument("robot-apr20: grid is " + std::to_string(c.grid_x) + " x " +
                                std::to_string(c.grid_y) + "; expected at least 1 x 1 points");
  for (const auto& [name, value] : {std::pair{"a", c.a_m},
                                    {"b", c.b_m},
                                    {"l6", c.l6_m},
                                    {"l8", c.l8_m},
                                    {"e1", c.e1_m},
                                    {"e2", c.e2_m}}) {
    if (!(value > 0.0))
      throw std::invalid_argument(std::string("robot-apr20: ") + name + " is " +
                                  format_real(value) + " m; expected a positive length");
  }
  if (c.x_min_m > c.x_max_m || c.y_min_m > c.y_max_m)
    throw std::invalid_argument("robot-apr20: working area x in [" + format_real(c.x_min_m) + ", " +
                                format_real(c.x_max_m) + "], y in [" + format_real(c.y_min_m) +
                                ", " + format_real(c.y_max_m) + "] is empty; expected min <= max");

  const double g5 = c.m5_kg * c.gravity_m_per_s2, g6 = c.m6_kg * c.gravity_m_per_s2;
  const double g7 = c.m7_kg * c.gravity_m_per_s2, g8 = c.m8_kg * c.gravity_m_per_s2;
  const double a = c.a_m, b = c.b_m;
  // The design-independent brackets of (10) and (11).
  const double kx = g5 * c.p_m / a + g6 + c.l5_m * g7 / a - g6 * c.q_m / c.l6_m -
                    g8 * c.c_m / c.l8_m - g7 * c.d_m / b + c.l5_m * g8 * c.c_m / (a * c.l8_m);
  const double ky = -c.l5_m * c.c_m * g8 / (a * c.l8_m) + g8 * c.c_m / c.l8_m - c.l5_m * g7 / a -
                    g5 * c.p_m / a - g6;
  const double ky_link7 = g7 * c.d_m / b + g6 * c.q_m / c.l6_m;

  const auto n = static_cast<std::size_t>(c.grid_x) * static_cast<std::size_t>(c.grid_y);
  for (auto* column : {&grid_.x, &grid_.y, &grid_.cos_phi1, &grid_.sin_phi1, &grid_.cos_v,
                       &grid_.sin_v, &grid_.inv_sin_phi2, &grid_.f0x, &grid_.f0y})
    column->reserve(n);
  const auto step = [](double lo, double hi, int count, int i) {
    return count == 1 ? lo : lo + (hi - lo) * static_cast<double>(i) / (count - 1);
  };
  for (int iy = 0; iy < c.grid_y; ++iy) {
    for (int ix = 0; ix < c.grid_x; ++ix) {
      const double x = step(c.x_min_m, c.x_max_m, c.grid_x, ix);
      const double y = step(c.y_min_m, c.y_max_m, c.grid_y, iy);
      const double reach = std::hypot(x, y);
      if (!(reach > 0.0) || reach > 2.0 * a)
        throw std::invalid_argument("robot-apr20: grid point " + position_text(x, y) +
                                    " is out of the arm's reach: |C| = " + format_real(reach) +
                                    " m; expected 0 < |C| <= 2a = " + format_real(2 * a) + " m");
      const double phi2 = 2.0 * std::asin(reach / (2.0 * a));                      // (12)
      const double phi1 = std::numbers::pi / 2 + phi2 / 2 - std::asin(y / reach);  // (13)
      const double sf2 = std::sin(phi2);
      if (std::abs(sf2) < 1e-12)
        throw std::invalid_argument("robot-apr20: grid point " + position_text(x, y) +
                                    " has sin(phi2) = 0, where (10) and (11) are singular");
      const double cf1 = std::cos(phi1), sf1 = std::sin(phi1);
      const double cv = std::cos(phi1 - phi2), sv = std::sin(phi1 - phi2);
      grid_.x.push_back(x);
      grid_.y.push_back(y);
      grid_.cos_phi1.push_back(cf1);
      grid_.sin_phi1.push_back(sf1);
      grid_.cos_v.push_back(cv);
      grid_.sin_v.push_back(sv);
      grid_.inv_sin_phi2.push_back(1.0 / sf2);
      // (10): Fx = [cf1 cv kx + cv M5P / a + cf1 M7P / b] / sf2
      grid_.f0x.push_back(cf1 * cv * kx / sf2);
      // (11): Fy = [cf1 sv ky - sv M5P / a + sf1 cv ky_link7 - sf1 M7P / b] / sf2 + G8
      grid_.f0y.push_back((cf1 * sv * ky + sf1 * cv * ky_link7) / sf2 + g8);
    }
  }
}

template <bool kPrinted, bool kSpring2, bool kStore>
double RobotApr20Model::sum_force(std::span<const double> design, double* fx_out,
                                  double* fy_out) const {
  const RobotApr20Config& c = config_;
  const double k1 = design[0], l01 = design[1], lx1 = design[2], ly1 = design[3];
  const double phi10 = design[4];
  const double k2 = kSpring2 ? design[5] : 0.0, l02 = kSpring2 ? design[6] : 0.0;
  const double lx2 = kSpring2 ? design[7] : 0.0, ly2 = kSpring2 ? design[8] : 0.0;
  const double phi20 = kSpring2 ? design[9] : 0.0;
  const double e1 = c.e1_m, e2 = c.e2_m;
  // Below these the spring's direction is undefined (b2 or a1 = 0 in the printed reading, a
  // spring of zero length in both): the point is outside the model and fav is NaN.
  const double tiny1 = kSingularRelative * e1, tiny2 = kSingularRelative * e2;

  const double l1t = std::hypot(lx1, ly1) + c.tm1_m;       // (15)
  const double l2t = std::hypot(e2 + ly2, lx2) + c.tm2_m;  // (16)
  // Spring force per unit length is k * (l0 - (lT - length)); its lever arm on the link is e.
  const double k1e1 = k1 * e1, slack1 = l01 - l1t;
  const double k2e2 = k2 * e2, slack2 = l02 - l2t;
  const double c10 = std::cos(phi10), s10 = std::sin(phi10);
  const double c20 = std::cos(phi20), s20 = std::sin(phi20);

  // M5P / a and M7P / b are what (10) and (11) use; fold the constant divisors in once.
  const double m5_scale = -k1e1 / c.a_m, m7_scale = k2e2 / c.b_m;

  const Grid& g = grid_;
  const std::size_t n = g.size();
  const double* cf1 = g.cos_phi1.data();
  const double* sf1 = g.sin_phi1.data();
  const double* cv = g.cos_v.data();
  const double* sv = g.sin_v.data();
  const double* inv_sf2 = g.inv_sin_phi2.data();
  const double* f0x = g.f0x.data();
  const double* f0y = g.f0y.data();
  // The grid in blocks: each block's force magnitudes are computed point by point (no
  // reduction, so the loop vectorises at any width without changing a value), then added in
  // LaneSum's fixed order, so fav is the same bit for bit on every x86-64 CPU.
  constexpr std::size_t kBlock = 32 * LaneSum::kLanes;
  double magnitude[kBlock];
  LaneSum sum;
  for (std::size_t i0 = 0; i0 < n; i0 += kBlock) {
    const std::size_t block_end = std::min(n, i0 + kBlock);
#pragma omp simd
    for (std::size_t i = i0; i < block_end; ++i) {
      // (6a)-(6d) with alpha = phi1 + phi10. With beta1 = arctan(b1/b2), sin(beta1 + pi/2 - alpha)
      // = sign(b2) (b2 cos(alpha) + b1 sin(alpha)) / r1 = sign(b2) (ly1 cos(alpha) - lx1
      // sin(alpha)) / r1, where r1 = sqrt(b1^2 + b2^2); atan2 drops the sign(b2).
      const double ca = cf1[i] * c10 - sf1[i] * s10;
      const double sa = sf1[i] * c10 + cf1[i] * s10;
      const double b1 = e1 * ca - lx1;
      const double b2 = ly1 - e1 * sa;
      const double r1 = std::sqrt(b1 * b1 + b2 * b2);
      const double sign1 = kPrinted ? (std::abs(b2) > tiny1 ? std::copysign(1.0, b2) : kNaN)
                                    : (r1 > tiny1 ? 1.0 : kNaN);
      const double lever1 = sign1 * (ly1 * ca - lx1 * sa);
      double m5 = m5_scale * (slack1 + r1) * lever1;  // times 1/r1 below: M5P / a
      double m7 = 0.0;
      if constexpr (kSpring2) {
        // (5a)-(5d) with psi = 3 pi/2 - phi20 - (phi1 - phi2): cos(psi) = -sin(theta), sin(psi)
        // = -cos(theta), theta = phi20 + phi1 - phi2; sin(psi - beta2) = sign(a1) (ly2 sin(psi)
        // - lx2 cos(psi)) / r2.
        const double ct = c20 * cv[i] - s20 * sv[i];
        const double st = s20 * cv[i] + c20 * sv[i];
        const double cpsi = -st, spsi = -ct;
        const double a1 = e2 * cpsi + ly2;
        const double a2 = e2 * spsi + lx2;
        const double r2 = std::sqrt(a1 * a1 + a2 * a2);
        const double sign2 = kPrinted ? (std::abs(a1) > tiny2 ? std::copysign(1.0, a1) : kNaN)
                                      : (r2 > tiny2 ? 1.0 : kNaN);
        m7 = m7_scale * (slack2 + r2) * sign2 * (ly2 * spsi - lx2 * cpsi);  // times 1/r2: M7P / b
        // One division for both springs: 1/r1 = r2 / (r1 r2), 1/r2 = r1 / (r1 r2).
        const double inv_r1r2 = 1.0 / (r1 * r2);
        m5 *= r2 * inv_r1r2;
        m7 *= r1 * inv_r1r2;
      } else {
        m5 /= r1;
      }
      // (10), (11) regrouped: F = F0 + (cv, -sv) M5P / (a sf2) + (cf1, -sf1) M7P / (b sf2).
      const double fx = f0x[i] + inv_sf2[i] * (cv[i] * m5 + cf1[i] * m7);
      const double fy = f0y[i] - inv_sf2[i] * (sv[i] * m5 + sf1[i] * m7);
      if constexpr (kStore) {
        fx_out[i] = fx;
        fy_out[i] = fy;
      }
      magnitude[i - i0] = std::sqrt(fx * fx + fy * fy);
    }
    sum.add(magnitude, block_end - i0);
  }
  return sum.total();
}

double RobotApr20Model::sum_force(std::span<const double> design, double* fx, double* fy) const {
  const bool printed = config_.arctan == ArctanReading::printed;
  if (fx != nullptr) {
    if (config_.spring2)
      return printed ? sum_force<true, true, true>(design, fx, fy)
                     : sum_force<false, true, true>(design, fx, fy);
    return printed ? sum_force<true, false, true>(design, fx, fy)
                   : sum_force<false, false, true>(design, fx, fy);
  }
  if (config_.spring2)
    return printed ? sum_force<true, true, false>(design, fx, fy)
                   : sum_force<false, true, false>(design, fx, fy);
  return printed ? sum_force<true, false, false>(design, fx, fy)
                 : sum_force<false, false, false>(design, fx, fy);
}

double RobotApr20Model::average_force(std::span<const double> design) const {
  return sum_force(design, nullptr, nullptr) / static_cast<double>(grid_.size());  // (14)
}

std::vector<GridForce> RobotApr20Model::force_field(std::span<const double> design) const {
  std::vector<double> fx(grid_.size()), fy(grid_.size());
  sum_force(design, fx.data(), fy.data());
  std::vector<GridForce> field(grid_.size());
  for (std::size_t i = 0; i < grid_.size(); ++i)
    field[i] = {grid_.x[i], grid_.y[i], fx[i], fy[i]};
  return field;
}

RobotApr20Config read_robot_apr20_config(int case_number, ParameterReader& p) {
  RobotApr20Config c = robot_apr20_case_config(case_number);
  const int grid = static_cast<int>(p.integer(
      "grid", 19, "grid points per side of the working area (19: the paper's 1 cm)", 1, 2000));
  c.grid_x = static_cast<int>(p.integer("grid_x", grid, "grid points along x", 1, 2000));
  c.grid_y = static_cast<int>(p.integer("grid_y", grid, "grid points along y", 1, 2000));
  c.arctan =
      p.choice("arctan", "printed", {"printed", "geometric"},
               "reading of beta1, beta2: the paper's arctan(b1/b2) or atan2(b1, b2)") == "printed"
          ? ArctanReading::printed
          : ArctanReading::geometric;
  const auto length = [&](const char* name, double& field, const char* what) {
    field = p.real(name, field, std::string(what) + " [m]");
  };
  const auto mass = [&](const char* name, double& field, const char* what) {
    field = p.real(name, field, std::string(what) + " [kg]", 0.0);
  };
  mass("m5", c.m5_kg, "mass of link 5");
  mass("m6", c.m6_kg, "mass of link 6");
  mass("m7", c.m7_kg, "mass of link 7 with gripper and payload");
  mass("m8", c.m8_kg, "mass of link 8");
  length("l5", c.l5_m, "length of link 5");
  length("l6", c.l6_m, "length of link 6");
  length("l8", c.l8_m, "length of link 8");
  length("a", c.a_m, "AZ");
  length("b", c.b_m, "DB");
  length("c", c.c_m, "CT8, centre of gravity of link 8");
  length("d", c.d_m, "DT7, centre of gravity of link 7");
  length("p", c.p_m, "ZT5, centre of gravity of link 5");
  length("q", c.q_m, "AT6, centre of gravity of link 6");
  length("tm1", c.tm1_m, "permissible deflection of spring 1");
  length("tm2", c.tm2_m, "permissible deflection of spring 2");
  length("e1", c.e1_m, "ZT, lever of spring 1");
  length("e2", c.e2_m, "ZW, lever of spring 2");
  c.gravity_m_per_s2 = p.real("g", c.gravity_m_per_s2, "acceleration of gravity [m/s^2]", 0.0);
  length("x_min", c.x_min_m, "working area, smallest x of C");
  length("x_max", c.x_max_m, "working area, largest x of C");
  length("y_min", c.y_min_m, "working area, smallest y of C");
  length("y_max", c.y_max_m, "working area, largest y of C");
  return c;
}

std::optional<int> robot_apr20_case_of(std::string_view problem_id) {
  const auto key = suite_problem_key(problem_id, "robot-apr20");
  if (!key) return std::nullopt;
  return key->suite->function;
}

RobotApr20Config robot_apr20_config_of(std::string_view problem_id) {
  const auto case_number = robot_apr20_case_of(problem_id);
  if (!case_number)
    throw std::invalid_argument("'" + std::string(problem_id) +
                                "' is not a robot problem; expected robot-apr20-case1..4");
  const auto colon = problem_id.find(':');
  ParameterReader reader(colon == std::string_view::npos
                             ? ParameterMap{}
                             : parse_parameter_list(problem_id.substr(colon + 1)),
                         "problem '" + std::string(problem_id.substr(0, colon)) + "'");
  RobotApr20Config config = read_robot_apr20_config(*case_number, reader);
  read_robot_apr20_box(config, reader);  // the box is no part of the model, but of the id
  reader.finish();
  return config;
}

RobotApr20Box robot_apr20_table1_box(bool spring2) {
  // Table 1.
  RobotApr20Box box;
  box.variables = {{"k1", "N/m"}, {"l01", "m"}, {"lx1", "m"}, {"ly1", "m"}, {"phi10", "rad"}};
  box.lower = {0.0, 0.15, -0.08, 0.035, -0.3491};
  box.upper = {4'000'000.0, 0.4, 0.08, 0.234, 0.3491};
  if (spring2) {
    box.variables.insert(
        box.variables.end(),
        {{"k2", "N/m"}, {"l02", "m"}, {"lx2", "m"}, {"ly2", "m"}, {"phi20", "rad"}});
    box.lower.insert(box.lower.end(), {0.0, 0.1, -0.04, 0.024, 2.7925});
    box.upper.insert(box.upper.end(), {600'000.0, 0.45, 0.04, 0.18, 3.4906});
  }
  return box;
}

RobotApr20Box read_robot_apr20_box(const RobotApr20Config& config, ParameterReader& p) {
  const RobotApr20Box table1 = robot_apr20_table1_box(config.spring2);
  RobotApr20Box box = table1;
  for (std::size_t i = 0; i < box.variables.size(); ++i) {
    const std::string& name = box.variables[i].name;
    const std::string unit = " [" + box.variables[i].unit + "]";
    box.lower[i] = p.real(name + "_min", table1.lower[i],
                          "search interval of " + name + ", lower end" + unit + " (Table 1)",
                          table1.lower[i], table1.upper[i]);
    box.upper[i] = p.real(name + "_max", table1.upper[i],
                          "search interval of " + name + ", upper end" + unit + " (Table 1)",
                          table1.lower[i], table1.upper[i]);
    if (box.lower[i] > box.upper[i])
      throw std::invalid_argument(p.owner() + ": parameter '" + name + "_min' is '" +
                                  format_real(box.lower[i]) + "'; expected at most " + name +
                                  "_max = " + format_real(box.upper[i]));
  }
  return box;
}

Problem make_robot_apr20(int case_number, ParameterReader& p) {
  const RobotApr20Config c = read_robot_apr20_config(case_number, p);
  RobotApr20Box box = read_robot_apr20_box(c, p);
  auto model = std::make_shared<const RobotApr20Model>(c);

  Problem problem;
  problem.description = "APR 20 robot spring balancing, case " + std::to_string(case_number) +
                        ": mean gripper force fav (14) over a " + std::to_string(c.grid_x) + " x " +
                        std::to_string(c.grid_y) + " grid, " +
                        (c.arctan == ArctanReading::printed ? "printed arctan (the paper's model)"
                                                            : "geometric atan2");
  problem.source =
      "Segla, Kalker-Kalkman, Schwab, Statical balancing of a robot mechanism with the aid of a "
      "genetic algorithm, Mechanism and Machine Theory 33 (1998) 163-174; Table 1 bounds. The "
      "forces are checked against the gradient of the potential energy of gravity and springs "
      "(virtual work, tests/problems/robot_apr20_virtual_work_test.cpp): equal at every grid "
      "point in the geometric reading, and in the printed one wherever each spring's anchor lies "
      "above its lever end (b2 > 0, a1 > 0; elsewhere the printed arctan reverses that spring's "
      "force)";
  problem.variables = std::move(box.variables);
  problem.lower = std::move(box.lower);
  problem.upper = std::move(box.upper);
  problem.lower_bound = 0.0;  // every force vanishes in the ideal balancing (Section 1)
  // The best known design is the better, under this configuration, of Table 2's and the one
  // gfobench established for the paper's configuration.
  std::vector<double> table2 = robot_apr20_table2_design(case_number);
  const double published = robot_apr20_table2_fav(case_number);
  problem.best_known = BestKnown{
      model->average_force(table2), table2,
      "Table 2's design evaluated by this model" +
          (std::isnan(published) ? std::string(" (the paper withholds its fav)")
                                 : " (the paper prints fav = " + format_real(published) + " N)")};
  EstablishedDesign established = robot_apr20_established_design(case_number);
  const double established_fav = model->average_force(established.design);
  if (established_fav < problem.best_known->value)
    problem.best_known =
        BestKnown{established_fav, std::move(established.design), std::move(established.how_found)};
  // In a narrowed box the best known design may lie outside: then nothing is known.
  for (std::size_t i = 0; i < problem.dimension(); ++i)
    if (!(problem.best_known->x[i] >= problem.lower[i] &&
          problem.best_known->x[i] <= problem.upper[i])) {
      problem.best_known.reset();
      break;
    }
  problem.objective = [model](std::span<const double> x) { return model->average_force(x); };
  return problem;
}

}  // namespace gfo
