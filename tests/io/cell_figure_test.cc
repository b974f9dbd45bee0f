// check.svg's and place.svg's views of the cell (io/src/figures/cell_figure.cc): what each view
// states (its ticks) must put every body, the floor and every point where the cell has them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "figures/figure_scales.h"
#include "svg_tags.h"
#include "test_models.h"
#include "workcell/common/number_format.h"
#include "workcell/io/figures.h"
#include "workcell/io/scene_file.h"
#include "workcell/placement/check.h"
#include "workcell/placement/tessellation.h"
#include "xml_well_formed.h"

namespace workcell::io {
namespace {

using test::Elements;
using test::kCoordinateTol;
using test::Scale;
using test::StatedScale;
using test::Tag;
using test::Tags;

constexpr double kDeg = std::numbers::pi / 180.0;
// A view of about 4 m on 420 units: 0.03 units are 0.3 mm; the silhouettes sample each edge
// at 8 points, which places a box's nearest point exactly, a cylinder's within its polygon.
constexpr double kMetreTol = 2e-3;

std::vector<Eigen::Vector2d> Rectangle(double r0, double r1, double z0, double z1) {
  return {{r0, z0}, {r1, z0}, {r1, z1}, {r0, z1}};
}

// Front r in [0.6, 1.4], back r in [0.5, 0.8], z in [-0.3, 0.9] of H; joint 1 within +-170 deg.
placement::HpaRegion TestRegion() {
  return placement::HpaRegion({Rectangle(0.6, 1.4, -0.3, 0.9)}, {Rectangle(0.5, 0.8, -0.3, 0.9)},
                              -170 * kDeg, 170 * kDeg);
}

// The value a coordinate stands for on a stated scale (the inverse of Scale).
double ValueAt(const Scale& s, double coordinate) {
  return s.v0 + (coordinate - s.c0) / (s.c1 - s.c0) * (s.v1 - s.v0);
}

struct Box2 {
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector2d hi = -lo;
  void Add(const Eigen::Vector2d& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
};

// The element of `view` of class `cls` whose <title> is `name` (its opening tag), if any.
std::optional<Tag> Titled(const std::vector<Tag>& view, const std::string& cls,
                          const std::string& name) {
  for (const std::vector<Tag>& element : Elements(view, cls)) {
    for (std::size_t k = 0; k + 1 < element.size(); ++k) {
      if (element[k].name == "title" && !element[k].closing && element[k].text == name) {
        return element[0];
      }
    }
  }
  return std::nullopt;
}

// The texts of a view, as written (entities kept).
std::vector<std::string> Texts(const std::vector<Tag>& view) {
  std::vector<std::string> out;
  for (const Tag& t : view) {
    if (t.name == "text" && !t.closing) out.push_back(t.text);
  }
  return out;
}

// The dots of path points in a view: circles of radius 2.6, in the order they are drawn.
std::vector<const Tag*> Dots(const std::vector<Tag>& view) {
  std::vector<const Tag*> out;
  for (const Tag& t : view) {
    if (t.name == "circle" && t.Attribute("r") == "2.6") out.push_back(&t);
  }
  return out;
}

class CellFigureTest : public ::testing::Test {
 protected:
  void SetUp() override {
    scene_ = LoadScene(test::SourcePath("scenes/weld_bracket/scene.yaml"));
    result_ = Check(scene_);
  }

  placement::CheckResult Check(const placement::Scene& scene) const {
    placement::CheckResult result = placement::CheckPaths(region_, placement::SceneHpaPose(scene),
                                                          scene.X_WP, scene.paths, 0.01);
    result.scene = scene.path;
    return result;
  }

