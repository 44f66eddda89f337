// SPDX-License-Identifier: BSD-3-Clause
// `clumpflow ibm`: bad scenes and options are refused before anything is written; a short run writes a
// consistent summary, force history and fields; a run that goes unstable stops at once and says why.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>
#include <vector>

#include <csignal>
#include <chrono>

#include "cli_runner.hpp"
#include "ibm_scene_runner.hpp"

namespace clumpflow::test {
namespace {

// A sphere at Re = 20 on a coarse grid (h = d_V/6, domain +-2.5 d_V): seconds on one core.
const char* kSmallScene =
    "body:\n"
    "  sphere: {diameter: 1}\n"
    "flow: {reynolds: 20}\n"
    "domain: {upstream: 2.5, downstream: 4, lateral: 2.5}\n"
    "resolution: 6\n"
    "end: {max_time: 1.0, check_interval: 0.25}\n";

std::string fmt_dims(const nlohmann::json& cells) {
  return "Dimensions=\"" + std::to_string(cells[2].get<int>()) + " " + std::to_string(cells[1].get<int>()) + " " + std::to_string(cells[0].get<int>()) + " 3\"";
}

/// Writes `text` to DIR/NAME.yaml, runs `ibm` on it (with `options`) into DIR/NAME and expects a refusal: exit
/// status 2, every one of `messages` in stderr, and no output folder.
void expect_scene_refused(const std::string& dir, const std::string& name, const std::string& text, const std::vector<std::string>& messages,
                          const std::string& options = "") {
  const auto scene = write_file(dir, name + ".yaml", text);
  const auto result = run_clumpflow("ibm " + scene + " -o " + dir + "/" + name + " --quiet " + options);
  EXPECT_EQ(result.exit_status, 2) << name;
  for (const auto& message : messages) EXPECT_NE(result.err.find(message), std::string::npos) << result.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/" + name)) << name;
}

TEST(IbmCli, UnknownSceneKeyIsRefusedWithItsLineAndNothingIsWritten) {
  expect_scene_refused(make_temp_directory("ibm_bad_key"), "scene", std::string(kSmallScene) + "resolutoin: 8\n",
                       {"scene.yaml:7:1 (resolutoin): got 'resolutoin', expected one of the keys"});
}

TEST(IbmCli, BadValuesNameTheKeyAndTheExpectation) {
  const auto dir = make_temp_directory("ibm_bad_value");
  const auto scene = write_file(dir, "scene.yaml", "body: {sphere: {diameter: -1}}\nflow: {reynolds: 20}\n");
  const auto result = run_clumpflow("ibm " + scene + " -o " + dir + "/out");
  EXPECT_EQ(result.exit_status, 2);
  EXPECT_NE(result.err.find("(body.sphere.diameter): got '-1', expected a number > 0"), std::string::npos) << result.err;
  const auto two_bodies = write_file(dir, "two.yaml", "body: {sphere: {diameter: 1}, clump: x.txt}\nflow: {reynolds: 20}\n");
  EXPECT_EQ(run_clumpflow("ibm " + two_bodies + " -o " + dir + "/out").exit_status, 2);
  EXPECT_FALSE(std::filesystem::exists(dir + "/out"));
}

TEST(IbmCli, ADomainTooSmallForTheBodyIsRefused) {
  expect_scene_refused(make_temp_directory("ibm_small_domain"), "scene",
                       "body: {sphere: {diameter: 1}}\nflow: {reynolds: 20}\ndomain: {upstream: 0.5}\n", {"domain.upstream/downstream"});
}

// A sphere smaller than the marker retraction (0.3 h) cannot be carried by the grid: the refusal names the sphere,
// its radius and the resolution, not an internal bound.
TEST(IbmCli, ASphereTooSmallForTheGridIsNamed) {
  const auto dir = make_temp_directory("ibm_tiny_sphere");
  write_file(dir, "tiny.txt", "0 0 0 0.002\n0.003 0 0 0.00002\n");  // d_V 4.0 mm; sphere 2 is 0.005 d_V, 0.3 h = 0.0375 d_V
  expect_scene_refused(dir, "scene", "body:\n  clump: tiny.txt\nflow: {reynolds: 20}\nresolution: 8\nend: {max_time: 0.1}\n",
                       {"sphere 2 of 2 has radius 0.005", "marker retraction 0.3 h = 0.0375 d_V at resolution 8"});
}

TEST(IbmCli, AMisspeltPetscOptionIsRefused) {
  expect_scene_refused(make_temp_directory("ibm_bad_option"), "scene", kSmallScene, {"-ibm_pressure_ksp_rtoll: got '1e-3'"},
                       "-ibm_pressure_ksp_rtoll 1e-3");
}

// PETSc option values it cannot read, or reads as nan or inf (which fail a solver steps later), are bad input:
// exit 2, one line naming the option or PETSc's reading of the value, nothing written.
TEST(IbmCli, UnreadableOrNonFinitePetscOptionValuesAreRefused) {
  const auto dir = make_temp_directory("ibm_bad_option_value");
  expect_scene_refused(dir, "text", kSmallScene, {"PETSc options", "abc"}, "-ibm_pressure_ksp_rtol abc");
  expect_scene_refused(dir, "nan", kSmallScene, {"-ibm_pressure_ksp_rtol: got 'nan', expected a finite number"}, "-ibm_pressure_ksp_rtol nan");
  expect_scene_refused(dir, "inf", kSmallScene, {"-ibm_velocity_ksp_atol: got '-Inf', expected a finite number"}, "-ibm_velocity_ksp_atol -Inf");
}

TEST(IbmCli, AnUnknownPressureMultigridIsRefused) {
  expect_scene_refused(make_temp_directory("ibm_bad_multigrid"), "scene", kSmallScene,
                       {"-ibm_pressure_multigrid: got 'geometrix', expected geometric or algebraic"}, "-ibm_pressure_multigrid geometrix");
}

TEST(IbmCli, AShortRunWritesAConsistentSummaryHistoryAndFields) {
  const auto dir = make_temp_directory("ibm_run");
  const auto scene = write_file(dir, "scene.yaml", std::string(kSmallScene) + "output: {fields: true}\n");
  const auto result = run_clumpflow("ibm " + scene + " -o " + dir + "/out --quiet -ibm_pressure_ksp_rtol 1e-7");
  ASSERT_EQ(result.exit_status, 0) << result.err;
  const auto summary = nlohmann::json::parse(read_text(dir + "/out/summary.json"));
  EXPECT_EQ(summary["status"], "max_time_reached");
  const auto steps = summary["run"]["steps"].get<int>();
  // dt = CFL h / U = 0.4 / 6; t = 1 takes ceil(15) steps
  EXPECT_EQ(steps, 15);
  EXPECT_NEAR(summary["time_step"]["dt"].get<double>(), 0.4 / 6.0, 1e-15);
  // the sphere's exposed surface is pi d_V^2 exactly (marker areas are exact), its shadow pi/4
  EXPECT_NEAR(summary["body"]["exposed_surface_dv2"].get<double>(), M_PI, 1e-9);
  EXPECT_NEAR(summary["body"]["projected_area_dv2"].get<double>(), M_PI / 4, 1e-9);
  EXPECT_NEAR(summary["grid"]["blockage_ratio"].get<double>(), (M_PI / 4) / 25.0, 1e-9);
  EXPECT_NE(summary["petsc_options"].get<std::string>().find("-ibm_pressure_ksp_rtol 1e-7"), std::string::npos);
  // drag of the right sign and order (c_D of a sphere at Re = 20 is 2.7; a coarse, confined, young flow: 1..10),
  // lift zero by symmetry up to the marker lattice's asymmetry (< 2 % of the drag at h = d_V/6)
  const auto last = summary["results"]["last_step"];
  EXPECT_GT(last["c_d"].get<double>(), 1.0);
  EXPECT_LT(last["c_d"].get<double>(), 10.0);
  EXPECT_LT(std::abs(last["c_l_y"].get<double>()), 0.02 * last["c_d"].get<double>());
  EXPECT_LT(std::abs(last["c_l_z"].get<double>()), 0.02 * last["c_d"].get<double>());
  // the control-volume momentum balance gives the same drag: both are second-order discretisations of one
  // conservation law, so at h = d_V/6 they may differ by O((h/d_V)^2) ~ 3 %
  EXPECT_LT(std::abs(summary["results"]["control_volume_last_step"]["relative_difference_c_d"].get<double>()), 0.03);
  // one history row per step, plus the header
  std::ifstream history(dir + "/out/forces.csv");
  int rows = 0;
  for (std::string line; std::getline(history, line);) ++rows;
  EXPECT_EQ(rows, steps + 1);
  // fields: XDMF naming the HDF5 datasets with the grid's dimensions
  const auto cells = summary["grid"]["cells_per_axis"];
  const auto xdmf = read_text(dir + "/out/fields.xdmf");
  EXPECT_NE(xdmf.find(fmt_dims(cells)), std::string::npos) << xdmf;
  EXPECT_NE(xdmf.find("fields.h5:/velocity"), std::string::npos);
  EXPECT_TRUE(std::filesystem::file_size(dir + "/out/fields.h5") > 8u * 4u * cells[0].get<std::size_t>() * cells[1].get<std::size_t>() * cells[2].get<std::size_t>());
}

TEST(IbmCli, AMeshSphereDragsLikeTheAnalyticSphere) {
  // the 320-triangle icosphere has the sphere's d_V by construction of the run (it scales by d_V): on the same grid
  // its drag must match the analytic sphere's up to the facets (its surface is 1.0 % above a sphere's, which
  // changes the skin friction by about that) and the different marker layouts: 3 % is asserted
  const auto dir = make_temp_directory("ibm_mesh");
  const auto sphere = write_file(dir, "sphere.yaml", kSmallScene);
  std::string mesh_scene = kSmallScene;
  mesh_scene.replace(mesh_scene.find("sphere: {diameter: 1}"), 21, "mesh: " + source_path("studies/clumps/icosphere.stl"));
  const auto mesh = write_file(dir, "mesh.yaml", mesh_scene);
  ASSERT_EQ(run_clumpflow("ibm " + sphere + " -o " + dir + "/sphere --quiet").exit_status, 0);
  const auto result = run_clumpflow("ibm " + mesh + " -o " + dir + "/mesh --quiet");
  ASSERT_EQ(result.exit_status, 0) << result.err;
  const auto c_sphere = nlohmann::json::parse(read_text(dir + "/sphere/summary.json"))["results"]["last_step"]["c_d"].get<double>();
  const auto mesh_summary = nlohmann::json::parse(read_text(dir + "/mesh/summary.json"));
  const auto c_mesh = mesh_summary["results"]["last_step"]["c_d"].get<double>();
  EXPECT_NEAR(c_mesh / c_sphere, 1.0, 0.03) << c_mesh << " vs " << c_sphere;
  EXPECT_NEAR(mesh_summary["body"]["projected_area_dv2"].get<double>(), M_PI / 4, 0.02 * M_PI / 4);
}

TEST(IbmCli, PeriodicSidesGiveTheDragOfTheMirroredFreeSlipBox) {
  // free-slip walls at y, z = +-L are mirrors: for a body symmetric about y = 0 and z = 0 they give the flow of the
  // periodic array of period 2 L, which is what periodic sides on [-L, L] compute, and on a grid symmetric about the
  // body the two discrete problems coincide. They differ only through the flow's part that is not mirror-symmetric,
  // set by the marker lattice (lift/drag ~ 5e-4 here), whose effect on the drag is of second order (~ 3e-7), and
  // through the solver tolerances (pressure rtol 1e-6 moves c_D by ~ 1e-6, docs/ibm.md): 1e-5 is asserted
  // (measured: 4e-9)
  const auto dir = make_temp_directory("ibm_periodic");
  std::string periodic_scene = kSmallScene;
  periodic_scene.replace(periodic_scene.find("lateral: 2.5}"), 13, "lateral: 2.5, lateral_boundary: periodic}");
  const auto walls = write_file(dir, "walls.yaml", kSmallScene);
  const auto periodic = write_file(dir, "periodic.yaml", periodic_scene);
  ASSERT_EQ(run_clumpflow("ibm " + walls + " -o " + dir + "/walls --quiet").exit_status, 0);
  const auto result = run_clumpflow("ibm " + periodic + " -o " + dir + "/periodic --quiet");
  ASSERT_EQ(result.exit_status, 0) << result.err;
  const auto c_walls = nlohmann::json::parse(read_text(dir + "/walls/summary.json"))["results"]["last_step"]["c_d"].get<double>();
  const auto summary = nlohmann::json::parse(read_text(dir + "/periodic/summary.json"));
  EXPECT_EQ(summary["scene"]["domain"]["lateral_boundary"], "periodic");
  const auto c_periodic = summary["results"]["last_step"]["c_d"].get<double>();
  std::printf("c_D free-slip box %.6f, periodic %.6f (relative %.2e)\n", c_walls, c_periodic, c_periodic / c_walls - 1.0);
  EXPECT_NEAR(c_periodic / c_walls, 1.0, 1e-5);
}

/// The force history without its last column (the step's wall time).
std::string history_without_timing(const std::string& path) {
  std::ifstream in(path);
  std::string kept;
  for (std::string line; std::getline(in, line);) kept += line.substr(0, line.rfind(',')) + "\n";
  return kept;
}

TEST(IbmCli, RunKilledAfterACheckpointResumesBitForBit) {
  const auto dir = make_temp_directory("ibm_resume");
  std::string text = kSmallScene;
  text.replace(text.find("max_time: 1.0"), 13, "max_time: 1.6");
  const auto scene = write_file(dir, "scene.yaml", text + "output: {checkpoint_interval: 0.3}\n");
  const auto reference = run_clumpflow("ibm " + scene + " -o " + dir + "/reference --quiet");
  ASSERT_EQ(reference.exit_status, 0) << reference.err;

  const std::string killed_dir = dir + "/killed";
  const BackgroundRun run = start_clumpflow("ibm " + scene + " -o " + killed_dir + " --quiet", dir);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (!std::filesystem::exists(killed_dir + "/checkpoint.h5") && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  ::kill(run.pid, SIGKILL);
  ASSERT_EQ(wait_for(run), 128 + SIGKILL) << "the run ended before it could be killed";
  EXPECT_FALSE(std::filesystem::exists(killed_dir + "/summary.json"));

  const auto resumed = run_clumpflow("ibm " + scene + " -o " + killed_dir + " --quiet --resume");
  ASSERT_EQ(resumed.exit_status, 0) << resumed.err;
  // every coefficient of every step (CV balance and solver iterations included) equal to the last digit written
  EXPECT_EQ(history_without_timing(killed_dir + "/forces.csv"), history_without_timing(dir + "/reference/forces.csv"));
  const auto a = nlohmann::json::parse(read_text(dir + "/reference/summary.json"));
  const auto b = nlohmann::json::parse(read_text(killed_dir + "/summary.json"));
  EXPECT_EQ(a["results"]["c_d"], b["results"]["c_d"]);
  EXPECT_EQ(a["run"]["steps"], b["run"]["steps"]);
  EXPECT_GT(b["run"]["resumed_from_step"].get<int>(), 0);
  EXPECT_EQ(b["resumed"], true);
}

TEST(IbmCli, AResumeOfAnotherSceneOrWithoutACheckpointIsRefused) {
  const auto dir = make_temp_directory("ibm_resume_bad");
  const auto scene = write_file(dir, "scene.yaml", kSmallScene);
  const auto none = run_clumpflow("ibm " + scene + " -o " + dir + "/none --quiet --resume");
  EXPECT_EQ(none.exit_status, 2);
  EXPECT_NE(none.err.find("checkpoint.h5"), std::string::npos) << none.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/none"));
  ASSERT_EQ(run_clumpflow("ibm " + scene + " -o " + dir + "/out --quiet").exit_status, 0);
  std::string changed = kSmallScene;
  changed.replace(changed.find("reynolds: 20"), 12, "reynolds: 30");
  const auto other = write_file(dir, "other.yaml", changed);
  const auto refused = run_clumpflow("ibm " + other + " -o " + dir + "/out --quiet --resume");
  EXPECT_EQ(refused.exit_status, 2);
  EXPECT_NE(refused.err.find("reynolds: got '30.0'"), std::string::npos) << refused.err;
  EXPECT_NE(refused.err.find("value 20.0"), std::string::npos) << refused.err;
}

// The output-folder policy every run command shares (core/run_folder.hpp): <scene stem>_output by default, a used
// folder refused (exit 2, the old run untouched) unless --overwrite, and --resume with --overwrite is no command.
TEST(IbmCli, AUsedOutputFolderIsRefusedUnlessOverwrittenAndTheDefaultIsTheSceneStemOutput) {
  const auto dir = make_temp_directory("ibm_folder_policy");
  std::string text = kSmallScene;
  text.replace(text.find("max_time: 1.0"), 13, "max_time: 0.2");
  const auto scene = write_file(dir, "short.yaml", text);
  ASSERT_EQ(run_clumpflow("ibm " + scene + " --quiet").exit_status, 0);
  const std::string folder = dir + "/short_output";
  ASSERT_TRUE(std::filesystem::exists(folder + "/summary.json"));
  const std::string before = read_text(folder + "/summary.json");
  const auto summary = nlohmann::json::parse(before);  // the keys every run command writes alike (core/run_summary.hpp)
  EXPECT_EQ(summary["command"], "ibm");
  EXPECT_EQ(summary["status"], "max_time_reached");
  EXPECT_EQ(summary["resumed"], false);
  EXPECT_EQ(summary["scene_file"], scene);
  EXPECT_EQ(summary["output_folder"], folder);
  EXPECT_GT(summary["wall_seconds"].get<double>(), 0.0);
  const auto again = run_clumpflow("ibm " + scene + " --quiet");
  EXPECT_EQ(again.exit_status, 2);
  EXPECT_NE(again.err.find("--resume continues it, --overwrite replaces it"), std::string::npos) << again.err;
  EXPECT_EQ(read_text(folder + "/summary.json"), before);
  const auto replaced = run_clumpflow("ibm " + scene + " --progress-interval 0 --overwrite");
  EXPECT_EQ(replaced.exit_status, 0) << replaced.err;
  EXPECT_EQ(run_clumpflow("ibm " + scene + " --quiet --resume --overwrite").exit_status, 2);
  EXPECT_EQ(run_clumpflow("ibm " + scene + " --quiet --progress-interval 1 --overwrite").exit_status, 2);
}

// A wake perturbation changes nothing before it starts (rows equal to the last digit to those of the run without
// it), changes the lift once it acts, is echoed in summary.json, and a bad one is refused naming its key.
TEST(IbmCli, AWakePerturbationActsFromItsStartOnlyAndABadOneIsRefused) {
  const auto dir = make_temp_directory("ibm_perturbation");
  const std::string perturbation =
      "perturbation: {start: 0.5, duration: 0.2, acceleration: [0, 0.5, 0], region: {low: [0.5, -0.5, -0.5], high: [1.5, 0.5, 0.5]}}\n";
  const auto plain = write_file(dir, "plain.yaml", kSmallScene);
  const auto pushed = write_file(dir, "pushed.yaml", std::string(kSmallScene) + perturbation);
  ASSERT_EQ(run_clumpflow("ibm " + plain + " -o " + dir + "/plain --quiet").exit_status, 0);
  const auto result = run_clumpflow("ibm " + pushed + " -o " + dir + "/pushed --quiet");
  ASSERT_EQ(result.exit_status, 0) << result.err;
  std::ifstream a(dir + "/plain/forces.csv"), b(dir + "/pushed/forces.csv");
  std::string row_a, row_b;
  std::getline(a, row_a), std::getline(b, row_b);  // headers
  int before = 0, changed_after = 0;
  while (std::getline(a, row_a) && std::getline(b, row_b)) {
    const int step = std::stoi(row_a);
    const auto coefficients = [](const std::string& row) { return row.substr(0, row.rfind(',')); };  // without the step's seconds
    // dt = 1/15: step n starts at (n - 1)/15, so steps 1-8 start before t = 0.5 and step 9 (t = 8/15) is the first pushed
    if (step <= 8) {
      EXPECT_EQ(coefficients(row_a), coefficients(row_b)) << "step " << step;
      ++before;
    } else {
      changed_after += coefficients(row_a) != coefficients(row_b);
    }
  }
  EXPECT_EQ(before, 8);
  EXPECT_EQ(changed_after, 7);  // steps 9-15: pushed (9-11) or after it
  const auto summary = nlohmann::json::parse(read_text(dir + "/pushed/summary.json"));
  EXPECT_EQ(summary["scene"]["perturbation"]["acceleration"][1].get<double>(), 0.5);

  expect_scene_refused(dir, "bad", std::string(kSmallScene) +
      "perturbation: {start: 0.5, duration: 0.2, acceleration: [0, 0.5, 0], region: {low: [0.5, -0.5, -0.5], high: [1.5, -0.6, 0.5]}}\n",
      {"(perturbation.region.high)", "a corner above 'low' on every axis"});
  expect_scene_refused(dir, "outside", std::string(kSmallScene) +
      "perturbation: {start: 0.5, duration: 0.2, acceleration: [0, 0.5, 0], region: {low: [20, 0, 0], high: [21, 1, 1]}}\n",
      {"outside.yaml:perturbation.region: got 'low 20 0 0, high 21 1 1', expected a box holding interior faces"});
}

// end.minimum_time: a steady run that meets its (loose) tolerance early goes on to the first check at or after it.
TEST(IbmCli, ASteadyRunDoesNotConvergeBeforeItsMinimumTime) {
  const auto dir = make_temp_directory("ibm_minimum_time");
  const std::string base = std::string(kSmallScene).replace(std::string(kSmallScene).find("end: {"), std::string::npos, "");
  const auto a = run_scene(dir, "early", base + "end: {max_time: 2.0, check_interval: 0.2, tolerance: 0.5}\n");
  const auto b = run_scene(dir, "late", base + "end: {max_time: 2.0, check_interval: 0.2, tolerance: 0.5, minimum_time: 1.1}\n");
  ASSERT_FALSE(a.is_null() || b.is_null());
  EXPECT_EQ(a["status"], "converged");
  EXPECT_EQ(b["status"], "converged");
  EXPECT_LT(a["run"]["simulated_time"].get<double>(), 1.1);
  // checks every 0.2 (every 3 steps of 1/15): the first at or after 1.1 is t = 1.2
  EXPECT_NEAR(b["run"]["simulated_time"].get<double>(), 1.2, 1e-9);
  expect_scene_refused(dir, "bad", base + "end: {max_time: 2.0, minimum_time: 2.5}\n",
                       {"(end.minimum_time): got '2.5', expected a time before max_time = 2"});
}

// time.viscous_number_max: at Re 0.1 and h = d_V/6 the CFL limit 0.4 h/U = 1/15 would give nu dt/h^2 = 24; the
// default cap 8 sets dt = 8 h^2/nu = 8/360, and a cap of 1e6 gives the CFL step back.
TEST(IbmCli, AStokesFlowRunTakesTheViscousNumberCapAsItsTimeStep) {
  const auto dir = make_temp_directory("ibm_viscous_cap");
  std::string base = std::string(kSmallScene).replace(std::string(kSmallScene).find("end: {"), std::string::npos, "");
  base.replace(base.find("reynolds: 20"), 12, "reynolds: 0.1");
  const auto a = run_scene(dir, "capped", base + "end: {max_time: 0.1}\n");
  const auto b = run_scene(dir, "uncapped", base + "time: {viscous_number_max: 1.0e6}\nend: {max_time: 0.1}\n");
  ASSERT_FALSE(a.is_null() || b.is_null());
  EXPECT_NEAR(a["time_step"]["dt"].get<double>(), 8.0 / 360.0, 1e-15);
  EXPECT_NEAR(a["time_step"]["viscous_number"].get<double>(), 8.0, 1e-12);
  EXPECT_EQ(a["time_step"]["limited_by"], "viscous_number");
  EXPECT_EQ(a["run"]["steps"].get<int>(), 5);  // ceil(0.1 / 0.0222)
  EXPECT_NEAR(b["time_step"]["dt"].get<double>(), 0.4 / 6.0, 1e-15);
  EXPECT_EQ(b["time_step"]["limited_by"], "cfl");
  expect_scene_refused(dir, "bad", base + "time: {viscous_number_max: 0}\nend: {max_time: 0.1}\n",
                       {"(time.viscous_number_max): got '0'"});
}

/// kSmallScene with its body and flow lines replaced.
std::string small_scene_with(const std::string& body, const std::string& flow) {
  std::string text = kSmallScene;
  text.replace(text.find("sphere: {diameter: 1}"), 21, body);
  text.replace(text.find("flow: {reynolds: 20}"), 20, flow);
  return text;
}

TEST(IbmCli, ACylinderBroadsideHasOneDragWhicheverWayTheFlowIsGiven) {
  // a cylinder (axis along the body x, aspect 2) broadside to the stream. flow.angle 90 and flow.direction [0, 1, 0]
  // are one flow (the same rotation up to cos 90 deg = 6e-17): the drag must agree to the solver tolerances (1e-5,
  // as for the periodic sides). Direction [0, 0, 1] is the same flow on the axisymmetric body, but it meets the
  // markers on the curved side at another phase of their lattice: the drag may differ by the lattice's share,
  // which is below 1 % of c_D at h = d_V/6 (as is the lattice's spurious lift, AoaSweepCli's dumbbell).
  // Broadside and axial flow meet a mirror-symmetric body: no lift beyond that 1 %; the broadside drag exceeds the
  // axial one (larger frontal area, Re = 20).
  const auto dir = make_temp_directory("ibm_cylinder");
  const std::string cylinder = "shape: {type: cylinder, diameter: 0.8, length: 1.6}";
  const auto angle = run_scene(dir, "angle90", small_scene_with(cylinder, "flow: {reynolds: 20, angle: 90}"));
  const auto along_y = run_scene(dir, "direction_y", small_scene_with(cylinder, "flow: {reynolds: 20, direction: [0, 1, 0]}"));
  const auto along_z = run_scene(dir, "direction_z", small_scene_with(cylinder, "flow: {reynolds: 20, direction: [0, 0, 1]}"));
  const auto axial = run_scene(dir, "axial", small_scene_with(cylinder, "flow: {reynolds: 20, angle: 0}"));
  ASSERT_FALSE(angle.is_null() || along_y.is_null() || along_z.is_null() || axial.is_null());
  const auto c_d = [](const nlohmann::json& s) { return s["results"]["last_step"]["c_d"].get<double>(); };
  std::printf("c_D broadside: angle 90 %.8f, direction y %.8f, direction z %.8f; axial %.8f\n", c_d(angle), c_d(along_y), c_d(along_z),
              c_d(axial));
  EXPECT_NEAR(c_d(along_y) / c_d(angle), 1.0, 1e-5);
  EXPECT_NEAR(c_d(along_z) / c_d(angle), 1.0, 0.01);
  EXPECT_GT(c_d(angle), c_d(axial));
  for (const auto* s : {&angle, &along_y, &along_z, &axial}) {
    const auto last = (*s)["results"]["last_step"];
    EXPECT_LT(std::abs(last["c_l_y"].get<double>()), 0.01 * c_d(*s)) << (*s)["scene"]["file"];
    EXPECT_LT(std::abs(last["c_l_z"].get<double>()), 0.01 * c_d(*s)) << (*s)["scene"]["file"];
  }
}

TEST(IbmCli, AnUnsteadyRunReportsTheMeanOfTheWindowItChose) {
  // unsteady mode samples every step; the reported c_D must be the mean of forces.csv's rows over the window it
  // names, with a finite batch-means uncertainty (10 batches: at least 20 samples kept of the 60 steps, the
  // MSER cut keeping at least half), and a Strouhal record (here: too few lift cycles for a value)
  const auto dir = make_temp_directory("ibm_unsteady");
  std::string text = kSmallScene;
  text.replace(text.find("end: {"), std::string::npos, "end: {mode: unsteady, max_time: 4.0, minimum_window: 0.5, tolerance: 1.0e-6}\n");
  const auto summary = run_scene(dir, "run", text);
  ASSERT_FALSE(summary.is_null());
  EXPECT_EQ(summary["status"], "max_time_reached");  // a start-up transient is no 1e-6 mean
  const auto estimate = summary["results"]["c_d"];
  const double start = estimate["window"][0].get<double>(), end = estimate["window"][1].get<double>();
  EXPECT_GT(start, 0.0);
  EXPECT_NEAR(end, 4.0, 1e-9);
  std::ifstream history(dir + "/run/forces.csv");
  std::string line;
  std::getline(history, line);
  double sum = 0.0;
  std::size_t rows = 0;
  while (std::getline(history, line)) {
    std::stringstream fields(line);
    std::string step, time, c_d;
    std::getline(fields, step, ',');
    std::getline(fields, time, ',');
    std::getline(fields, c_d, ',');
    if (std::stod(time) >= start - 1e-9 && std::stod(time) <= end + 1e-9) sum += std::stod(c_d), ++rows;
  }
  EXPECT_EQ(rows, estimate["samples"].get<std::size_t>());
  EXPECT_NEAR(estimate["value"].get<double>(), sum / static_cast<double>(rows), 1e-7 * std::abs(sum / static_cast<double>(rows)));  // the CSV's 9 digits
  ASSERT_TRUE(estimate["uncertainty"].is_number());
  EXPECT_GT(estimate["uncertainty"].get<double>(), 0.0);
  EXPECT_TRUE(summary["results"]["strouhal"].contains("value"));
}

TEST(IbmCli, AnUnstableRunStopsAtOnceAndKeepsTheStepsBefore) {
  // CFL 1 on the free stream exceeds 1 where the flow speeds up around the sphere: the guard must stop the run
  const auto dir = make_temp_directory("ibm_unstable");
  const auto scene = write_file(dir, "scene.yaml", std::string(kSmallScene) + "time: {cfl: 1.0}\n");
  const auto result = run_clumpflow("ibm " + scene + " -o " + dir + "/out --quiet");
  EXPECT_EQ(result.exit_status, 1) << result.err;
  const auto summary = nlohmann::json::parse(read_text(dir + "/out/summary.json"));
  EXPECT_EQ(summary["status"], "diverged");
  const auto message = summary["message"].get<std::string>();
  EXPECT_NE(message.find("CFL number"), std::string::npos) << message;
  // where: the fastest face, named with its component and coordinates
  EXPECT_NE(message.find("fastest face velocity"), std::string::npos) << message;
  EXPECT_NE(message.find(" at ("), std::string::npos) << message;
  const auto steps = summary["run"]["steps"].get<int>();
  std::ifstream history(dir + "/out/forces.csv");
  int rows = 0;
  for (std::string line; std::getline(history, line);) ++rows;
  EXPECT_EQ(rows, steps);  // header + every step before the failing one
}

}  // namespace
}  // namespace clumpflow::test
