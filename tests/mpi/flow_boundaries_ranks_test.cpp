// SPDX-License-Identifier: BSD-3-Clause
// Run under mpiexec -n 2: the general boundaries on two ranks. A jet through a disc patch into a walled box with a
// pressure outlet or a convective outflow on top, 20 steps, gives the same velocity on every face as on one rank, to
// the solver tolerance (1e-12): the boundary rows, the moving-wall terms and the outflow balance do not depend on the
// decomposition.
#include <gtest/gtest.h>
#include <petscsys.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "../unit/flow/jet_box.hpp"
#include "clumpflow/flow/fractional_step.hpp"

using namespace clumpflow;

namespace {

using FaceKey = std::array<PetscInt, 4>;  // d, i, j, k

/// Runs the jet 20 steps on `comm` and calls visit(key, value) for every owned face.
template <class Visit>
void run_jet(MPI_Comm comm, flow::FlowBoundary top, Visit&& visit) {
  test::JetBox jet(comm, top);
  flow::FractionalStep solver(jet.layout, 0.01, 0.05, jet.boundaries);
  for (int n = 0; n < 20; ++n) solver.step();
  const flow::StagArrayRead u(jet.layout.face_dm(), solver.velocity());
  for (int d = 0; d < 3; ++d) {
    flow::for_each_owned_face(jet.layout, d, [&](const flow::Index3& f) {
      visit(FaceKey{d, f[0], f[1], f[2]}, u.get()[f[2]][f[1]][f[0]][jet.layout.face_slot(d)]);
    });
  }
}

/// Largest |u_2 ranks - u_1 rank| over all faces relative to the largest |u_1 rank|.
double rank_difference(flow::FlowBoundary top) {
  PetscMPIInt rank = 0;
  MPI_Comm_rank(PETSC_COMM_WORLD, &rank);
  std::vector<double> flat;  // rank 0's serial run, sent to all: (d, i, j, k, value) per face
  if (rank == 0) {
    run_jet(PETSC_COMM_SELF, top, [&](const FaceKey& key, double value) {
      for (const PetscInt index : key) flat.push_back(static_cast<double>(index));
      flat.push_back(value);
    });
  }
  long count = static_cast<long>(flat.size());
  MPI_Bcast(&count, 1, MPI_LONG, 0, PETSC_COMM_WORLD);
  flat.resize(static_cast<std::size_t>(count));
  MPI_Bcast(flat.data(), static_cast<int>(count), MPI_DOUBLE, 0, PETSC_COMM_WORLD);
  std::map<FaceKey, double> serial;
  double largest = 0.0;
  for (std::size_t at = 0; at + 4 < flat.size(); at += 5) {
    serial[{PetscInt(flat[at]), PetscInt(flat[at + 1]), PetscInt(flat[at + 2]), PetscInt(flat[at + 3])}] = flat[at + 4];
    largest = std::max(largest, std::abs(flat[at + 4]));
  }
  double worst = 0.0;
  run_jet(PETSC_COMM_WORLD, top, [&](const FaceKey& key, double value) { worst = std::max(worst, std::abs(value - serial.at(key))); });
  double global = 0.0;
  MPI_Allreduce(&worst, &global, 1, MPI_DOUBLE, MPI_MAX, PETSC_COMM_WORLD);
  return global / largest;
}

}  // namespace

TEST(FlowBoundariesRanks, AJetIsTheSameOnTwoRanksAsOnOne) {
  PetscMPIInt size = 0, rank = 0;
  MPI_Comm_size(PETSC_COMM_WORLD, &size);
  MPI_Comm_rank(PETSC_COMM_WORLD, &rank);
  ASSERT_GE(size, 2) << "run this executable with mpiexec -n 2";
  PetscOptionsSetValue(nullptr, "-flow_velocity_ksp_rtol", "1e-12");
  PetscOptionsSetValue(nullptr, "-flow_pressure_ksp_rtol", "1e-12");
  for (const auto top : {flow::FlowBoundary::pressure_outlet, flow::FlowBoundary::convective_outflow}) {
    const double difference = rank_difference(top);
    const char* name = top == flow::FlowBoundary::pressure_outlet ? "pressure outlet" : "convective outflow";
    if (rank == 0) std::printf("jet, %s on top: max |u(2 ranks) - u(1 rank)| / max |u| = %.2e\n", name, difference);
    EXPECT_LT(difference, 1e-10);
  }
  PetscOptionsClearValue(nullptr, "-flow_velocity_ksp_rtol");
  PetscOptionsClearValue(nullptr, "-flow_pressure_ksp_rtol");
}
