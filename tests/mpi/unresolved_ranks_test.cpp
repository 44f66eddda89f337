// SPDX-License-Identifier: BSD-3-Clause
// `clumpflow unresolved` on 1 and 2 ranks: the settling sphere of studies/unresolved/settling_sphere.yaml (5 ms, 500
// fluid steps) follows the same trajectory. Every rank runs the same DEM; the fluid is split by PETSc, so only the
// order of the sums over cells and the multigrid's per-rank smoothing differ: with tight solver tolerances (pressure
// 1e-12, viscous 1e-13) the particle state agrees to round-off. The differences are printed; 1e-12 relative is asserted.
// On 2 ranks a run to 2 ms resumed to 5 ms is the straight 2-rank run bit for bit (the checkpoint's PETSc part is
// written and read by both ranks).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "../integration/unresolved_scenes.hpp"
#include "clumpflow/dem_run/snapshot.hpp"
#include "scratch_directory.hpp"

namespace clumpflow::test {
namespace {

int run_ranks(int ranks, const std::string& scene, const std::string& out, const std::string& options = "") {
  const std::string command = std::string("OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 ") + CLUMPFLOW_MPIEXEC + " -n " +
                              std::to_string(ranks) + " --oversubscribe " + CLUMPFLOW_BINARY + " unresolved " + scene + " -o " + out +
                              " --quiet -unresolved_pressure_ksp_rtol 1e-12 -unresolved_velocity_ksp_rtol 1e-13 " + options + " > " + out + ".log 2>&1";
  return std::system(command.c_str());
}

double relative_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double difference = 0.0, scale = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) difference = std::max(difference, std::abs(a[k] - b[k])), scale = std::max(scale, std::abs(a[k]));
  return scale > 0.0 ? difference / scale : difference;
}

TEST(UnresolvedRanks, TwoRanksGiveTheTrajectoryOfOne) {
  const auto dir = fresh_scratch_directory("unresolved_ranks").string();
  const std::string scene = dir + "/settling.yaml";
  std::ofstream(scene) << settling_scene();
  ASSERT_EQ(run_ranks(1, scene, dir + "/one"), 0);
  ASSERT_EQ(run_ranks(2, scene, dir + "/two"), 0);
  double worst_position = 0.0, worst_velocity = 0.0, worst_fall = 0.0;
  const auto start = dem_run::read_snapshot(dir + "/one/particles_000000.h5");
  for (int k = 1; k <= 5; ++k) {
    const std::string name = "/particles_00000" + std::to_string(k) + ".h5";
    const auto one = dem_run::read_snapshot(dir + "/one" + name), two = dem_run::read_snapshot(dir + "/two" + name);
    ASSERT_EQ(one.step, two.step);
    worst_position = std::max(worst_position, relative_difference(one.position, two.position));
    worst_velocity = std::max(worst_velocity, relative_difference(one.velocity, two.velocity));
    // the distance fallen, a stricter scale than the position
    const double fall_one = start.position[2] - one.position[2], fall_two = start.position[2] - two.position[2];
    worst_fall = std::max(worst_fall, std::abs(fall_one - fall_two) / fall_one);
  }
  std::printf("1 rank against 2: position %.2e, velocity %.2e, distance fallen %.2e (relative, worst of 5 snapshots)\n", worst_position,
              worst_velocity, worst_fall);
  EXPECT_LT(worst_position, 1e-12);
  EXPECT_LT(worst_velocity, 1e-12);
  EXPECT_LT(worst_fall, 1e-12);

  SettlingOptions shorter;
  shorter.end = "0.002";
  shorter.output = "output: {fields: 0.0025, average_from: 0.001}\n";  // averages started before the checkpoint
  SettlingOptions longer = shorter;
  longer.end = "0.005";
  std::ofstream(scene) << settling_scene(longer);
  ASSERT_EQ(run_ranks(2, scene, dir + "/straight"), 0);
  std::ofstream(scene) << settling_scene(shorter);
  ASSERT_EQ(run_ranks(2, scene, dir + "/staged"), 0);
  std::ofstream(scene) << settling_scene(longer);
  ASSERT_EQ(run_ranks(2, scene, dir + "/staged", "--resume"), 0);
  EXPECT_EQ(checkpoint_difference(dir + "/straight/checkpoint.h5", dir + "/staged/checkpoint.h5"), "");
}

}  // namespace
}  // namespace clumpflow::test
