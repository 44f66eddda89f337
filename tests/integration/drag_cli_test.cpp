// `clumpflow drag`: values against cited or closed-form numbers, the JSON layout, sweeps, and bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>

#include "cli_runner.hpp"

using clumpflow::test::make_temp_directory;
using clumpflow::test::run_clumpflow;
using clumpflow::test::write_file;

namespace {
nlohmann::json run_json(const std::string& arguments) {
  const auto result = run_clumpflow(arguments + " --json");
  EXPECT_EQ(result.exit_status, 0) << result.err;
  return nlohmann::json::parse(result.out);
}
// Lohse & Palzer 2019 Eq. 4 with Table 1 for an isolated sphere (a_sh = a_bs = a_fs = 1), written out here
// from shared/model.md independently of drag/.
double table1_weight_isolated(double re) {
  return 0.272444 * std::pow(re, 0.179754) * (-0.380534 + 0.860548) +
         0.034872 * std::pow(re, -0.021070) * std::exp(2.993242 + 0.216286) + 1.689610 * std::pow(re, 0.127088) * (-0.004679);
}
}  // namespace

class DragCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = make_temp_directory("drag_cli");
    sphere = write_file(dir, "sphere.txt", "0 0 0 0.5\n");                   // d_V = 1
    tandem = write_file(dir, "tandem.txt", "0 0 0 0.5\n1.0 0 0 0.5\n");     // touching pair along x
  }
  std::string dir, sphere, tandem;
};

TEST_F(DragCli, SphereReproducesCitedSphereDrag) {
  const auto json = run_json("drag " + sphere + " --re 200 --angle 0");
  // CalebBell/fluids docstring (drag_formulas.md): Morrison(200) = 0.767731559965325
  EXPECT_NEAR(json["models"]["morrison"]["cd"].get<double>(), 0.767731559965325, 1e-12);
  const auto at100 = run_json("drag " + sphere + " --re 100 --dir 0,0,1");
  // drag_formulas.md sec. 5: Schiller-Naumann gives 1.0917 at Re = 100 (4 digits quoted)
  EXPECT_NEAR(at100["models"]["schiller-naumann"]["cd"].get<double>(), 1.0917, 5e-5);
  // Hoelzer-Sommerfeld at phi = phi_perp = phi_par = 1: 8/Re + 16/Re + 3/sqrt(Re) + 0.42 = 0.96
  EXPECT_NEAR(at100["models"]["holzer-sommerfeld"]["cd"].get<double>(), 0.96, 1e-9);
  for (const char* key : {"a_sh", "a_bs", "a_fs"}) EXPECT_NEAR(at100["spheres"][0][key].get<double>(), 1.0, 1e-9) << key;
}

TEST_F(DragCli, IsolatedSphereClumpModelIsWeightedMorrison) {
  for (const double re : {1.0, 10.0}) {
    const auto json = run_json("drag " + sphere + " --re " + std::to_string(re) + " --angle 45");
    const double w = json["spheres"][0]["w"].get<double>();
    EXPECT_NEAR(w, table1_weight_isolated(re), 1e-9);
    // model.md: W(1) = 0.987, W(10) = 1.010 for the bare sphere (3 decimals)
    EXPECT_NEAR(w, re == 1.0 ? 0.987 : 1.010, 5e-4);
    EXPECT_NEAR(json["models"]["lohse-palzer"]["cd"].get<double>(), w * json["models"]["morrison"]["cd"].get<double>(), 1e-9);
  }
}

