// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Manufactured solutions of the variable-coefficient Poisson equation div(ε grad p) = f on [0, 1]^3, shared by the
// one-rank unit tests and the two-rank mpi tests: p the cosine (all Neumann) or sine (all Dirichlet) solution of
// poisson_test_problems.hpp, ε = 1 - 0.5 exp(-|x - x0|^2 / w^2) (from 0.5 to 1, off-centre on every axis, so no
// symmetry of the box cancels a term of grad ε . grad p or the sum of V f), and f = ε lap p + grad ε . grad p
// evaluated exactly at the cell centres.

#include <array>
#include <cmath>
#include <functional>
#include <numbers>

#include "clumpflow/flow/face_loops.hpp"
#include "clumpflow/flow/pressure_poisson.hpp"
#include "clumpflow/flow/stag_arrays.hpp"
#include "clumpflow/flow/staggered_layout.hpp"

namespace clumpflow::test {

using Point = std::array<double, 3>;

/// ε = 1 - a exp(-|x - x0|^2 / w^2), a = 0.5, x0 = (0.45, 0.55, 0.4), w = 0.3.
struct GaussianCoefficient {
  static constexpr double depth = 0.5;
  static constexpr Point centre = {0.45, 0.55, 0.4};
  static constexpr double width = 0.3;
  [[nodiscard]] static double bump(const Point& x) {
    double r2 = 0.0;
    for (std::size_t a = 0; a < 3; ++a) r2 += (x[a] - centre[a]) * (x[a] - centre[a]);
    return std::exp(-r2 / (width * width));
  }
  [[nodiscard]] static double value(const Point& x) { return 1.0 - depth * bump(x); }
  /// d ε / d x_a = 2 a (x_a - x0_a) / w^2 exp(-|x - x0|^2 / w^2)
  [[nodiscard]] static Point gradient(const Point& x) {
    const double g = 2.0 * depth / (width * width) * bump(x);
    return {(x[0] - centre[0]) * g, (x[1] - centre[1]) * g, (x[2] - centre[2]) * g};
  }
};

/// p = cos(pi x) cos(pi y) cos(pi z): zero normal derivative on every face (all Neumann).
struct CosineSolution {
  [[nodiscard]] static double value(const Point& x) {
    const double pi = std::numbers::pi;
    return std::cos(pi * x[0]) * std::cos(pi * x[1]) * std::cos(pi * x[2]);
  }
  [[nodiscard]] static Point gradient(const Point& x) {
    const double pi = std::numbers::pi;
    const std::array<double, 3> c = {std::cos(pi * x[0]), std::cos(pi * x[1]), std::cos(pi * x[2])};
    const std::array<double, 3> s = {std::sin(pi * x[0]), std::sin(pi * x[1]), std::sin(pi * x[2])};
    return {-pi * s[0] * c[1] * c[2], -pi * c[0] * s[1] * c[2], -pi * c[0] * c[1] * s[2]};
  }
  [[nodiscard]] static double laplacian(const Point& x) { return -3.0 * std::numbers::pi * std::numbers::pi * value(x); }
};

/// p = sin(pi x) sin(pi y) sin(pi z): zero on every face (all Dirichlet).
struct SineSolution {
  [[nodiscard]] static double value(const Point& x) {
    const double pi = std::numbers::pi;
    return std::sin(pi * x[0]) * std::sin(pi * x[1]) * std::sin(pi * x[2]);
  }
  [[nodiscard]] static Point gradient(const Point& x) {
    const double pi = std::numbers::pi;
    const std::array<double, 3> c = {std::cos(pi * x[0]), std::cos(pi * x[1]), std::cos(pi * x[2])};
    const std::array<double, 3> s = {std::sin(pi * x[0]), std::sin(pi * x[1]), std::sin(pi * x[2])};
    return {pi * c[0] * s[1] * s[2], pi * s[0] * c[1] * s[2], pi * s[0] * s[1] * c[2]};
  }
  [[nodiscard]] static double laplacian(const Point& x) { return -3.0 * std::numbers::pi * std::numbers::pi * value(x); }
};

inline Point cell_centre(const flow::StaggeredLayout& layout, const flow::Index3& cell) {
  return {layout.centre(0, cell[0]), layout.centre(1, cell[1]), layout.centre(2, cell[2])};
}

/// The centre of the face normal to d with index `face` (the low face of cell `face`).
inline Point face_centre(const flow::StaggeredLayout& layout, int d, const flow::Index3& face) {
  Point x{};
  for (int a = 0; a < 3; ++a) {
    const PetscInt index = face[static_cast<std::size_t>(a)];
    x[static_cast<std::size_t>(a)] = a == d ? layout.face_position(a, index) : layout.centre(a, index);  // index n along d: the closing face
  }
  return x;
}

/// Sets every owned face of `faces` (a vector of layout.face_dm()) to coefficient(face centre).
inline void fill_face_coefficient(const flow::StaggeredLayout& layout, Vec faces, const std::function<double(const Point&)>& coefficient) {
  const flow::StagArrayWrite a(layout.face_dm(), faces);
  for (int d = 0; d < 3; ++d)
    flow::for_each_owned_face(layout, d, [&](const flow::Index3& f) {
      a.get()[f[2]][f[1]][f[0]][layout.face_slot(d)] = coefficient(face_centre(layout, d, f));
    });
}

struct VariableCoefficientResult {
  double max_error = 0.0;
  PetscInt iterations = 0;
  KSPConvergedReason reason = KSP_CONVERGED_ITERATING;
  double compatibility = 0.0;  ///< |sum V f| / sum V |f|: how far the discrete right-hand side is from the range
  PetscInt cells = 0;
};

/// Solves div(ε grad p) = f with the Gaussian ε and returns the max-norm error at the cell centres (all Neumann: of
/// the error less its mean). on_cell(cell, p), if given, sees each owned cell's solution (all Neumann: less its mean).
template <class Solution>
VariableCoefficientResult solve_variable_manufactured(MPI_Comm comm, const std::array<flow::StretchedAxis, 3>& axes,
                                                      const flow::PressureBoundaries& bc,
                                                      const std::function<void(const flow::Index3&, double)>& on_cell = {}) {
  const flow::StaggeredLayout layout(comm, axes);
  flow::PressurePoisson poisson(layout, bc);
  Vec epsilon = nullptr, f = nullptr, p = nullptr, e = nullptr;
  DMCreateGlobalVector(layout.face_dm(), &epsilon);
  DMCreateGlobalVector(layout.cell_dm(), &f);
  DMCreateGlobalVector(layout.cell_dm(), &p);
  DMCreateGlobalVector(layout.cell_dm(), &e);
  fill_face_coefficient(layout, epsilon, GaussianCoefficient::value);
  poisson.set_face_coefficient(epsilon);
  const PetscInt slot = layout.cell_slot();
  double sum = 0.0, magnitude = 0.0;
  {
    const flow::StagArrayWrite fa(layout.cell_dm(), f);
    flow::for_each_owned_cell(layout, [&](const flow::Index3& c) {
      const Point x = cell_centre(layout, c);
      const Point grad_eps = GaussianCoefficient::gradient(x), grad_p = Solution::gradient(x);
      // f = ε lap p + grad ε . grad p
      const double value =
          GaussianCoefficient::value(x) * Solution::laplacian(x) + grad_eps[0] * grad_p[0] + grad_eps[1] * grad_p[1] + grad_eps[2] * grad_p[2];
      fa.get()[c[2]][c[1]][c[0]][slot] = value;
      sum += layout.cell_volume(c[0], c[1], c[2]) * value;
      magnitude += layout.cell_volume(c[0], c[1], c[2]) * std::abs(value);
    });
  }
  const auto stats = poisson.solve(f, p);
  VariableCoefficientResult result;
  {
    const flow::StagArrayRead pa(layout.cell_dm(), p);
    const flow::StagArrayWrite ea(layout.cell_dm(), e);
    flow::for_each_owned_cell(layout, [&](const flow::Index3& c) {
      ea.get()[c[2]][c[1]][c[0]][slot] = pa.get()[c[2]][c[1]][c[0]][slot] - Solution::value(cell_centre(layout, c));
    });
  }
  PetscInt size = 0;
  VecGetSize(e, &size);
  result.cells = size;
  if (bc.all_neumann()) {
    PetscScalar error_sum = 0.0, p_sum = 0.0;
    VecSum(e, &error_sum);
    VecShift(e, -error_sum / static_cast<double>(size));
    VecSum(p, &p_sum);
    VecShift(p, -p_sum / static_cast<double>(size));
  }
  if (on_cell) {
    const flow::StagArrayRead pa(layout.cell_dm(), p);
    flow::for_each_owned_cell(layout, [&](const flow::Index3& c) { on_cell(c, pa.get()[c[2]][c[1]][c[0]][slot]); });
  }
  VecNorm(e, NORM_INFINITY, &result.max_error);
  result.iterations = stats.iterations;
  result.reason = stats.reason;
  double totals[2] = {sum, magnitude}, global[2] = {0.0, 0.0};
  MPI_Allreduce(totals, global, 2, MPI_DOUBLE, MPI_SUM, comm);
  result.compatibility = std::abs(global[0]) / global[1];
  for (Vec* v : {&epsilon, &f, &p, &e}) VecDestroy(v);
  return result;
}

}  // namespace clumpflow::test
