// SPDX-License-Identifier: MIT
// The standalone FEM case end to end: YAML validation errors, `chutewear fem` outputs (read back
// with VTK's own reader), and nothing written on bad input.
#include "app/fem_command.hpp"
#include "core/error.hpp"
#include "fem/fem_case.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>

namespace chutewear::fem {
namespace {

namespace fs = std::filesystem;

const char* kGoodCase = R"(name: small
plate:
  length: 0.6
  width: 0.4
  thickness: 0.01
  elements: [24, 16, 2]
supports:
  - {type: clamped, set: [x_min, x_max, y_min, y_max]}
loads:
  - {type: pressure, set: top, value: 1000.0}
)";

class FemCaseTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("chutewear_fem_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return (dir_ / name).string();
  }
  // The InputError message of reading `text` as plate.yaml.
  std::string error_of(const std::string& text) {
    try {
      read_fem_case(write("plate.yaml", text));
    } catch (const InputError& e) {
      return e.what();
    }
    return "no error";
  }
  static std::string replace(std::string text, const std::string& from, const std::string& to) {
    text.replace(text.find(from), from.size(), to);
    return text;
  }

  fs::path dir_;
};

TEST_F(FemCaseTest, BadValuesNameFileLineKeyAndValue) {
  const std::string file = (dir_ / "plate.yaml").string();
  EXPECT_EQ(error_of(replace(kGoodCase, "thickness: 0.01", "thickness: -0.01")),
            file + ":5: plate.thickness: must be > 0, got '-0.01'");
  EXPECT_NE(error_of(replace(kGoodCase, "thickness:", "thikness:"))
                .find(":5: plate.thikness: unknown key"),
            std::string::npos);
  EXPECT_NE(error_of(replace(kGoodCase, "[24, 16, 2]", "[24, x, 2]"))
                .find(":6: plate.elements[1]: expected a non-negative integer, got 'x'"),
            std::string::npos);
  EXPECT_NE(error_of(replace(kGoodCase, "[24, 16, 2]", "[24, 16, 0]"))
                .find("plate.elements[2]: must be an integer from 1"),
            std::string::npos);
  EXPECT_NE(error_of(replace(kGoodCase, "value: 1000.0", "value: lots"))
                .find("loads[0].value: expected a number"),
            std::string::npos);
  EXPECT_NE(error_of(replace(kGoodCase, "y_max]", "y_mx]"))
                .find("supports[0].set[3]: no node set 'y_mx'"),
            std::string::npos);
  EXPECT_NE(error_of(replace(kGoodCase, "type: clamped", "type: glued"))
                .find("supports[0].type: unknown support type 'glued'"),
            std::string::npos);
  EXPECT_NE(error_of(std::string(kGoodCase).substr(0, std::string(kGoodCase).find("loads:")))
                .find("loads: required key is missing"),
            std::string::npos);
  EXPECT_NE(error_of(std::string(kGoodCase) +
                     "materials:\n  - {name: soft, youngs_modulus: 1e9, poisson_ratio: 0.5}\n")
                .find("materials[0].poisson_ratio: must be in (-1, 0.5), got '0.5'"),
            std::string::npos);
  EXPECT_NE(error_of(replace(kGoodCase, "  elements: [24, 16, 2]\n",
                             "  elements: [24, 16, 2]\n  material: unobtainium\n"))
                .find("plate.material: unknown material 'unobtainium'"),
            std::string::npos);
}

std::string run_python(const std::string& command) {
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  std::string out;
  char buf[512];
  while (pipe && fgets(buf, sizeof buf, pipe.get())) out += buf;
  return out;
}

TEST_F(FemCaseTest, CommandWritesVtuAndSummaryThatReadBack) {
  const std::string out = (dir_ / "out").string();
  ASSERT_EQ(app::run_fem_command(write("plate.yaml", kGoodCase), out, true), 0);
  ASSERT_TRUE(fs::exists(out + "/fem.vtu"));
  std::ifstream in(out + "/summary.json");
  const nlohmann::json s = nlohmann::json::parse(in);
  EXPECT_EQ(s["mesh"]["element"], "hex20");
  EXPECT_EQ(s["solver"]["kind"], "cholmod");
  // Reactions balance the 240 N load (0.6 m x 0.4 m x 1 kPa).
  EXPECT_NEAR(s["equilibrium"]["applied_force_N"][2].get<double>(), -240.0, 1e-9);
  EXPECT_LT(s["equilibrium"]["relative_error"].get<double>(), 1e-8);
  // Clamped 1.5:1 plate, 25 mm elements: w = 0.00220 q a^4 / D at the centre (PHYSICS.md C7);
  // within 2 % (the convergence table in docs/validation-fem.md gives -0.7 % at this size).
  const double d = 206e9 * 1e-6 / (12 * 0.91);
  const double w = std::abs(s["max"]["displacement_z_m"]["value"].get<double>());
  EXPECT_NEAR(w / (0.00220 * 1000 * std::pow(0.4, 4) / d), 1.0, 0.02);
  const std::string vtk =
      run_python("/usr/bin/python3 " CHUTEWEAR_FEM_TEST_DIR "/read_vtu.py " + out + "/fem.vtu");
  if (vtk.empty()) GTEST_SKIP() << "python3-vtk9 not available";
  EXPECT_NE(vtk.find("cells 768 points"), std::string::npos) << vtk;
  EXPECT_NE(vtk.find("type 25 fields displacement,strain,stress,von_mises"), std::string::npos)
      << vtk;
  const double vm_vtk = std::stod(vtk.substr(vtk.find("max_vm ") + 7));
  EXPECT_NEAR(vm_vtk, s["max"]["von_mises_Pa"]["value"].get<double>(), 1e-6 * vm_vtk);
}