TEST_F(DragCli, TandemPairShadowsAndScalesSphereReynolds) {
  const auto json = run_json("drag " + tandem + " --re 50 --angle 0");
  EXPECT_NEAR(json["spheres"][0]["a_sh"].get<double>(), 1.0, 1e-9);
  EXPECT_NEAR(json["spheres"][1]["a_sh"].get<double>(), 0.0, 1e-9);
  EXPECT_NEAR(json["spheres"][0]["a_bs"].get<double>(), 0.0, 1e-9);
  EXPECT_NEAR(json["spheres"][1]["a_bs"].get<double>(), 1.0, 1e-9);
  // two touching unit-diameter spheres: V = 2 pi/6, d_V = 2^(1/3); Re_S = Re d / d_V
  EXPECT_NEAR(json["clump"]["d_v"].get<double>(), std::cbrt(2.0), 1e-12);
  EXPECT_NEAR(json["spheres"][1]["re_s"].get<double>(), 50.0 / std::cbrt(2.0), 1e-9);
  for (const char* key : {"a_sh", "a_bs", "a_fs", "re_s", "w", "force_share"}) EXPECT_TRUE(json["spheres"][0].contains(key)) << key;
  for (const char* name : {"morrison", "schiller-naumann", "clift-grace-weber", "holzer-sommerfeld", "haider-levenspiel", "ganser", "lohse-palzer"}) {
    EXPECT_TRUE(json["models"].contains(name)) << name;
  }
}

TEST_F(DragCli, ModelSelectionListsOnlyNamedModels) {
  const auto json = run_json("drag " + tandem + " --re 5 --angle 90 --model ganser --model lohse-palzer");
  EXPECT_EQ(json["models"].size(), 2u);
  EXPECT_TRUE(json["models"].contains("ganser"));
}

TEST_F(DragCli, SweepWritesCsvAndPlot) {
  const std::string csv = dir + "/sweep.csv", png = dir + "/sweep.png";
  const auto result = run_clumpflow("drag " + tandem + " --sweep-angle 0:90:45 --sweep-re 1,10,100 --csv " + csv + " --plot " + png);
  ASSERT_EQ(result.exit_status, 0) << result.err;
  std::ifstream in(csv);
  std::string line;
  int lines = 0;
  while (std::getline(in, line)) ++lines;
  EXPECT_EQ(lines, 1 + 3 * 3 * 7);  // header + angles x Re x models
  std::ifstream image(png, std::ios::binary);
  char signature[8] = {};
  image.read(signature, 8);
  EXPECT_EQ(std::string(signature + 1, 3), "PNG");
}

TEST_F(DragCli, BadInputExitsTwoAndWritesNothing) {
  struct Case {
    std::string arguments, expected_in_message;
  };
  const std::string csv = dir + "/never.csv";
  const std::vector<Case> cases = {
      {"drag " + sphere + " --re -1 --angle 0", "--re"},
      {"drag " + sphere + " --re abc --angle 0", "--re"},
      {"drag " + sphere + " --angle 0", "--re"},
      {"drag " + sphere + " --re 10", "--angle"},
      {"drag " + sphere + " --re 10 --angle 0 --dir 1,0,0", "--dir"},
      {"drag " + sphere + " --re 10 --dir 0,0,0", "--dir"},
      {"drag " + sphere + " --re 10 --angle 0 --model stokes", "stokes"},
      {"drag " + sphere + " --re 10 --angle 0 --shape cube", "--shape"},
      {"drag " + dir + "/missing.txt --re 10 --angle 0", "missing.txt"},
      {"drag " + sphere + " --re 10 --angle 0 --coefficients " + dir + "/none.yaml", "none.yaml"},
      {"drag " + sphere + " --sweep-angle 0:90:0 --sweep-re 1 --csv " + csv, "--sweep-angle"},
      {"drag " + sphere + " --sweep-angle 0:90:30 --sweep-re 1,x --csv " + csv, "--sweep-re"},
  };
  for (const auto& c : cases) {
    const auto result = run_clumpflow(c.arguments);
    EXPECT_EQ(result.exit_status, 2) << c.arguments << "\n" << result.err;
    EXPECT_NE(result.err.find(c.expected_in_message), std::string::npos) << c.arguments << "\n" << result.err;
    EXPECT_EQ(std::count(result.err.begin(), result.err.end(), '\n'), 1) << result.err;
  }
  EXPECT_FALSE(std::filesystem::exists(csv));
}
