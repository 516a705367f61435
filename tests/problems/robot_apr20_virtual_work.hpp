// The APR 20 robot by virtual work: an independent formulation of the force at joint C, for
// checking the closed form of problems/robot_apr20/robot_apr20.cpp. Test-only: it is slow (a few
// dozen energy evaluations per force) and its only use is to check the fast model, which users
// call.
//
// The mechanism with its two springs is conservative. At a position C of the joint between
// links 6 and 8, the force F that must be applied at C to hold the robot still is the gradient
// of the total potential energy with respect to C's coordinates: F . dC = dV for every small
// displacement (the paper's convention: F is the force applied to the mechanism at C, so that
// with no springs F = (0, weight) pushes up).
//
// V is written from the geometry alone, in the coordinate system Z(x, y) of the paper's Fig. 2,
// without the joint angles phi1, phi2, the equations (1)-(13) or anything of the closed form:
//   - The parallelogram ACBD: A on link 5 at |ZA| = a, C on link 6 at |AC| = l6, D at the end of
//     link 5 (|ZD| = l5 = a + l8), B on link 7 at |DB| = b = l6, link 8 from C to B parallel to
//     link 5. A is found from C as the intersection of the circles |A| = a and |C - A| = l6, on
//     the side counter-clockwise from C seen from Z (the posture of the paper's working area).
//   - Centres of gravity: T5 at p along ZD, T6 at q along AC, T7 at d along DB, T8 at c along
//     CB. Their weights m g act in -y.
//   - Spring 1 (Fig. 4): lever end T on link 5 at e1 from Z, turned by -phi10 from ZD; anchor
//     V1 = (-lx1, ly1) on the base. The spring rod of length l1T = |Z V1| + tm1 (15) runs from T
//     through V1, and the spring sits between V1 and the rod's end, so its length is
//     l1T - |V1 - T| and its energy k1/2 (l1T - |V1 - T| - l01)^2.
//   - Spring 2 (Fig. 3): the lower pulley at Z turns with link 7 (a belt over pulleys of equal
//     diameter), its lever end W at e2 from Z, turned by pi - phi20 from DB; anchor
//     V2 = (-lx2, ly2). Rod l2T = |V2 - (0, -e2)| + tm2 (16), the anchor's distance from the
//     lever end pointing straight down; energy k2/2 (l2T - |V2 - W| - l02)^2.
// These placements of V1, T, V2, W are the geometric reading of (5b), (5c), (6b), (6c): the
// printed (b1, b2) is V1 - T and (a2, -a1) is W - V2. Only the distances |V - T|, |V - W| enter
// the energy, and the energy does not depend on how the paper's arctans are read.
//
// The gradient is taken numerically, by central differences refined by Richardson
// extrapolation (see robot_apr20_virtual_work.cpp for the step).
#pragma once

#include <span>
#include <vector>

#include <gfo/problems/robot_apr20.hpp>

namespace gfo::virtual_work {

struct Vec2 {
  double x = 0.0, y = 0.0;
};

// The points of the mechanism at one position of C, in m.
struct Pose {
  Vec2 a, c, d, b;                            // joints A, C, D, B (Z is the origin)
  Vec2 t5, t6, t7, t8;                        // centres of gravity of links 5-8
  Vec2 lever1, anchor1, lever2, anchor2;      // T, V1, W, V2
  double spring1_length_m, spring2_length_m;  // l1T - |V1 - T|, l2T - |V2 - W|
};

// Potential energy in J, split by origin (gravity relative to y = 0).
struct Energy {
  double gravity = 0.0, spring1 = 0.0, spring2 = 0.0;
  double total() const { return gravity + spring1 + spring2; }
};

// The force at C, in N, from each part of the energy, and the Richardson error estimate of the
// total (the change made by the last extrapolation step, per component).
struct Force {
  Vec2 gravity, spring1, spring2;
  Vec2 error_estimate;
  Vec2 total() const {
    return {gravity.x + spring1.x + spring2.x, gravity.y + spring1.y + spring2.y};
  }
};

class Apr20Energy {
 public:
  // `design` as for RobotApr20Model (10 values, 5 without spring 2). Throws
  // std::invalid_argument for a design of the wrong size or a configuration that is not the
  // parallelogram the model assumes (l6 = b and l5 = a + l8).
  Apr20Energy(const RobotApr20Config& config, std::span<const double> design);

  // Throws std::invalid_argument where C is out of the arm's reach.
  Pose pose(Vec2 c) const;
  Energy energy(Vec2 c) const;
  // grad V at C. Throws where C +- the largest difference step is out of reach.
  Force force(Vec2 c) const;
  bool has_spring2() const { return config_.spring2; }

 private:
  RobotApr20Config config_;
  std::vector<double> design_;
  double rod1_m_, rod2_m_;  // l1T, l2T
};

}  // namespace gfo::virtual_work
