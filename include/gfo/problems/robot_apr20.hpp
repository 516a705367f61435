// Spring balancing of the APR 20 industrial robot: Segla, Kalker-Kalkman and Schwab, "Statical
// balancing of a robot mechanism with the aid of a genetic algorithm", Mechanism and Machine
// Theory 33(1/2), 1998, pp. 163-174.
//
// The objective is fav of equation (14): the mean, over a grid of positions of joint C in the
// working rectangle E'F'G'H', of the magnitude of the force (Fx, Fy) needed at C to hold the
// robot in static equilibrium. The design variables are the parameters of the two balancing
// springs, in this order: k1, l01, lx1, ly1, phi10, k2, l02, lx2, ly2, phi20 (case 4 has only the
// spring of link 5 and the first five).
//
// How the model is computed. The equilibrium equations (1)-(6) are linear in Fx, Fy and the
// reactions, so at each grid point (Fx, Fy) = F0 + u5 * M5P + u7 * M7P, where F0, u5 and u7
// depend only on the grid point and the specified values (they are (10) and (11) regrouped, with
// no division by cos(phi1) or cos(phi1 - phi2)), and M5P, M7P are the spring moments (6a), (5a).
// The constructor precomputes F0, 1/sin(phi2) and the angles of every grid point (u5 and u7 are
// those angles over a sin(phi2) and b sin(phi2)); an evaluation is
// then a loop over the grid with no trigonometry. problems/robot_apr20/reference.cpp keeps a direct
// transcription of the printed equations as the baseline it is checked and timed against.
//
// Against the paper: Table 2's designs give fav = 3.1488 N for case 1 (printed: 3.15 N) and
// 46.0941821 N for case 4 (46.09418211, printed: 46.09412 N, 1.35e-6 relative away; the
// virtual work below gives the same 46.09418211). The last gap is not closed by the rounding of
// Table 2's design values (worth about 1e-6 N here), single precision arithmetic, pi to fewer
// digits, g = 9.80665 or other grids; it is left as it is: the paper's seventh digit is not
// this model's.
//
// Against virtual work (tests/problems/robot_apr20_virtual_work_test.cpp): the mechanism is
// conservative, so the force at C must be the gradient, with respect to C, of the potential
// energy of gravity and the springs, written there from the geometry alone. In the geometric
// reading it is, at every grid point of Table 2's and of random designs of every case, to
// 2e-8 relative. In the printed reading it is wherever, at that position, each spring's anchor
// lies above its lever end (b2 > 0: V1 above T; a1 > 0: V2 above W), which holds over the
// whole grid at all four of Table 2's designs. Where an anchor lies below, the one-argument
// arctan puts beta in the opposite quadrant and that spring's force at C comes out reversed
// (the closed form is gravity's gradient minus that spring's): the printed formulas are then
// the gradient of no energy, and fav jumps where an anchor crosses its lever's height.
//
// Domain. A grid point the arm cannot reach (|C| > 2a in (12)) or with sin(phi2) = 0 is refused
// by the constructor with std::invalid_argument. A design that puts a spring's length to zero,
// or (printed reading) makes b2 = 0 or a1 = 0 at a grid point (within 1e-12 times the lever e,
// since rounding never gives an exact zero), gives a NaN fav: the model is not defined there,
// and the evaluator treats NaN as a failed point, never as a best.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <gfo/common/parameters.hpp>
#include <gfo/problems/problem.hpp>

