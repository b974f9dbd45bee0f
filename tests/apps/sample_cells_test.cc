// The sample cells of scenes/, end to end: each places and executes its real process (the
// torch, the nozzle, the spindle), and its placed scene checks, every trajectory row re-checked
// by forward kinematics.
#include <assimp/scene.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <assimp/Importer.hpp>
#include <cmath>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "apps/region_mesh_defects.h"
#include "apps/run_workcell.h"
#include "io/svg_tags.h"
#include "test_models.h"
#include "workcell/io/scene_file.h"
#include "workcell/placement/optimizer.h"
#include "workcell/placement/tessellation.h"
#include "workcell/robot/kinematics.h"

namespace workcell {
namespace {

namespace fs = std::filesystem;
using test::Has;
using test::RunWorkcell;
using test::ScratchDir;
using test::Slurp;

constexpr double kDeg = 3.14159265358979323846 / 180.0;
constexpr double kPositionTol = 1e-6;  // m: the TCP on its path point (the issue's)
constexpr double kAngleTol = 1e-7;     // rad: trajectory.csv carries 1e-9 deg
constexpr double kIndexTol = 1e-9;     // the rows' index carries 9 decimals

// Re-checks `check_dir`'s trajectory.csv against its check.json and the scene: a row per point
// of every path, the TCP on the point, joints within limits, steps within max_joint_step, index
// at least min_index.
void ExpectTrajectoryHolds(const fs::path& scene_file, const fs::path& check_dir) {
  const placement::Scene scene = io::LoadScene(scene_file.string());
  const nlohmann::json json = nlohmann::json::parse(Slurp(check_dir / "check.json"));
  std::istringstream rows(Slurp(check_dir / "trajectory.csv"));
  std::string row;
  std::getline(rows, row);
  ASSERT_EQ(row, "path,point,q1,q2,q3,q4,q5,q6,index");
  std::vector<std::size_t> counts(json["paths"].size(), 0);
  std::vector<double> previous;
  robot::KinematicsData data;
  const Eigen::Isometry3d X_BW = scene.X_WB.inverse();
  while (std::getline(rows, row)) {
    std::vector<double> v;
    std::istringstream fields(row);
    for (std::string field; std::getline(fields, field, ',');) v.push_back(std::stod(field));
    ASSERT_EQ(v.size(), 9u) << row;
    const std::size_t path = static_cast<std::size_t>(v[0]), point = static_cast<std::size_t>(v[1]);
    ASSERT_LT(path, counts.size()) << row;
    EXPECT_EQ(point, counts[path]) << row;
    const nlohmann::json& p = json["paths"][path];
    if (point == 0) previous.clear();
    robot::JointVector q(6);
    for (int j = 0; j < 6; ++j) {
      q[j] = v[2 + j] * kDeg;
      EXPECT_GE(q[j], scene.robot.joints[j].q_min - kAngleTol) << p["name"] << " " << row;
      EXPECT_LE(q[j], scene.robot.joints[j].q_max + kAngleTol) << p["name"] << " " << row;
      if (!previous.empty()) {
        EXPECT_LE(std::abs(v[2 + j] - previous[2 + j]), p["max_joint_step"].get<double>() + 1e-6)
            << p["name"] << " " << row;
      }
    }
    robot::ForwardKinematics(scene.robot, q, &data);
    const std::vector<double> p_W = p["points"][point]["p_W"].get<std::vector<double>>();
    const Eigen::Vector3d p_B = X_BW * Eigen::Vector3d(p_W[0], p_W[1], p_W[2]);
    // check.json's p_W carries 6 decimals: half a micrometre per coordinate on top.
    EXPECT_LT((data.X_BT.translation() - p_B).norm(), kPositionTol + 1e-6)
        << p["name"] << " " << row;
    EXPECT_GE(v[8], p["min_index"].get<double>() - kIndexTol) << p["name"] << " " << row;
    previous = v;
    ++counts[path];
  }
  for (std::size_t k = 0; k < counts.size(); ++k) {
    EXPECT_EQ(counts[k], json["paths"][k]["points"].size()) << json["paths"][k]["name"];
    EXPECT_GT(counts[k], 1u) << json["paths"][k]["name"];
  }
}

// Two convex polygons overlap by more than `depth` (SVG units) along every separating axis
// their edges offer.
bool ConvexOverlap(const std::vector<std::pair<double, double>>& a,
                   const std::vector<std::pair<double, double>>& b, double depth) {
  for (const auto* polygon : {&a, &b}) {
    for (std::size_t k = 0; k < polygon->size(); ++k) {
      const auto& [x0, y0] = (*polygon)[k];
      const auto& [x1, y1] = (*polygon)[(k + 1) % polygon->size()];
      const double nx = y0 - y1, ny = x1 - x0;
      const double norm = std::hypot(nx, ny);
      if (norm < 1e-9) continue;
      double lo[2] = {INFINITY, INFINITY}, hi[2] = {-INFINITY, -INFINITY};
      for (int side = 0; side < 2; ++side) {
        for (const auto& [x, y] : side == 0 ? a : b) {
          const double t = (x * nx + y * ny) / norm;
          lo[side] = std::min(lo[side], t);
          hi[side] = std::max(hi[side], t);
        }
      }
      if (std::min(hi[0], hi[1]) - std::max(lo[0], lo[1]) < depth) return false;
    }
  }
  return true;
}

// place.svg's side view draws no body over the workpiece that does not touch it in the placed
// cell: a body whose box in W is more than 1 mm from the workpiece's has no silhouette that
// overlaps the workpiece's on the same side of joint 1 by more than half a unit. `apart` counts
// the silhouettes so checked.
void ExpectNoBodyDrawnThroughThePart(const fs::path& placed_scene, const fs::path& svg,
                                     int* apart) {
  const placement::Scene scene = io::LoadScene(placed_scene.string());
  placement::PlacementResult at;
  at.X_WP = scene.X_WP;
  at.X_WB = scene.X_WB;
  std::map<std::string, Eigen::AlignedBox3d> boxes;
  for (const placement::PlacedBody& body : placement::PlacedBodies(scene, at)) {
    for (const Eigen::Vector3d& v : body.mesh_W.vertices) boxes[body.name].extend(v);
  }
  ASSERT_EQ(boxes.count("workpiece"), 1u);
  const Eigen::AlignedBox3d part = boxes["workpiece"];
  const std::vector<test::Tag> tags = test::Tags(Slurp(svg));
  const std::vector<std::vector<test::Tag>> sides = test::Elements(tags, "side-view");
  ASSERT_EQ(sides.size(), 1u);
  // Each silhouette: its body's name, its side and its outline.
  struct Drawn {
    std::string name, side;
    std::vector<std::pair<double, double>> outline;
  };
  std::vector<Drawn> drawn;
  for (const std::vector<test::Tag>& e : test::Elements(sides[0], "silhouette")) {
    ASSERT_GE(e.size(), 2u);
    ASSERT_EQ(e[1].name, "title");
    drawn.push_back({e[1].text, e[0].Attribute("data-side"), test::Points(e[0])});
  }
  int part_outlines = 0;
  *apart = 0;
  for (const Drawn& w : drawn) {
    if (w.name != "workpiece") continue;
    ++part_outlines;
    for (const Drawn& other : drawn) {
      if (other.name == "workpiece" || other.side != w.side) continue;
      const Eigen::AlignedBox3d& box = boxes.at(other.name);
      const double gap = (box.min() - part.max()).cwiseMax(part.min() - box.max()).maxCoeff();
      if (gap <= 1e-3) continue;  // touches the part, or may
      ++*apart;
      EXPECT_FALSE(ConvexOverlap(w.outline, other.outline, 0.5))
          << other.name << " is drawn through the workpiece in " << svg << " (" << gap
          << " m apart in the cell)";
    }
  }
  EXPECT_GE(part_outlines, 1) << svg;
}

class SampleCellTest : public ::testing::TestWithParam<const char*> {};

TEST_P(SampleCellTest, PlacesExecutesAndThePlacedSceneChecks) {
  const std::string name = GetParam();
  const fs::path out = ScratchDir("sample_" + name);
  const test::RunResult place =
      RunWorkcell("place scenes/" + name + "/scene.yaml --quiet --out " + (out / "place").string());
  ASSERT_EQ(place.exit_code, 0) << place.err << place.out;
  EXPECT_TRUE(Has(place.out, "executes every path")) << place.out;
  const nlohmann::json placement = nlohmann::json::parse(Slurp(out / "place" / "placement.json"));
  EXPECT_EQ(placement["status"], "feasible");
  ASSERT_TRUE(placement["execution"].is_object()) << placement["execution"];
  EXPECT_EQ(placement["execution"]["executable"], true);
  EXPECT_GE(placement["execution"]["candidates_verified"].get<int>(), 1);
  for (const nlohmann::json& path : placement["execution"]["paths"]) {
    EXPECT_EQ(path["executable"], true) << path["name"];
    EXPECT_GE(path["worst_index"].get<double>(), path["min_index"].get<double>()) << path["name"];
  }
  EXPECT_TRUE(fs::exists(out / "place" / "trajectory.csv"));
  EXPECT_EQ(test::RegionMeshDefects(out / "place" / "cell.glb"), "");
  int apart = 0;
  ExpectNoBodyDrawnThroughThePart(out / "place" / "scene.placed.yaml", out / "place" / "place.svg",
                                  &apart);
  // The casting's cell: the footprint is drawn beside the part (the column, a quarter turn
  // away, not at all), so the check above is not empty there.
  if (name == "deburr_casting") EXPECT_GE(apart, 1);

  const fs::path placed = out / "place" / "scene.placed.yaml";
  const test::RunResult check =
      RunWorkcell("check " + placed.string() + " --quiet --out " + (out / "check").string());
  ASSERT_EQ(check.exit_code, 0) << check.err << check.out;
  const nlohmann::json checked = nlohmann::json::parse(Slurp(out / "check" / "check.json"));
  EXPECT_EQ(checked["inside"], true);
  EXPECT_EQ(checked["executable"], true);
  ExpectTrajectoryHolds(placed, out / "check");
}

INSTANTIATE_TEST_SUITE_P(Scenes, SampleCellTest,
                         ::testing::Values("first_cell", "weld_bracket", "glue_panel",
                                           "deburr_casting"));

// The tutorial's scene is scenes/first_cell/scene.yaml, byte for byte: the yaml block after
// its marker line.
TEST(SampleCellsTest, TheTutorialShowsTheFirstCellsSceneAsItIs) {
  const std::string tutorial = Slurp(test::SourcePath("docs/tutorial.md"));
  const std::string marker = "<!-- first_cell/scene.yaml:";
  const std::size_t at = tutorial.find(marker);
  ASSERT_NE(at, std::string::npos) << "docs/tutorial.md has no " << marker;
  const std::size_t open = tutorial.find("```yaml\n", at);
  ASSERT_NE(open, std::string::npos);
  const std::size_t begin = open + 8;
  const std::size_t end = tutorial.find("```\n", begin);
  ASSERT_NE(end, std::string::npos);
  EXPECT_EQ(tutorial.substr(begin, end - begin),
            Slurp(test::SourcePath("scenes/first_cell/scene.yaml")));
}

// The glue panel as drawn: every bead point lies in the IRB 2400's HPA, but with the nozzle
// normal to the panel its far corner is out of reach: check exits 1 naming the path, the point
// and the reason. The placement search's best candidate (the largest index) is no better: with
// one candidate verified place exits 1 and says why; with the default it finds one that executes.
TEST(SampleCellsTest, TheGluePanelAsDrawnIsInsideButNotExecutable) {
  const fs::path out = ScratchDir("glue_as_drawn");
  const test::RunResult check =
      RunWorkcell("check scenes/glue_panel/scene.yaml --quiet --out " + (out / "check").string());
  EXPECT_EQ(check.exit_code, 1) << check.err << check.out;
  EXPECT_TRUE(Has(check.out, "every path point lies in the HPA region")) << check.out;
  EXPECT_TRUE(Has(check.out, "bead.dxf:bead: not executable: point 0 at")) << check.out;
  EXPECT_TRUE(Has(check.out, "no inverse kinematics with the orientation")) << check.out;

  const test::RunResult one = RunWorkcell(
      "place scenes/glue_panel/scene.yaml --candidates 1 "
      "--quiet --out " +
      (out / "one").string());
  EXPECT_EQ(one.exit_code, 1) << one.err << one.out;
  EXPECT_TRUE(
      Has(one.out, "not executable: region and clearance hold at 2 candidates, none of which"))
      << one.out;
  const nlohmann::json json = nlohmann::json::parse(Slurp(out / "one" / "placement.json"));
  EXPECT_EQ(json["feasible"], false);
  EXPECT_EQ(json["status"], "not_executable");
  const nlohmann::json& path = json["execution"]["paths"][0];
  EXPECT_EQ(path["name"], "bead.dxf:bead");
  // On the table, the best candidate's failure is the index (before the panel had
  // a support, it was the inverse kinematics).
  EXPECT_EQ(path["failure"]["reason"], "index_below_min");
  EXPECT_TRUE(path["failure"]["point"].is_number_integer());
  EXPECT_FALSE(json.contains("violated"));  // region and clearance hold

  const test::RunResult all =
      RunWorkcell("place scenes/glue_panel/scene.yaml --quiet --out " + (out / "all").string());
  EXPECT_EQ(all.exit_code, 0) << all.err << all.out;
  const nlohmann::json found = nlohmann::json::parse(Slurp(out / "all" / "placement.json"));
  EXPECT_GT(found["execution"]["candidates_verified"].get<int>(), 1);
  // Region-only, the best candidate is the answer, as before execution was checked.
  const test::RunResult region = RunWorkcell(
      "place scenes/glue_panel/scene.yaml --no-execution "
      "--quiet --out " +
      (out / "region").string());
  EXPECT_EQ(region.exit_code, 0) << region.err << region.out;
  const nlohmann::json r = nlohmann::json::parse(Slurp(out / "region" / "placement.json"));
  EXPECT_EQ(r["execution"], "not checked: --no-execution");
  EXPECT_EQ(r["X_WP"], json["X_WP"]);
  EXPECT_NE(r["X_WP"], found["X_WP"]);
}

}  // namespace
}  // namespace workcell
