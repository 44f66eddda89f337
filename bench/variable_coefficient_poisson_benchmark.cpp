// SPDX-License-Identifier: BSD-3-Clause
// The cost of a changing face coefficient in the pressure Poisson solver (docs/flow.md, "Variable coefficient"): on an
// n^3 box (all Neumann, geometric multigrid, rtol 1e-6 as in the fractional step) a moving ε bump is set and the
// equation solved, `steps` times; prints the median wall time of set_face_coefficient, of the solve after it (which
// includes the preconditioner's set-up anew) and of a constant-coefficient solve for reference.
// Run: build/bench/variable_coefficient_poisson_benchmark [n = 64] [steps = 7]   (mpiexec -n 2 ... works too)
#include <petscksp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <vector>

#include "clumpflow/flow/face_loops.hpp"
#include "clumpflow/flow/pressure_poisson.hpp"
#include "clumpflow/flow/stag_arrays.hpp"

using namespace clumpflow;

namespace {

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  return values[values.size() / 2];
}

/// ε = 1 - 0.5 exp(-|x - c|^2 / 0.2^2) with the bump's centre moving along x with the step.
void fill_coefficient(const flow::StaggeredLayout& layout, Vec faces, int step) {
  const double cx = 0.3 + 0.05 * step;
  const flow::StagArrayWrite array(layout.face_dm(), faces);
  for (int d = 0; d < 3; ++d)
    flow::for_each_owned_face(layout, d, [&](const flow::Index3& f) {
      std::array<double, 3> x{};
      for (int a = 0; a < 3; ++a) {  // the face's position along d (the closing face n has no centre), the centres across
        const PetscInt index = f[static_cast<std::size_t>(a)];
        x[static_cast<std::size_t>(a)] = a == d ? layout.face_position(a, index) : layout.centre(a, index);
      }
      const double r2 = (x[0] - cx) * (x[0] - cx) + (x[1] - 0.5) * (x[1] - 0.5) + (x[2] - 0.5) * (x[2] - 0.5);
      array.get()[f[2]][f[1]][f[0]][layout.face_slot(d)] = 1.0 - 0.5 * std::exp(-r2 / 0.04);
    });
}

}  // namespace

int main(int argc, char** argv) {
  const int n = argc > 1 ? std::atoi(argv[1]) : 64;
  const int steps = std::max(2, argc > 2 ? std::atoi(argv[2]) : 7);  // the first step is timed apart
  PetscInitialize(&argc, &argv, nullptr, nullptr);
  {
    const auto axis = flow::make_stretched_axis({0.0, 1.0, 0.0, 1.0, 1.0 / n, 1.0}, "bench");
    const flow::StaggeredLayout layout(PETSC_COMM_WORLD, {axis, axis, axis});
    flow::PressurePoisson constant(layout, flow::PressureBoundaries{}, 1e-6), variable(layout, flow::PressureBoundaries{}, 1e-6);
    Vec epsilon = nullptr, f = nullptr, p = nullptr;
    DMCreateGlobalVector(layout.face_dm(), &epsilon);
    DMCreateGlobalVector(layout.cell_dm(), &f);
    DMCreateGlobalVector(layout.cell_dm(), &p);
    {
      const flow::StagArrayWrite a(layout.cell_dm(), f);
      flow::for_each_owned_cell(layout, [&](const flow::Index3& c) {
        a.get()[c[2]][c[1]][c[0]][layout.cell_slot()] = std::cos(std::numbers::pi * layout.centre(0, c[0])) * std::sin(3.0 * layout.centre(1, c[1]));
      });
    }
    std::vector<double> set_times, solve_times, constant_times;
    PetscInt iterations = 0, constant_iterations = 0;
    double first_set = 0.0;
    for (int step = 0; step < steps; ++step) {
      fill_coefficient(layout, epsilon, step);
      double start = MPI_Wtime();
      variable.set_face_coefficient(epsilon);
      const double set = MPI_Wtime() - start;
      if (step == 0) first_set = set;
      else set_times.push_back(set);
      VecZeroEntries(p);
      start = MPI_Wtime();
      iterations = variable.solve(f, p).iterations;
      solve_times.push_back(MPI_Wtime() - start);
      VecZeroEntries(p);
      start = MPI_Wtime();
      constant_iterations = constant.solve(f, p).iterations;
      constant_times.push_back(MPI_Wtime() - start);
    }
    PetscPrintf(PETSC_COMM_WORLD,
                "%d^3 cells, %d steps: set_face_coefficient %.4f s (first call, builds the restriction: %.4f s); solve after it %.4f s "
                "(%d iterations); constant-coefficient solve %.4f s (%d iterations)\n",
                n, steps, median(set_times), first_set, median(solve_times), int(iterations), median(constant_times), int(constant_iterations));
    VecDestroy(&epsilon);
    VecDestroy(&f);
    VecDestroy(&p);
  }
  PetscFinalize();
  return 0;
}