  placement::HpaRegion region_ = TestRegion();
  placement::Scene scene_;
  placement::CheckResult result_;
};

TEST_F(CellFigureTest, FloorPlanDrawsEveryBodyWhereItStandsWithItsName) {
  const std::string svg = CheckSvg(scene_, result_, region_);
  EXPECT_EQ(test::XmlWellFormedError(svg), "");
  const std::vector<std::vector<Tag>> plans = Elements(Tags(svg), "floor-plan");
  ASSERT_EQ(plans.size(), 1u);
  const std::vector<Tag>& plan = plans[0];
  const Scale x = StatedScale(plan, "tick-x");
  const Scale y = StatedScale(plan, "tick-y");
  // Equal scales, to the writer's rounding: a floor plan is not stretched.
  const double units_per_metre = (x.c1 - x.c0) / (x.v1 - x.v0);
  EXPECT_NEAR(-(y.c1 - y.c0) / (y.v1 - y.v0), units_per_metre, 1e-4 * units_per_metre);
  const std::vector<std::string> texts = Texts(plan);
  const CellDrawing cell = SceneDrawing(scene_, scene_.X_WP, scene_.X_WB);
  ASSERT_EQ(cell.bodies.size(), 4u);  // table, fence, footprint, workpiece
  for (const placement::PlacedBody& body : cell.bodies) {
    const std::optional<Tag> outline = Titled(plan, "body", body.name);
    ASSERT_TRUE(outline.has_value()) << body.name;
    Box2 drawn, truth;
    for (const auto& [u, v] : test::Points(*outline)) drawn.Add({ValueAt(x, u), ValueAt(y, v)});
    for (const Eigen::Vector3d& p : body.mesh_W.vertices) truth.Add(p.head<2>());
    EXPECT_LT((drawn.lo - truth.lo).norm(), kMetreTol) << body.name;
    EXPECT_LT((drawn.hi - truth.hi).norm(), kMetreTol) << body.name;
    EXPECT_EQ(std::count(texts.begin(), texts.end(), body.name), 1) << body.name;
  }
  // Every point inside at its place in W.
  const std::vector<const Tag*> dots = Dots(plan);
  ASSERT_EQ(static_cast<int>(dots.size()), result_.points - result_.outside);
  std::size_t k = 0;
  for (const placement::CheckedPath& path : result_.paths) {
    for (const placement::CheckedPoint& p : path.points) {
      if (!p.inside) continue;
      EXPECT_NEAR(ValueAt(x, dots[k]->Number("cx")), p.p_W.x(), kMetreTol);
      EXPECT_NEAR(ValueAt(y, dots[k]->Number("cy")), p.p_W.y(), kMetreTol);
      ++k;
    }
  }
}

// The side view's wedge of azimuths (rad, in H) as its group states it.
struct StatedWedge {
  double centre, half_width;
  bool Holds(double azimuth) const {
    return std::abs(std::remainder(azimuth - centre, 2 * std::numbers::pi)) <= half_width + 1e-6;
  }
};
StatedWedge WedgeOf(const std::vector<Tag>& side) {
  return {side[0].Number("data-azimuth") * kDeg, side[0].Number("data-half-width") * kDeg};
}

// The nearest and farthest distance from H's z axis of the rectangle [x0, x1] x [y0, y1] of H
// within the wedge (or its opposite, `behind`), on a grid of n x n points: independent of the
// figure's clipping.
std::pair<double, double> RectangleRange(double x0, double x1, double y0, double y1,
                                         const StatedWedge& wedge, bool behind, int n = 1000) {
  double lo = INFINITY, hi = -INFINITY;
  for (int i = 0; i <= n; ++i) {
    for (int j = 0; j <= n; ++j) {
      const double x = x0 + (x1 - x0) * i / n, y = y0 + (y1 - y0) * j / n;
      if (!wedge.Holds(std::atan2(y, x) + (behind ? std::numbers::pi : 0.0))) continue;
      lo = std::min(lo, std::hypot(x, y));
      hi = std::max(hi, std::hypot(x, y));
    }
  }
  return {lo, hi};
}

TEST_F(CellFigureTest, SideViewPutsTheFloorAtZeroAndEachSilhouetteAtItsHeightAndDistance) {
  const std::vector<std::vector<Tag>> sides =
      Elements(Tags(CheckSvg(scene_, result_, region_)), "side-view");
  ASSERT_EQ(sides.size(), 1u);
  const std::vector<Tag>& side = sides[0];
  const Scale r = StatedScale(side, "tick-x");
  const Scale z = StatedScale(side, "tick-y");  // heights above the floor
  const std::vector<std::vector<Tag>> floors = Elements(side, "floor");
  ASSERT_EQ(floors.size(), 1u);
  EXPECT_NEAR(floors[0][0].Number("y"), z(0.0), kCoordinateTol);

  // The plane faces the paths: its wedge holds every point's azimuth, 5 deg to spare at most.
  const StatedWedge wedge = WedgeOf(side);
  double widest = 0.0;
  for (const placement::CheckedPath& path : result_.paths) {
    for (const placement::CheckedPoint& p : path.points) {
      const double a = std::atan2(p.p_H.y(), p.p_H.x());
      EXPECT_TRUE(wedge.Holds(a)) << a / kDeg;
      widest = std::max(widest, std::abs(std::remainder(a - wedge.centre, 2 * std::numbers::pi)));
    }
  }
  EXPECT_NEAR(wedge.half_width, widest + 5 * kDeg, 1e-3 * kDeg);

  // (name, nearest and farthest distance from joint 1's axis within the wedge, lowest and
  // highest point), from the scene file: the table's top at 0.325 m over x 0.4 to 1.6 and
  // y -0.4 to 0.4, the fence 1.875 to 1.925 m out over y -1 to 1, the footprint a cylinder of
  // 0.3 m about the axis up to the base at 0.45 m (H is B, 0.45 m up).
  struct Expected {
    const char* name;
    std::pair<double, double> r;
    double z_min, z_max;
  };
  const Expected expected[] = {
      {"table", RectangleRange(0.4, 1.6, -0.4, 0.4, wedge, false), 0.275, 0.325},
      {"fence", RectangleRange(1.875, 1.925, -1.0, 1.0, wedge, false), 0.0, 1.8},
      {"robot footprint", {0.0, 0.3}, 0.0, 0.45},
  };
  for (const Expected& e : expected) {
    const std::optional<Tag> silhouette = Titled(side, "silhouette", e.name);
    ASSERT_TRUE(silhouette.has_value()) << e.name;
    EXPECT_EQ(silhouette->Attribute("data-side"), "facing") << e.name;
    Box2 drawn;
    for (const auto& [u, v] : test::Points(*silhouette)) drawn.Add({ValueAt(r, u), ValueAt(z, v)});
    EXPECT_NEAR(drawn.lo.x(), e.r.first, kMetreTol) << e.name;
    EXPECT_NEAR(drawn.hi.x(), e.r.second, kMetreTol) << e.name;
    EXPECT_NEAR(drawn.lo.y(), e.z_min, kMetreTol) << e.name;
    EXPECT_NEAR(drawn.hi.y(), e.z_max, kMetreTol) << e.name;
  }
  // The points at their (r, height above the floor).
  const std::vector<const Tag*> dots = Dots(side);
  ASSERT_EQ(static_cast<int>(dots.size()), result_.points - result_.outside);
  std::size_t k = 0;
  for (const placement::CheckedPath& path : result_.paths) {
    for (const placement::CheckedPoint& p : path.points) {
      if (!p.inside) continue;
      EXPECT_NEAR(ValueAt(r, dots[k]->Number("cx")), p.r, kMetreTol);
      EXPECT_NEAR(ValueAt(z, dots[k]->Number("cy")), p.z + 0.45, kMetreTol);
      ++k;
    }
  }
}

TEST_F(CellFigureTest, SideViewIsAnElevationOfWhatFacesThePathsAndWhatStandsBehindAboveTheFloor) {
  // A pillar a quarter turn from the paths (as a column beside the robot), a cabinet behind it.
  placement::Scene scene = scene_;
  const auto box = [](const std::string& name, const Eigen::Vector3d& size,
                      const Eigen::Vector3d& centre) {
    placement::Obstacle o;
    o.name = name;
    o.shape.kind = placement::Shape::Kind::kBox;
    o.shape.box_size = size;
    o.X_AO.translation() = centre;
    return o;
  };
  scene.obstacles.push_back(box("pillar", {0.3, 0.3, 2.5}, {0.0, 1.0, 1.25}));
  scene.obstacles.push_back(box("cabinet", {0.4, 0.6, 1.2}, {-1.2, 0.0, 0.6}));
  // A region reaching 0.6 m below the floor (z = -0.45 in H), as a sampled HPA does.
  const placement::HpaRegion region({Rectangle(0.6, 1.4, -1.05, 0.9)},
                                    {Rectangle(0.5, 0.8, -0.3, 0.9)}, -170 * kDeg, 170 * kDeg);
  const placement::CheckResult result =
      placement::CheckPaths(region, placement::SceneHpaPose(scene), scene.X_WP, scene.paths, 0.01);
  const std::vector<Tag> tags = Tags(CheckSvg(scene, result, region));
  const std::vector<Tag> side = Elements(tags, "side-view").at(0);
  const Scale u = StatedScale(side, "tick-x");
  const Scale z = StatedScale(side, "tick-y");
  const StatedWedge wedge = WedgeOf(side);

  // The pillar is in the floor plan but not in the elevation; the cabinet stands behind the
  // axis (u < 0) as far as its part within the wedge opposite the paths' reaches.
  EXPECT_TRUE(Titled(Elements(tags, "floor-plan").at(0), "body", "pillar").has_value());
  EXPECT_FALSE(Titled(side, "silhouette", "pillar").has_value());
  const std::vector<std::string> texts = Texts(side);
  EXPECT_EQ(std::count(texts.begin(), texts.end(), "pillar"), 0);
  const std::optional<Tag> cabinet = Titled(side, "silhouette", "cabinet");
  ASSERT_TRUE(cabinet.has_value());
  EXPECT_EQ(cabinet->Attribute("data-side"), "behind");
  Box2 drawn;
  for (const auto& [x, y] : test::Points(*cabinet)) drawn.Add({ValueAt(u, x), ValueAt(z, y)});
  const auto [near, far] = RectangleRange(-1.4, -1.0, -0.3, 0.3, wedge, /*behind=*/true);
  EXPECT_NEAR(drawn.hi.x(), -near, kMetreTol);
  EXPECT_NEAR(drawn.lo.x(), -far, kMetreTol);
  EXPECT_NEAR(drawn.hi.y(), 1.2, kMetreTol);

  // The region as the plane cuts it: the front half towards the paths (joint 1 turns it to
  // their azimuth), the back half behind the axis (the arm reaching back over the base), and
  // nothing of either below the floor.
  for (const char* cls : {"region-front", "region-back"}) {
    const std::vector<std::vector<Tag>> polygons = Elements(side, cls);
    ASSERT_EQ(polygons.size(), 1u) << cls;
    Box2 section;
    for (const auto& [x, y] : test::Points(polygons[0][0])) {
      section.Add({ValueAt(u, x), ValueAt(z, y)});
    }
    const bool front = std::string(cls) == "region-front";
    EXPECT_NEAR(section.lo.x(), front ? 0.6 : -0.8, kMetreTol) << cls;
    EXPECT_NEAR(section.hi.x(), front ? 1.4 : -0.5, kMetreTol) << cls;
    EXPECT_NEAR(section.lo.y(), front ? 0.0 : 0.15, kMetreTol) << cls;
  }
  // The frame ends a band of floor (22 units) below the floor, not at the region's lowest point.
  double bottom = NAN;
  for (const Tag& t : side) {
    if (t.name == "rect" && t.Attribute("fill") == "none" && t.Attribute("stroke") == "black") {
      bottom = t.Number("y") + t.Number("height");
    }
  }
  EXPECT_GT(bottom - z(0.0), 10.0);
  EXPECT_LT(bottom - z(0.0), 30.0);
  EXPECT_LT(bottom - z(0.0), 0.6 * (z(0.0) - z(1.0)));
}

TEST_F(CellFigureTest, PointsAreColouredByMarginOnTheScaleTheLegendStates) {
  // The part moved so that some points leave the region: they are crosses, the rest dots.
  placement::Scene moved = scene_;
  moved.X_WP.translation().x() = 1.35;
  const placement::CheckResult result = Check(moved);
  ASSERT_GT(result.outside, 0);
  ASSERT_LT(result.outside, result.points);
  const std::vector<Tag> tags = Tags(CheckSvg(moved, result, region_));
  double top = 0.0;
  for (const placement::CheckedPath& path : result.paths) {
    for (const placement::CheckedPoint& p : path.points) top = std::max(top, p.margin);
  }
  // The legend's bar ends at the largest margin.
  const std::vector<std::vector<Tag>> bars = Elements(tags, "colour-bar");
  ASSERT_GE(bars.size(), 1u);
  const std::vector<std::string> labels = Texts(bars[0]);
  ASSERT_FALSE(labels.empty());
  EXPECT_EQ(labels.back(), FormatFixed(1000 * top, 1) + " mm");
  for (const char* view_class : {"side-view", "floor-plan", "part-margin"}) {
    const std::vector<std::vector<Tag>> views = Elements(tags, view_class);
    ASSERT_EQ(views.size(), 1u) << view_class;
    const std::vector<const Tag*> dots = Dots(views[0]);
    int crosses = 0;
    for (const Tag& t : views[0]) crosses += t.name == "path" && t.Attribute("stroke") == "#b2182b";
    EXPECT_EQ(crosses, result.outside) << view_class;
    ASSERT_EQ(static_cast<int>(dots.size()), result.points - result.outside) << view_class;
    std::size_t k = 0;
    for (const placement::CheckedPath& path : result.paths) {
      for (const placement::CheckedPoint& p : path.points) {
        if (p.inside) EXPECT_EQ(dots[k++]->Attribute("fill"), TrafficLightColour(p.margin / top));
      }
    }
  }
}

TEST_F(CellFigureTest, PartViewNumbersThePathsAndListsEachWithItsWorstMargin) {
  const std::vector<Tag> tags = Tags(CheckSvg(scene_, result_, region_));
  ASSERT_EQ(Elements(tags, "part-margin").size(), 1u);
  EXPECT_EQ(Elements(tags, "part-index").size(), 0u);  // no execution was checked
  const std::vector<std::vector<Tag>> lists = Elements(tags, "path-list");
  ASSERT_EQ(lists.size(), 1u);
  const std::vector<std::string> rows = Texts(lists[0]);
  ASSERT_EQ(rows.size(), result_.paths.size());
  const std::vector<std::string> numbers = Texts(Elements(tags, "part-margin")[0]);
  for (std::size_t k = 0; k < result_.paths.size(); ++k) {
    const placement::CheckedPath& path = result_.paths[k];
    EXPECT_EQ(rows[k], std::to_string(k + 1) + "  " + path.name + ": worst margin " +
                           FormatFixed(1000 * path.worst_margin, 1) + " mm");
    EXPECT_EQ(std::count(numbers.begin(), numbers.end(), std::to_string(k + 1)), 1);
  }
}

TEST_F(CellFigureTest, WithACheckedExecutionThePartViewShowsEachPointsIndex) {
  placement::CheckResult result = result_;
  placement::ExecutionResult execution;
  execution.checked = true;
  for (const placement::CheckedPath& path : result.paths) {
    placement::PathExecution e;
    e.name = path.name;
    e.checked = true;
    e.min_index = 0.5;
    for (std::size_t i = 0; i < path.points.size(); ++i) {
      placement::ExecutedPoint p;
      p.candidates = i == 3 ? 0 : 1;  // one point without a solution
      p.index = 0.3 + 0.6 * static_cast<double>(i) / path.points.size();
      e.points.push_back(p);
    }
    execution.paths.push_back(e);
  }
  result.execution = execution;
  const std::vector<Tag> tags =
      Tags(CheckSvg(result, region_, SceneDrawing(scene_, scene_.X_WP, scene_.X_WB)));
  const std::vector<std::vector<Tag>> views = Elements(tags, "part-index");
  ASSERT_EQ(views.size(), 1u);
  const std::vector<const Tag*> dots = Dots(views[0]);
  int below = 0, expected_below = 0;
  for (const Tag& t : views[0]) below += t.name == "path" && t.Attribute("stroke") == "#b2182b";
  std::size_t k = 0;
  for (const placement::PathExecution& e : execution.paths) {
    for (std::size_t i = 0; i < e.points.size(); ++i) {
      const placement::ExecutedPoint& p = e.points[i];
      if (p.candidates > 0 && p.index < e.min_index) {
        ++expected_below;
        continue;
      }
      ASSERT_LT(k, dots.size());
      EXPECT_EQ(dots[k++]->Attribute("fill"),
                p.candidates > 0 ? TrafficLightColour(p.index) : std::string("white"));
    }
  }
  EXPECT_EQ(k, dots.size());
  EXPECT_EQ(below, expected_below);
  EXPECT_GT(below, 0);
}

TEST_F(CellFigureTest, HeadingGivesTheScenePosesAndTheSummary) {
  const std::string svg = CheckSvg(scene_, result_, region_);
  EXPECT_NE(svg.find(">Path check: " + scene_.path + "</text>"), std::string::npos);
  EXPECT_NE(svg.find(">" + std::to_string(result_.points) +
                     " path points, 0 outside the HPA "
                     "region, worst margin " +
                     FormatFixed(1000 * result_.worst_margin, 1) + " mm</text>"),
            std::string::npos);
  EXPECT_NE(svg.find(">workpiece at xyz [1, 0.1, 0.325] m, rpy [0, 0, 30] deg; robot base at "
                     "xyz [0, 0, 0.45] m, rpy [0, 0, 0] deg</text>"),
            std::string::npos);
}

TEST(FigureScalesTest, TrafficLightRunsRedYellowGreenAndClamps) {
  using Rgb = std::array<double, 3>;
  EXPECT_EQ(TrafficLightRgb(0.0), (Rgb{1, 0, 0}));
  EXPECT_EQ(TrafficLightRgb(0.25), (Rgb{1, 0.5, 0}));
  EXPECT_EQ(TrafficLightRgb(0.5), (Rgb{1, 1, 0}));
  EXPECT_EQ(TrafficLightRgb(1.0), (Rgb{0, 1, 0}));
  EXPECT_EQ(TrafficLightRgb(-3.0), TrafficLightRgb(0.0));
  EXPECT_EQ(TrafficLightRgb(7.0), TrafficLightRgb(1.0));
  EXPECT_EQ(TrafficLightRgb(std::nan("")), TrafficLightRgb(0.0));
  EXPECT_EQ(TrafficLightColour(0.5), "#cccc00");
  EXPECT_EQ(ViridisColour(0.0), "#440154");
  EXPECT_EQ(ViridisColour(1.0), "#fde725");
}

TEST(FigureScalesTest, NiceStepsAndFixedDecimals) {
  EXPECT_DOUBLE_EQ(NiceStep(3.0, 12.0), 0.25);
  EXPECT_DOUBLE_EQ(NiceStep(3.0, 12.0, /*quarter=*/false), 0.5);
  EXPECT_DOUBLE_EQ(NiceStep(4.4, 8.0), 1.0);
  EXPECT_DOUBLE_EQ(NiceStep(30.0, 8.0, false), 5.0);
  EXPECT_EQ(Decimals(0.5, 2), "0.50");
  EXPECT_EQ(Decimals(-0.001, 2), "0.00");
  EXPECT_EQ(Decimals(-0.25, 2), "-0.25");
}

}  // namespace
}  // namespace workcell::io
