#include "workcell/io/figures.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

#include "test_models.h"
#include "workcell/hpa/hpa.h"
#include "workcell/io/model_file.h"
#include "workcell/io/scene_file.h"
#include "workcell/placement/check.h"
#include "workcell/placement/tessellation.h"
#include "xml_well_formed.h"

namespace workcell::io {
namespace {

namespace fs = std::filesystem;
constexpr double kDeg = std::numbers::pi / 180.0;

// A name with every character that broke the figures: markup characters, a quote, an
// apostrophe, a Latin-1 byte (not UTF-8) and a control character.
const std::string kNasty = "R&D <arm> \"7\" O'Neil caf\xE9\x01";
// What the figures must show for it: entities, U+FFFD for the Latin-1 byte, no control.
const std::string kNastyShown = "R&amp;D &lt;arm&gt; \"7\" O'Neil caf\xEF\xBF\xBD";

std::vector<Eigen::Vector2d> Rectangle(double r0, double r1, double z0, double z1) {
  return {{r0, z0}, {r1, z0}, {r1, z1}, {r0, z1}};
}

// Front r in [0.6, 1.4], back r in [0.5, 0.8], z in [-0.3, 0.9]; joint 1 within +-170 deg, so
// that the top view draws both wedges as arcs.
placement::HpaRegion TestRegion() {
  return placement::HpaRegion({Rectangle(0.6, 1.4, -0.3, 0.9)}, {Rectangle(0.5, 0.8, -0.3, 0.9)},
                              -170 * kDeg, 170 * kDeg);
}

std::string TempFile(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / "workcell_figures_test";
  fs::create_directories(dir);
  return (dir / name).string();
}

void ExpectWellFormed(const std::string& svg, const std::string& name) {
  EXPECT_EQ(test::XmlWellFormedError(svg), "") << name;
  if (test::HavePythonXml()) {
    EXPECT_TRUE(test::PythonParsesXml(svg, TempFile(name))) << name << ": python3's minidom";
  }
}

TEST(XmlCheckTest, AcceptsWellFormedDocuments) {
  for (const char* doc : {
           "<a/>",
           "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<a>\n</a>\n",
           "<a x='1' y=\"it's\">t &amp; &lt;b&gt; &quot;&apos; &#233;&#x20AC;</a>",
           "<a><!-- <not> & markup --><b c=\"&#10;\">caf\xC3\xA9 \xF0\x9F\x98\x80</b><b/></a>",
           "<a><![CDATA[<raw> & ]]></a>",
       }) {
    EXPECT_EQ(test::XmlWellFormedError(doc), "") << doc;
  }
}

// The check must be able to fail, or the figure tests prove nothing.
TEST(XmlCheckTest, RejectsBrokenDocuments) {
  for (const char* doc : {
           "",
           "text",
           "<text>R&D</text>",  // a bare ampersand, as names used to give
           "<text>a < b</text>",
           "<title>caf\xE9</title>",   // a Latin-1 byte
           "<title>bell\x07</title>",  // a control character
           "<title>&#1;</title>",      // a reference to one
           "<title>&nbsp;</title>",    // an entity XML does not predefine
           "<title>&#xD800;</title>",  // a surrogate
           "<t>]]></t>",
           "<polygon fill=\"#a\"b\"/>",  // a quote inside a value
           "<polygon fill=\"a<b\"/>",
           "<polygon fill=red/>",
           "<polygon fill=\"a\"stroke=\"b\"/>",  // no space between attributes
           "<polygon fill=\"a\" fill=\"b\"/>",
           "<g><rect></g></rect>",
           "<g>",
           "<g></g><g></g>",
           "<g></g>trailing",
           "<!DOCTYPE svg><svg/>",
           "<1a/>",
       }) {
    EXPECT_NE(test::XmlWellFormedError(doc), "") << ::testing::PrintToString(std::string(doc));
  }
}

TEST(XmlCheckTest, PythonRejectsABrokenDocument) {
  if (!test::HavePythonXml()) GTEST_SKIP() << "python3 with xml.dom.minidom not found";
  EXPECT_TRUE(test::PythonParsesXml("<svg><text>R&amp;D</text></svg>", TempFile("good.svg")));
  EXPECT_FALSE(test::PythonParsesXml("<svg><text>R&D</text></svg>", TempFile("bad.svg")));
}

TEST(FiguresTest, HpaSvgIsWellFormedForAnyRobotName) {
  const robot::RobotModel model = LoadRobotModel(test::SourcePath("models/puma560.yaml"));
  hpa::HpaOptions options;
  options.samples = 20000;
  options.thresholds = {0.5, 0.7};
  options.cell = 0.02;
  options.lists = 20;
  hpa::HpaResult result = hpa::ComputeHpa(model, options);
  ASSERT_FALSE(result.profiles.empty());
  result.robot = kNasty;
  const std::string svg = HpaSvg(result);
  ExpectWellFormed(svg, "hpa.svg");
  EXPECT_NE(svg.find("High Performance Area: " + kNastyShown + "</text>"), std::string::npos);
}

TEST(FiguresTest, CheckSvgIsWellFormedForAnySceneAndBodyName) {
  const placement::HpaRegion region = TestRegion();
  placement::Polyline path;
  path.name = kNasty;
  path.points_P = {{0.8, 0.2, 0.1}, {1.2, -0.4, 0.3}, {2.5, 0.0, 0.2}};  // the last one outside
  placement::CheckResult result = placement::CheckPaths(
      region, Eigen::Isometry3d::Identity(), Eigen::Isometry3d::Identity(), {path}, 0.05);
  result.scene = "/cells/" + kNasty + "/scene.yaml";
  ASSERT_GT(result.outside, 0);
  ASSERT_LT(result.outside, result.points);

  const std::string plain = CheckSvg(result, region);
  ExpectWellFormed(plain, "check.svg");
  EXPECT_NE(plain.find("Path check: /cells/" + kNastyShown + "/scene.yaml</text>"),
            std::string::npos);

  // A body's name is its tooltip and its label; its colour, an attribute, must not break out.
  CellDrawing cell;
  placement::Shape box;
  box.kind = placement::Shape::Kind::kBox;
  box.box_size = {0.3, 0.4, 0.2};
  cell.bodies = {{kNasty, placement::ShapeMesh(box), "#8c8c8c\" onload=\"alert('x')"}};
  cell.heading = {"Title: " + kNasty};
  const std::string titled = CheckSvg(result, region, cell);
  ExpectWellFormed(titled, "check_outlines.svg");
  EXPECT_NE(titled.find("<title>" + kNastyShown + "</title>"), std::string::npos);
  EXPECT_NE(titled.find(">" + kNastyShown + "</text>"), std::string::npos);
  EXPECT_NE(titled.find("fill=\"#8c8c8c&quot; onload=&quot;alert(&apos;x&apos;)\""),
            std::string::npos);
  EXPECT_NE(titled.find(">Title: " + kNastyShown + "</text>"), std::string::npos);
}

TEST(FiguresTest, PlaceSvgIsWellFormedForAnyScenePathAndObstacleName) {
  placement::Scene scene = LoadScene(test::SourcePath("scenes/weld_bracket/scene.yaml"));
  ASSERT_FALSE(scene.obstacles.empty());
  scene.path = "/cells/" + kNasty + "/scene.yaml";
  scene.obstacles[0].name = kNasty;
  placement::PlacementResult result;  // infeasible: the other heading
  result.X_WP = scene.X_WP;
  result.X_WB = scene.X_WB;
  const std::string svg = PlaceSvg(scene, result, TestRegion());
  ExpectWellFormed(svg, "place.svg");
  EXPECT_NE(svg.find("Best infeasible placement: /cells/" + kNastyShown + "/scene.yaml</text>"),
            std::string::npos);
  EXPECT_NE(svg.find("<title>" + kNastyShown + "</title>"), std::string::npos);
}

}  // namespace
}  // namespace workcell::io
