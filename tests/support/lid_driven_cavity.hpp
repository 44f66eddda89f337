// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The lid-driven square cavity of Ghia, Ghia & Shin (1982) on the fluid core: [0, 1]^2, no-slip walls, the lid y = 1
// moving at u = 1, nu = 1/Re; two cells across z between free-slip walls, so the flow is exactly two-dimensional.
// Runs to a steady state and compares the centre-line velocities with the paper's Tables I and II
// (tests/data/references/ghia_1982_cavity.csv).
#include <petscvec.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "clumpflow/core/petsc_check.hpp"
#include "clumpflow/flow/fractional_step.hpp"
#include "clumpflow/flow/stag_arrays.hpp"

namespace clumpflow::test {

struct CavityComparison {
  double largest_u_deviation = 0.0;  ///< max |u - u_Ghia| over Table I's interior points, in lid speeds
  double largest_v_deviation = 0.0;  ///< max |v - v_Ghia| over Table II's interior points
  double time = 0.0;                 ///< simulated time at the end
  double last_change = 0.0;          ///< max |u(t) - u(t - 1)| at the end (steadiness)
  long steps = 0;
};

/// Linear interpolation of the samples (positions ascending) at x.
inline double interpolate(const std::vector<std::pair<double, double>>& samples, double x) {
  const auto upper = std::lower_bound(samples.begin(), samples.end(), std::pair{x, -1e300});
  if (upper == samples.begin()) return upper->second;
  if (upper == samples.end()) return samples.back().second;
  const auto lower = upper - 1;
  return lower->second + (upper->second - lower->second) * (x - lower->first) / (upper->first - lower->first);
}

/// Ghia's points of one profile ("u_vertical_centreline" or "v_horizontal_centreline") at one Re: (position, velocity).
inline std::vector<std::pair<double, double>> ghia_profile(double reynolds, const std::string& profile) {
  const std::string path = std::string(CLUMPFLOW_REFERENCE_DATA_DIR) + "/ghia_1982_cavity.csv";
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::vector<std::pair<double, double>> points;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::string re, name, position, velocity;
    std::getline(row, re, ','), std::getline(row, name, ','), std::getline(row, position, ','), std::getline(row, velocity, ',');
    if (std::stod(re) == reynolds && name == profile) points.emplace_back(std::stod(position), std::stod(velocity));
  }
  std::sort(points.begin(), points.end());
  if (points.size() != 17) throw std::runtime_error(path + ": expected Ghia's 17 points of " + profile);  // Tables I and II
  return points;
}

/// n x n cells, dt = cfl h; runs until the velocity changes by less than `steady` per unit time (checked once per
/// unit time) or `max_time`.
inline CavityComparison run_cavity(int n, double reynolds, double cfl, double steady, double max_time) {
  const double h = 1.0 / n;
  const auto side = flow::make_stretched_axis({0.0, 1.0, 0.0, 1.0, h, 1.0}, "x");
  const auto thin = flow::make_stretched_axis({0.0, 2.0 * h, 0.0, 2.0 * h, h, 1.0}, "z");  // DMStag needs two cells
  const flow::StaggeredLayout layout(PETSC_COMM_SELF, {side, side, thin}, {false, false, false});
  flow::FlowBoundaries walls;
  for (int a = 0; a < 2; ++a) walls.face[static_cast<std::size_t>(a)][0].kind = walls.face[static_cast<std::size_t>(a)][1].kind = flow::FlowBoundary::no_slip_wall;
  walls.face[1][1].velocity = Eigen::Vector3d(1.0, 0.0, 0.0);  // the lid
  const double dt = cfl * h;
  flow::FractionalStep solver(layout, 1.0 / reynolds, dt, walls);
  CLUMPFLOW_PETSC(VecZeroEntries(solver.velocity()));
  Vec previous = nullptr;
  CLUMPFLOW_PETSC(VecDuplicate(solver.velocity(), &previous));
  CLUMPFLOW_PETSC(VecCopy(solver.velocity(), previous));
  CavityComparison result;
  const long steps_per_check = std::lround(1.0 / dt);
  const long max_steps = std::lround(max_time / dt);
  while (result.steps < max_steps) {
    solver.step();
    ++result.steps;
    if (result.steps % steps_per_check == 0) {
      CLUMPFLOW_PETSC(VecAXPY(previous, -1.0, solver.velocity()));
      CLUMPFLOW_PETSC(VecNorm(previous, NORM_INFINITY, &result.last_change));
      CLUMPFLOW_PETSC(VecCopy(solver.velocity(), previous));
      if (result.last_change < steady) break;
    }
  }
  VecDestroy(&previous);
  result.time = solver.time();
  // centre lines: u-faces at x = 0.5 (face n/2) over the cell centres in y, v-faces at y = 0.5 over x, with the wall
  // values at the ends
  std::vector<std::pair<double, double>> u_line{{0.0, 0.0}}, v_line{{0.0, 0.0}};
  {
    const flow::StagArrayRead u(layout.face_dm(), solver.velocity());
    for (PetscInt m = 0; m < n; ++m) {
      u_line.emplace_back(layout.centre(1, m), u.get()[0][m][n / 2][layout.face_slot(0)]);
      v_line.emplace_back(layout.centre(0, m), u.get()[0][n / 2][m][layout.face_slot(1)]);
    }
  }
  u_line.emplace_back(1.0, 1.0);
  v_line.emplace_back(1.0, 0.0);
  for (const auto& [y, u_ghia] : ghia_profile(reynolds, "u_vertical_centreline")) {
    if (y > 0.0 && y < 1.0) result.largest_u_deviation = std::max(result.largest_u_deviation, std::abs(interpolate(u_line, y) - u_ghia));
  }
  for (const auto& [x, v_ghia] : ghia_profile(reynolds, "v_horizontal_centreline")) {
    if (x > 0.0 && x < 1.0) result.largest_v_deviation = std::max(result.largest_v_deviation, std::abs(interpolate(v_line, x) - v_ghia));
  }
  return result;
}

}  // namespace clumpflow::test