namespace gfo {

// How beta1 = arctan(b1/b2) (6d) and beta2 = arctan(a2/a1) (5d) are read.
enum class ArctanReading {
  printed,    // the one-argument arctan of the paper: the model as published; where b2 < 0
              // (a1 < 0) at a position, the force of spring 1 (2) there is reversed
  geometric,  // atan2(b1, b2), atan2(a2, a1): the spring's real direction in every quadrant
};

// The specified values of Section 4.1 (lengths in m, masses in kg), the working area and grid.
struct RobotApr20Config {
  double m5_kg = 57.0;
  double m6_kg = 1.0;
  double m7_kg = 97.43;  // link 7 with gripper and the nominal 10 kg payload
  double m8_kg = 5.16;
  double l5_m = 1.098;
  double l6_m = 0.18;
  double l8_m = 0.918;
  double a_m = 0.18;
  double b_m = 0.18;
  double c_m = 0.458;
  double d_m = 0.2225;
  double p_m = 0.5;
  double q_m = 0.105;
  double tm1_m = 0.15;
  double tm2_m = 0.1;
  double e1_m = 0.1;
  double e2_m = 0.1;
  double gravity_m_per_s2 = 9.81;
  // Rectangle E'F'G'H' swept by joint C, sampled on a grid_x by grid_y grid, edges included.
  double x_min_m = 0.115;
  double x_max_m = 0.295;
  double y_min_m = -0.025;
  double y_max_m = 0.155;
  int grid_x = 19;
  int grid_y = 19;
  ArctanReading arctan = ArctanReading::printed;
  bool spring2 = true;  // false in case 4: k2 = 0, M7P = 0, five design variables
};

// Section 4.1's values, changed as Section 4.3 says for cases 2-4 (case 1..4).
RobotApr20Config robot_apr20_case_config(int case_number);

// Table 2's design of each case (10 values, 5 for case 4) and the fav printed beside it
// (NaN where the paper withholds it).
std::vector<double> robot_apr20_table2_design(int case_number);
double robot_apr20_table2_fav(int case_number);

// The best design gfobench has established for a case in the paper's configuration, and how.
struct EstablishedDesign {
  std::vector<double> design;
  std::string how_found;
};
EstablishedDesign robot_apr20_established_design(int case_number);

// Force at joint C at one grid point.
struct GridForce {
  double x_m, y_m;    // position of C
  double fx_n, fy_n;  // Fx, Fy of (10), (11)
};

class RobotApr20Model {
 public:
  // Throws std::invalid_argument for a grid point out of reach or singular, a grid of fewer
  // than 1 x 1 points, or non-positive link lengths a, b, l6, l8.
  explicit RobotApr20Model(const RobotApr20Config& config);

  std::size_t dimension() const { return config_.spring2 ? 10 : 5; }
  std::size_t grid_points() const { return grid_.size(); }
  const RobotApr20Config& config() const { return config_; }

  // fav of (14) in N. `design` has dimension() values in the order of this header's comment.
  double average_force(std::span<const double> design) const;

  // Fx, Fy at every grid point, x varying fastest: the data of the paper's Figures 8 and 9.
  std::vector<GridForce> force_field(std::span<const double> design) const;

 private:
  // Per grid point, structure of arrays so that the evaluation loop vectorises.
  struct Grid {
    std::vector<double> x, y;
    std::vector<double> cos_phi1, sin_phi1;  // cf1, sf1
    std::vector<double> cos_v, sin_v;        // cv, sv: of phi1 - phi2
    std::vector<double> inv_sin_phi2;        // 1 / sf2
    std::vector<double> f0x, f0y;            // force with both spring moments zero
    std::size_t size() const { return x.size(); }
  };

  // Sum over the grid of |F|; when fx and fy are not null, also stores Fx, Fy per point.
  template <bool kPrinted, bool kSpring2, bool kStore>
  double sum_force(std::span<const double> design, double* fx, double* fy) const;
  double sum_force(std::span<const double> design, double* fx, double* fy) const;

  RobotApr20Config config_;
  Grid grid_;
};

// The configuration of case 1..4 with the parameters documented by
// `gfobench describe robot-apr20-case1` (grid, arctan and every specified value) applied.
RobotApr20Config read_robot_apr20_config(int case_number, ParameterReader& parameters);

// The design variables with their search intervals. Table 1's box by default; parameters
// <variable>_min and <variable>_max (k1_min=1e6,phi10_max=0.2) narrow an interval within it, as
// GOOD's user narrowed the intervals between runs (Section 3.1).
struct RobotApr20Box {
  std::vector<Variable> variables;
  std::vector<double> lower, upper;
};
RobotApr20Box robot_apr20_table1_box(bool spring2);
// Table 1's box with the parameters above applied; throws std::invalid_argument for an end
// outside Table 1's interval or a lower end above the upper one.
RobotApr20Box read_robot_apr20_box(const RobotApr20Config& config, ParameterReader& parameters);

// The registry's factory: the problem of read_robot_apr20_config's configuration over the box
// of read_robot_apr20_box. A best known design outside that box is not given.
Problem make_robot_apr20(int case_number, ParameterReader& parameters);

// 1..4 for ids robot-apr20-case1..4 (with or without parameters after ':'), nullopt otherwise.
std::optional<int> robot_apr20_case_of(std::string_view problem_id);

// The configuration behind a robot problem id, so that RobotApr20Model(config) evaluates what
// make_problem(id) does. Throws std::invalid_argument for another id or a bad parameter.
RobotApr20Config robot_apr20_config_of(std::string_view problem_id);

}  // namespace gfo