TEST_F(FemCaseTest, NothingIsWrittenOnBadInputOrMissingSupports) {
  const std::string out = (dir_ / "out").string();
  EXPECT_EQ(app::run_fem_command(write("bad.yaml", replace(kGoodCase, "0.6", "-0.6")), out, true),
            2);
  EXPECT_FALSE(fs::exists(out));
  // One hinge line only: the plate can rotate about it.
  const std::string hinge = replace(kGoodCase, "{type: clamped, set: [x_min, x_max, y_min, y_max]}",
                                    "{type: simply_supported, set: x_min.mid}");
  EXPECT_EQ(app::run_fem_command(write("hinge.yaml", hinge), out, true), 2);
  EXPECT_FALSE(fs::exists(out));
  EXPECT_EQ(app::run_fem_command((dir_ / "missing.yaml").string(), out, true), 2);
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(FemCaseTest, TriangleForcesFromCsvMatchTheirTotal) {
  write("loads.csv",
        "# x1,y1,z1,x2,y2,z2,x3,y3,z3,fx,fy,fz\n"
        "0.1,0.1,0.01, 0.3,0.1,0.01, 0.3,0.3,0.01, 1.0,2.0,-50.0\n"
        "0.1,0.1,0.01, 0.3,0.3,0.01, 0.1,0.3,0.01, 0.0,0.0,-25.0\n");
  const std::string text = replace(kGoodCase, "  - {type: pressure, set: top, value: 1000.0}",
                                   "  - {type: triangle_forces, file: loads.csv, set: top}");
  const FemCase c = read_fem_case(write("plate.yaml", text));
  const Eigen::Vector3d total = c.load.reshaped(3, c.load.size() / 3).rowwise().sum();
  EXPECT_LT((total - Eigen::Vector3d(1.0, 2.0, -75.0)).norm(), 1e-12);
  write("broken.csv", "0.1,0.1,0.01,0.3\n");
  EXPECT_NE(
      error_of(replace(text, "loads.csv", "broken.csv")).find("broken.csv:1: expected 12 values"),
      std::string::npos);
}

TEST_F(FemCaseTest, PlateWithoutElementCountsGetsTheDefaultMesh) {
  // 0.6 m x 0.4 m: kElementsAcrossShortestSide square elements across the 0.4 m side (20 mm),
  // 30 along the 0.6 m one, kDefaultElementsThrough through the thickness; no warning.
  const FemCase c =
      read_fem_case(write("plate.yaml", replace(kGoodCase, "  elements: [24, 16, 2]\n", "")));
  EXPECT_EQ(c.mesh.element_count(), 30 * 20 * 2);
  EXPECT_TRUE(c.warnings.empty());
  // Issue 20's 50 mm mesh of a 1000 x 400 mm plate: 8 elements across, warned about.
  const std::string coarse = replace(
      replace(replace(kGoodCase, "[24, 16, 2]", "[20, 8, 2]"), "length: 0.6", "length: 1.0"),
      "width: 0.4", "width: 0.4");
  const FemCase w = read_fem_case(write("coarse.yaml", coarse));
  ASSERT_EQ(w.warnings.size(), 1U);
  EXPECT_NE(w.warnings[0].find("coarse.yaml:6: plate.elements: 8 elements across the 0.4 m side, "
                               "fewer than the 20 of the default mesh"),
            std::string::npos)
      << w.warnings[0];
}

TEST_F(FemCaseTest, BundledPlateCaseRuns) {
  const std::string out = (dir_ / "plate").string();
  ASSERT_EQ(app::run_fem_command(CHUTEWEAR_FEM_CASES "/plate/case.yaml", out, true), 0);
  std::ifstream in(out + "/summary.json");
  const nlohmann::json s = nlohmann::json::parse(in);
  EXPECT_LT(s["equilibrium"]["relative_error"].get<double>(), 1e-8);
}

}  // namespace
}  // namespace chutewear::fem
