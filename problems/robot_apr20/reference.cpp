#include <gfo/problems/robot_apr20_reference.hpp>

#include <cmath>
#include <numbers>

namespace gfo::reference {

GridForce robot_apr20_force(const RobotApr20Config& c, std::span<const double> design, double x,
                            double y) {
  const double pi = std::numbers::pi;
  const double k1 = design[0], l01 = design[1], lx1 = design[2], ly1 = design[3];
  const double phi10 = design[4];
  const double k2 = c.spring2 ? design[5] : 0.0, l02 = c.spring2 ? design[6] : 0.0;
  const double lx2 = c.spring2 ? design[7] : 0.0, ly2 = c.spring2 ? design[8] : 0.0;
  const double phi20 = c.spring2 ? design[9] : 0.0;
  const double e1 = c.e1_m, e2 = c.e2_m, a = c.a_m, b = c.b_m, cc = c.c_m, d = c.d_m;
  const double p = c.p_m, q = c.q_m, l5 = c.l5_m, l6 = c.l6_m, l8 = c.l8_m;
  const double G5 = c.m5_kg * c.gravity_m_per_s2, G6 = c.m6_kg * c.gravity_m_per_s2;
  const double G7 = c.m7_kg * c.gravity_m_per_s2, G8 = c.m8_kg * c.gravity_m_per_s2;
  const bool printed = c.arctan == ArctanReading::printed;

  const double phi2 = 2 * std::asin(std::sqrt(x * x + y * y) / (2 * a));            // (12)
  const double phi1 = pi / 2 + phi2 / 2 - std::asin(y / std::sqrt(x * x + y * y));  // (13)

  const double l1T = std::sqrt(lx1 * lx1 + ly1 * ly1) + c.tm1_m;                // (15)
  const double l2T = std::sqrt((e2 + ly2) * (e2 + ly2) + lx2 * lx2) + c.tm2_m;  // (16)

  const double a1 = e2 * std::cos(3 * pi / 2 - phi20 - phi1 + phi2) + ly2;  // (5b)
  const double a2 = e2 * std::sin(3 * pi / 2 - phi20 - phi1 + phi2) + lx2;  // (5c)
  const double beta2 = printed ? std::atan(a2 / a1) : std::atan2(a2, a1);   // (5d)
  const double M7P = k2 * (l02 - (l2T - std::sqrt(a1 * a1 + a2 * a2))) * e2 *
                     std::sin(3 * pi / 2 - beta2 - phi20 - phi1 + phi2);  // (5a)

  const double b1 = e1 * std::cos(phi1 + phi10) - lx1;                     // (6b)
  const double b2 = -e1 * std::sin(phi1 + phi10) + ly1;                    // (6c)
  const double beta1 = printed ? std::atan(b1 / b2) : std::atan2(b1, b2);  // (6d)
  const double M5P = -k1 * (l01 - (l1T - std::sqrt(b1 * b1 + b2 * b2))) * e1 *
                     std::sin(beta1 + pi / 2 - phi1 - phi10);  // (6a)

  const double cv = std::cos(phi1 - phi2), sf1 = std::sin(phi1), sf2 = std::sin(phi2);
  const double sv = std::sin(phi1 - phi2), cf1 = std::cos(phi1);

  const double Fx = cf1 * cv *
                    (G5 * p / a + G6 + M5P / (cf1 * a) + l5 * G7 / a - G6 * q / l6 - G8 * cc / l8 -
                     G7 * d / b + M7P / (cv * b) + l5 * G8 * cc / (a * l8)) /
                    sf2;  // (10)
  const double Fy = cf1 * sv *
                        (-l5 * cc * G8 / (a * l8) + G8 * cc / l8 - l5 * G7 / a - G5 * p / a -
                         M5P / (a * cf1) - G6) /
                        sf2 +
                    sf1 * cv * (-M7P / (b * cv) + G7 * d / b + G6 * q / l6) / sf2 + G8;  // (11)
  return {x, y, Fx, Fy};
}

double robot_apr20_average_force(const RobotApr20Config& c, std::span<const double> design) {
  double sum = 0.0;
  for (int iy = 0; iy < c.grid_y; ++iy) {
    for (int ix = 0; ix < c.grid_x; ++ix) {
      const double x =
          c.grid_x == 1 ? c.x_min_m : c.x_min_m + (c.x_max_m - c.x_min_m) * ix / (c.grid_x - 1);
      const double y =
          c.grid_y == 1 ? c.y_min_m : c.y_min_m + (c.y_max_m - c.y_min_m) * iy / (c.grid_y - 1);
      const GridForce f = robot_apr20_force(c, design, x, y);
      sum += std::sqrt(f.fx_n * f.fx_n + f.fy_n * f.fy_n);
    }
  }
  return sum / (c.grid_x * c.grid_y);  // (14)
}

}  // namespace gfo::reference
