#include "path_file.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "workcell/common/input_error.h"

namespace workcell::io {
namespace {

namespace fs = std::filesystem;

using Groups = std::vector<std::pair<int, std::string>>;

/// ASCII DXF text: one group code line and one value line per group, as dxflib reads it.
std::string Dxf(const Groups& groups, const std::string& eol = "\n") {
  std::string text;
  for (const auto& [code, value] : groups) {
    text += std::to_string(code) + eol + value + eol;
  }
  return text;
}

/// The groups of a DXF holding `entities` in an ENTITIES section, the only section dxflib needs.
Groups EntitiesSection(const Groups& entities) {
  Groups groups = {{0, "SECTION"}, {2, "ENTITIES"}};
  groups.insert(groups.end(), entities.begin(), entities.end());
  groups.insert(groups.end(), {{0, "ENDSEC"}, {0, "EOF"}});
  return groups;
}

// A LINE, a closed LWPOLYLINE at elevation 0.25 and a 3D POLYLINE, each on its own layer.
Groups Line() {
  return {{0, "LINE"}, {8, "weld_line"}, {10, "0.0"}, {20, "0.0"},
          {30, "0.0"}, {11, "100"},      {21, "0"},   {31, "50"}};
}

Groups LwPolyline() {
  return {{0, "LWPOLYLINE"}, {8, "weld_loop"}, {90, "4"},  {70, "1"}, {38, "0.25"},
          {10, "0"},         {20, "0"},        {10, "10"}, {20, "0"}, {10, "10"},
          {20, "20"},        {10, "0"},        {20, "20"}};
}

Groups Polyline3d() {
  return {{0, "POLYLINE"}, {8, "weld_3d"}, {66, "1"},      {10, "0"}, {20, "0"}, {30, "0"},
          {70, "8"},       {0, "VERTEX"},  {8, "weld_3d"}, {10, "1"}, {20, "2"}, {30, "3"},
          {70, "32"},      {0, "VERTEX"},  {8, "weld_3d"}, {10, "4"}, {20, "5"}, {30, "6"},
          {70, "32"},      {0, "VERTEX"},  {8, "weld_3d"}, {10, "7"}, {20, "8"}, {30, "10"},
          {70, "32"},      {0, "SEQEND"}};
}

Groups Concat(std::initializer_list<Groups> parts) {
  Groups all;
  for (const Groups& part : parts) all.insert(all.end(), part.begin(), part.end());
  return all;
}

/// Passes when `message` contains every one of `parts`.
::testing::AssertionResult Contains(const std::string& message,
                                    std::initializer_list<std::string> parts) {
  for (const std::string& part : parts) {
    if (message.find(part) == std::string::npos) {
      return ::testing::AssertionFailure() << "'" << part << "' not in: " << message;
    }
  }
  return ::testing::AssertionSuccess();
}

class PathsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("workcell_paths_test_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }

  /// Writes `text` byte for byte to `name` in the test's directory and returns its path.
  std::string Write(const std::string& name, const std::string& text) const {
    const std::string path = (dir_ / name).string();
    std::ofstream out(path, std::ios::binary);
    out << text;
    EXPECT_TRUE(out.good()) << path;
    return path;
  }

  /// The message of the InputError that LoadPaths(path, scale) throws; a failure if it does not.
  static std::string LoadError(const std::string& path, double scale = 1.0) {
    try {
      const std::vector<placement::Polyline> polylines = LoadPaths(path, scale);
      ADD_FAILURE() << path << ": expected an InputError, read " << polylines.size()
                    << " polylines";
    } catch (const InputError& e) {
      return e.what();
    } catch (const std::exception& e) {
      ADD_FAILURE() << path << ": expected an InputError, caught: " << e.what();
    }
    return "";
  }

  fs::path dir_;
};

void ExpectPoint(const Eigen::Vector3d& actual, double x, double y, double z) {
  EXPECT_DOUBLE_EQ(actual.x(), x);
  EXPECT_DOUBLE_EQ(actual.y(), y);
  EXPECT_DOUBLE_EQ(actual.z(), z);
}

// ---------------------------------------------------------------------------------------------
// CSV

TEST_F(PathsTest, CsvWithHeaderBlankLinesAndSpacesInMillimetres) {
  const std::string path = Write("seam.csv",
                                 "x_mm, y_mm, z_mm\n"
                                 "\n"
                                 "  1000 , 2000,3000  \n"
                                 "   \n"
                                 "1500,\t-250.5 , +0\r\n"
                                 "-1e3,0,1.25e2\n"
                                 "\n");
  const std::vector<placement::Polyline> polylines = LoadPaths(path, 0.001);
  ASSERT_EQ(polylines.size(), 1u);
  EXPECT_EQ(polylines[0].name, path);
  EXPECT_FALSE(polylines[0].closed);
  ASSERT_EQ(polylines[0].points_P.size(), 3u);
  ExpectPoint(polylines[0].points_P[0], 1.0, 2.0, 3.0);
  ExpectPoint(polylines[0].points_P[1], 1.5, -0.2505, 0.0);
  ExpectPoint(polylines[0].points_P[2], -1.0, 0.0, 0.125);
}

TEST_F(PathsTest, CsvWithoutHeader) {
  const std::string path = Write("seam.csv", "0,0,0\n0.5,0,0\n0.5,0.25,0\n");
  const std::vector<placement::Polyline> polylines = LoadPaths(path, 1.0);
  ASSERT_EQ(polylines.size(), 1u);
  ASSERT_EQ(polylines[0].points_P.size(), 3u);
  EXPECT_EQ(polylines[0].points_P[0], Eigen::Vector3d(0, 0, 0));
  EXPECT_EQ(polylines[0].points_P[1], Eigen::Vector3d(0.5, 0, 0));
  EXPECT_EQ(polylines[0].points_P[2], Eigen::Vector3d(0.5, 0.25, 0));
}

TEST_F(PathsTest, CsvByteOrderMarkHeaderAndCrLf) {
  const std::string path = Write("seam.csv", "\xEF\xBB\xBFx,y,z\r\n1,2,3\r\n4,5,6\r\n");
  const std::vector<placement::Polyline> polylines = LoadPaths(path, 1.0);
  ASSERT_EQ(polylines.size(), 1u);
  ASSERT_EQ(polylines[0].points_P.size(), 2u);
  EXPECT_EQ(polylines[0].points_P[1], Eigen::Vector3d(4, 5, 6));
}

TEST_F(PathsTest, CsvLastRowRepeatingTheFirstClosesTheLoop) {
  const std::string path = Write("loop.csv", "0,0,0\n1,0,0\n1,1,0\n0,0,0\n");
  const std::vector<placement::Polyline> polylines = LoadPaths(path, 1.0);
  ASSERT_EQ(polylines.size(), 1u);
  EXPECT_TRUE(polylines[0].closed);
  ASSERT_EQ(polylines[0].points_P.size(), 3u);
  EXPECT_EQ(polylines[0].points_P[2], Eigen::Vector3d(1, 1, 0));
}

TEST_F(PathsTest, CsvSixColumnsCarryAUnitAxisPerPointAndKeepItOnALoop) {
  const std::string path =
      Write("axes.csv", "x,y,z,ax,ay,az\n0,0,0,0,0,-2\n1,0,0,3,0,4\n1,1,0,0,1,0\n0,0,0,0,0,-2\n");
  const std::vector<placement::Polyline> polylines = LoadPaths(path, 0.001);
  ASSERT_EQ(polylines.size(), 1u);
  EXPECT_TRUE(polylines[0].closed);
  ASSERT_EQ(polylines[0].axes_P.size(), polylines[0].points_P.size());
  ASSERT_EQ(polylines[0].axes_P.size(), 3u);
  EXPECT_EQ(polylines[0].axes_P[0], Eigen::Vector3d(0, 0, -1));
  EXPECT_LT((polylines[0].axes_P[1] - Eigen::Vector3d(0.6, 0, 0.8)).norm(), 1e-15);
  EXPECT_EQ(polylines[0].points_P[1], Eigen::Vector3d(0.001, 0, 0));  // lengths scaled, axes not
  EXPECT_TRUE(LoadPaths(Write("plain.csv", "0,0,0\n1,0,0\n"), 1.0)[0].axes_P.empty());
}

TEST_F(PathsTest, CsvAxisErrorsNameTheLine) {
  EXPECT_TRUE(Contains(LoadError(Write("five.csv", "0,0,0\n1,0,0,1,0\n")),
                       {"line 2", "three numbers x,y,z or six", "5 fields"}));
  EXPECT_TRUE(Contains(LoadError(Write("mixed.csv", "0,0,0,0,0,1\n1,0,0\n")),
                       {"line 2", "expected 6 numbers as on line 1, found 3"}));
  EXPECT_TRUE(Contains(LoadError(Write("zero.csv", "0,0,0,0,0,1\n1,0,0,0,0,0\n")),
                       {"line 2", "non-zero tool axis"}));
  EXPECT_TRUE(Contains(LoadError(Write("nan.csv", "0,0,0,0,0,1\n1,0,0,0,nan,1\n")),
                       {"line 2", "finite number for ay"}));
}

TEST_F(PathsTest, CsvRowWithTwoFieldsNamesTheLine) {
  const std::string path = Write("bad.csv", "x,y,z\n1,2,3\n1,2\n4,5,6\n");
  EXPECT_TRUE(Contains(LoadError(path), {path, "line 3", "three numbers", "2 fields", "'1,2'"}));
}

TEST_F(PathsTest, CsvShortFirstRowIsAnErrorNotAHeader) {
  const std::string path = Write("bad.csv", "1,2\n4,5,6\n7,8,9\n");
  EXPECT_TRUE(Contains(LoadError(path), {path, "line 1", "'1,2'"}));
}

TEST_F(PathsTest, CsvRowWithFourFields) {
  const std::string path = Write("bad.csv", "1,2,3\n\n4,5,6,7\n");
  EXPECT_TRUE(Contains(LoadError(path), {path, "line 3", "4 fields", "'4,5,6,7'"}));
}

TEST_F(PathsTest, CsvFieldThatIsNotANumber) {
  const std::string path = Write("bad.csv", "1,2,3\n1,2,abc\n");
  EXPECT_TRUE(Contains(LoadError(path), {path, "line 2", "number for z", "'abc'", "'1,2,abc'"}));
}

TEST_F(PathsTest, CsvPartlyNumericFieldIsRejected) {
  // std::stod would read "2.5mm" as 2.5.
  const std::string path = Write("bad.csv", "1,2,3\n1,2.5mm,3\n");
  EXPECT_TRUE(Contains(LoadError(path), {path, "line 2", "number for y", "'2.5mm'"}));
}

TEST_F(PathsTest, CsvDecimalCommaIsRejected) {
  const std::string path = Write("bad.csv", "1;2;3\n4;5;6\n");
  EXPECT_TRUE(Contains(LoadError(path), {path, "line 1", "'1;2;3'"}));
}

TEST_F(PathsTest, CsvNonFiniteNumbers) {
  for (const std::string value : {"inf", "-inf", "nan", "1e400", "infinity"}) {
    SCOPED_TRACE(value);
    const std::string path = Write("bad.csv", "0,0,0\n\n1,2," + value + "\n");
    EXPECT_TRUE(Contains(LoadError(path), {path, "line 3", "finite", "'" + value + "'"}));
  }
}

TEST_F(PathsTest, CsvSecondHeaderIsAnError) {
  const std::string path = Write("bad.csv", "x,y,z\n1,2,3\nx,y,z\n4,5,6\n");
  EXPECT_TRUE(Contains(LoadError(path), {path, "line 3", "'x'"}));
}

TEST_F(PathsTest, CsvWithOnePointOrNone) {
  const std::string one = Write("one.csv", "x,y,z\n1,2,3\n");
  EXPECT_TRUE(Contains(LoadError(one), {one, "expected at least 2 points", "found 1"}));
  const std::string none = Write("none.csv", "x,y,z\n\n");
  EXPECT_TRUE(Contains(LoadError(none), {none, "expected at least 2 points", "found 0"}));
  const std::string empty = Write("empty.csv", "");
  EXPECT_TRUE(Contains(LoadError(empty), {empty, "expected at least 2 points", "found 0"}));
}

TEST_F(PathsTest, CsvBinaryGarbageIsQuotedPrintably) {
  std::string bytes = "1,2,3\n";
  bytes += std::string("\x01\x02\xff\x80,\x1b[31m,", 12) + "\n";
  const std::string path = Write("garbage.csv", bytes);
  const std::string message = LoadError(path);
  EXPECT_TRUE(Contains(message, {path, "line 2"}));
  EXPECT_EQ(message.find('\x1b'), std::string::npos) << message;
}

// ---------------------------------------------------------------------------------------------
// DXF

TEST_F(PathsTest, DxfLineLwPolylineAnd3dPolyline) {
  const std::string path =
      Write("part.dxf", Dxf(EntitiesSection(Concat({Line(), LwPolyline(), Polyline3d()}))));
  const std::vector<placement::Polyline> polylines = LoadPaths(path, 1.0);
  ASSERT_EQ(polylines.size(), 3u);

  EXPECT_EQ(polylines[0].name, path + ":weld_line");
  EXPECT_FALSE(polylines[0].closed);
  ASSERT_EQ(polylines[0].points_P.size(), 2u);
  EXPECT_EQ(polylines[0].points_P[0], Eigen::Vector3d(0, 0, 0));
  EXPECT_EQ(polylines[0].points_P[1], Eigen::Vector3d(100, 0, 50));

  // The LWPOLYLINE's vertices are 2D; their height is the entity's elevation (group 38).
  EXPECT_EQ(polylines[1].name, path + ":weld_loop");
  EXPECT_TRUE(polylines[1].closed);
  ASSERT_EQ(polylines[1].points_P.size(), 4u);
  EXPECT_EQ(polylines[1].points_P[0], Eigen::Vector3d(0, 0, 0.25));
  EXPECT_EQ(polylines[1].points_P[1], Eigen::Vector3d(10, 0, 0.25));
  EXPECT_EQ(polylines[1].points_P[2], Eigen::Vector3d(10, 20, 0.25));
  EXPECT_EQ(polylines[1].points_P[3], Eigen::Vector3d(0, 20, 0.25));

  EXPECT_EQ(polylines[2].name, path + ":weld_3d");
  EXPECT_FALSE(polylines[2].closed);
  ASSERT_EQ(polylines[2].points_P.size(), 3u);
  EXPECT_EQ(polylines[2].points_P[0], Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(polylines[2].points_P[1], Eigen::Vector3d(4, 5, 6));
  EXPECT_EQ(polylines[2].points_P[2], Eigen::Vector3d(7, 8, 10));
}

TEST_F(PathsTest, DxfLengthScale) {
  const std::string path = Write("part.dxf", Dxf(EntitiesSection(Concat({Line(), LwPolyline()}))));
  const std::vector<placement::Polyline> polylines = LoadPaths(path, 0.001);
  ASSERT_EQ(polylines.size(), 2u);
  ExpectPoint(polylines[0].points_P[1], 0.1, 0.0, 0.05);
  ExpectPoint(polylines[1].points_P[2], 0.01, 0.02, 0.00025);
}

TEST_F(PathsTest, DxfWithHeaderBlocksAndCrLfSkipsBlockDefinitions) {
  const Groups groups = Concat({
      {{999, "written by the test"},
       {0, "SECTION"},
       {2, "HEADER"},
       {9, "$ACADVER"},
       {1, "AC1015"},
       {9, "$INSUNITS"},
       {70, "4"},
       {0, "ENDSEC"}},
      {{0, "SECTION"},
       {2, "BLOCKS"},
       {0, "BLOCK"},
       {8, "0"},
       {2, "bolt"},
       {70, "0"},
       {10, "0"},
       {20, "0"},
       {30, "0"}},
      Line(),  // inside the block definition: drawn only through an INSERT
      {{0, "ENDBLK"}, {8, "0"}, {0, "ENDSEC"}},
      EntitiesSection(Polyline3d()),
  });
  const std::string path = Write("part.dxf", Dxf(groups, "\r\n"));
  const std::vector<placement::Polyline> polylines = LoadPaths(path, 1.0);
  ASSERT_EQ(polylines.size(), 1u);
  EXPECT_EQ(polylines[0].name, path + ":weld_3d");
  ASSERT_EQ(polylines[0].points_P.size(), 3u);
  EXPECT_EQ(polylines[0].points_P[2], Eigen::Vector3d(7, 8, 10));
}

TEST_F(PathsTest, Dxf2dPolylineUsesItsElevationAndClosedFlag) {
  const Groups polyline = {{0, "POLYLINE"}, {8, "flat"},   {66, "1"},     {10, "0"},   {20, "0"},
                           {30, "7.5"},     {70, "1"},     {0, "VERTEX"}, {8, "flat"}, {10, "1"},
                           {20, "2"},       {30, "0"},     {0, "VERTEX"}, {8, "flat"}, {10, "3"},
                           {20, "2"},       {0, "VERTEX"}, {8, "flat"},   {10, "3"},   {20, "4"},
                           {0, "SEQEND"}};
  const std::string path = Write("flat.dxf", Dxf(EntitiesSection(polyline)));
  const std::vector<placement::Polyline> polylines = LoadPaths(path, 1.0);
  ASSERT_EQ(polylines.size(), 1u);
  EXPECT_EQ(polylines[0].name, path + ":flat");
  EXPECT_TRUE(polylines[0].closed);
  ASSERT_EQ(polylines[0].points_P.size(), 3u);
  EXPECT_EQ(polylines[0].points_P[0], Eigen::Vector3d(1, 2, 7.5));
  EXPECT_EQ(polylines[0].points_P[2], Eigen::Vector3d(3, 4, 7.5));
}

TEST_F(PathsTest, DxfMirroredLwPolylineIsInItsObjectCoordinateSystem) {
  // Extrusion (0, 0, -1): OCS x is world -x, OCS y is world y, the elevation is along -z.
  const Groups mirrored = {{0, "LWPOLYLINE"}, {8, "mirrored"}, {90, "2"},  {70, "0"},
                           {38, "2"},         {210, "0"},      {220, "0"}, {230, "-1"},
                           {10, "1"},         {20, "2"},       {10, "3"},  {20, "4"}};
  const std::string path = Write("mirror.dxf", Dxf(EntitiesSection(Concat({mirrored, Line()}))));
  const std::vector<placement::Polyline> polylines = LoadPaths(path, 1.0);
  ASSERT_EQ(polylines.size(), 2u);
  ASSERT_EQ(polylines[0].points_P.size(), 2u);
  EXPECT_EQ(polylines[0].points_P[0], Eigen::Vector3d(-1, 2, -2));
  EXPECT_EQ(polylines[0].points_P[1], Eigen::Vector3d(-3, 4, -2));
  EXPECT_EQ(polylines[1].points_P[1], Eigen::Vector3d(100, 0, 50));
}

TEST_F(PathsTest, DxfClosedPolylineRepeatingItsFirstVertexKeepsItOnce) {
  const Groups loop = {{0, "LWPOLYLINE"}, {8, "loop"}, {90, "4"}, {70, "1"}, {10, "0"}, {20, "0"},
                       {10, "1"},         {20, "0"},   {10, "1"}, {20, "1"}, {10, "0"}, {20, "0"}};
  const std::string path = Write("loop.dxf", Dxf(EntitiesSection(loop)));
  const std::vector<placement::Polyline> polylines = LoadPaths(path, 1.0);
  ASSERT_EQ(polylines.size(), 1u);
  EXPECT_TRUE(polylines[0].closed);
  EXPECT_EQ(polylines[0].points_P.size(), 3u);
}

TEST_F(PathsTest, DxfWithOnlyACircle) {
  const Groups circle = {{0, "CIRCLE"}, {8, "holes"}, {10, "0"}, {20, "0"}, {30, "0"}, {40, "5"}};
  const std::string path = Write("circle.dxf", Dxf(EntitiesSection(circle)));
  EXPECT_TRUE(Contains(LoadError(path),
                       {path, "expected at least one LINE, LWPOLYLINE or POLYLINE", "1 CIRCLE"}));
}

TEST_F(PathsTest, DxfTextThatIsNoDxf) {
  const std::string path = Write("notes.dxf", "this is not a drawing\njust words\n");
  EXPECT_TRUE(Contains(LoadError(path), {path, "LINE, LWPOLYLINE or POLYLINE", "found none"}));
}

TEST_F(PathsTest, DxfRandomBytes) {
  std::mt19937 random(99);
  std::string bytes(4096, '\0');
  for (char& byte : bytes) byte = static_cast<char>(random() & 0xff);
  const std::string path = Write("garbage.dxf", bytes);
  EXPECT_TRUE(Contains(LoadError(path), {path, "expected"}));
}

TEST_F(PathsTest, DxfBinaryIsRejected) {
  const std::string path = Write("part.dxf", std::string("AutoCAD Binary DXF\r\n\x1a\0", 22));
  EXPECT_TRUE(Contains(LoadError(path), {path, "binary DXF"}));
}

TEST_F(PathsTest, DxfBadNumberNamesLineAndEntity) {
  // dxflib itself would read "abc" as 0.
  Groups line = Line();
  line[3].second = "abc";  // the LINE's group 20
  const std::string path = Write("bad.dxf", Dxf(EntitiesSection(Concat({LwPolyline(), line}))));
  const int line_of_value = 2 * (2 + static_cast<int>(LwPolyline().size()) + 4);
  EXPECT_TRUE(Contains(LoadError(path), {path, "line " + std::to_string(line_of_value), "LINE",
                                         "group code 20", "expected a number", "'abc'"}));
}

TEST_F(PathsTest, DxfNonFiniteNumber) {
  Groups line = Line();
  line[7].second = "nan";  // group 31
  const std::string path = Write("bad.dxf", Dxf(EntitiesSection(line)));
  EXPECT_TRUE(Contains(LoadError(path), {path, "line 20", "group code 31", "finite", "'nan'"}));
}

TEST_F(PathsTest, DxfArcSegmentIsRejected) {
  Groups loop = LwPolyline();
  loop.insert(loop.begin() + 9, {42, "0.5"});  // bulge of the second vertex
  const std::string path = Write("arc.dxf", Dxf(EntitiesSection(loop)));
  EXPECT_TRUE(Contains(LoadError(path),
                       {path, "LWPOLYLINE at line 5", "'weld_loop'", "vertex 2", "arc", "0.5"}));
}

TEST_F(PathsTest, DxfLwPolylineVertexCountMismatch) {
  // dxflib trusts group 90 and keeps only the last vertex here.
  Groups loop = LwPolyline();
  loop[2].second = "1";
  const std::string path = Write("count.dxf", Dxf(EntitiesSection(loop)));
  EXPECT_TRUE(Contains(LoadError(path), {path, "LWPOLYLINE at line 5", "expected 4 vertices"}));
}

TEST_F(PathsTest, DxfPolylineWithOneVertex) {
  const Groups one = {{0, "POLYLINE"}, {8, "short"}, {66, "1"},    {70, "8"},
                      {0, "VERTEX"},   {8, "short"}, {10, "1"},    {20, "2"},
                      {30, "3"},       {70, "32"},   {0, "SEQEND"}};
  const std::string path = Write("one.dxf", Dxf(EntitiesSection(one)));
  EXPECT_TRUE(Contains(LoadError(path), {path, "POLYLINE at line 5", "'short'",
                                         "expected at least 2 vertices, found 1"}));
}

TEST_F(PathsTest, DxfCountsBeyondTheLimitAreRejectedBeforeDxflibAllocates) {
  // dxflib would allocate 4 * 1073741825 doubles in int arithmetic (4 after the overflow) and
  // write a billion vertices into them.
  Groups loop = LwPolyline();
  loop[2].second = "1073741825";
  const std::string path = Write("huge.dxf", Dxf(EntitiesSection(loop)));
  EXPECT_TRUE(
      Contains(LoadError(path),
               {path, "line 10", "LWPOLYLINE starting at line 5", "group code 90 (vertex count)",
                "expected 0 to 10000000 per entity", "found '1073741825'"}));
  // Counts of entities that are not paths too: a SPLINE's control points (3 * count doubles), a
  // LEADER's vertices, whose 22147483647 dxflib's int keeps as 672647167; negative counts.
  for (const auto& [kind, code, value] : std::vector<std::tuple<std::string, int, std::string>>{
           {"SPLINE", 73, "1431655766"},
           {"SPLINE", 72, "10000001"},
           {"LEADER", 76, "22147483647"},
           {"POLYLINE", 71, "99999999999999999999"},
           {"LWPOLYLINE", 90, "-1"}}) {
    const Groups entity = {{0, kind}, {8, "layer"}, {code, value}};
    const std::string file =
        Write(kind + std::to_string(code) + ".dxf", Dxf(EntitiesSection(Concat({entity, Line()}))));
    EXPECT_TRUE(
        Contains(LoadError(file), {file, kind + " starting at line 5",
                                   "group code " + std::to_string(code), "'" + value + "'"}));
  }
  // dxflib also switches entity kind at a group 9 (a header variable's name).
  const Groups header = {
      {0, "SECTION"}, {2, "HEADER"}, {9, "LWPOLYLINE"}, {90, "1073741825"}, {0, "ENDSEC"}};
  const std::string variable =
      Write("variable.dxf", Dxf(Concat({header, EntitiesSection(Line())})));
  EXPECT_TRUE(Contains(LoadError(variable), {variable, "group code 90 (vertex count)"}));
  // The limit itself is a count dxflib may allocate.
  loop = LwPolyline();
  loop[2].second = "4";
  EXPECT_EQ(LoadPaths(Write("four.dxf", Dxf(EntitiesSection(loop))), 1.0).size(), 1u);
}

TEST_F(PathsTest, DxfCommentDxflibCannotParseIsAnError) {
  // dxflib reads a version after a comment "dxflib" with substr(7): std::out_of_range.
  const std::string path =
      Write("comment.dxf", Dxf(Concat({{{999, "dxflib"}}, EntitiesSection(Line())})));
  EXPECT_TRUE(Contains(LoadError(path), {path, "line 2", "group code 999"}));
  const std::string versioned =
      Write("versioned.dxf", Dxf(Concat({{{999, "dxflib 3.26.4.0"}}, EntitiesSection(Line())})));
  EXPECT_EQ(LoadPaths(versioned, 1.0).size(), 1u);
}

// ---------------------------------------------------------------------------------------------
// OBJ (assimp)

TEST_F(PathsTest, ObjOpenPolyline) {
  const std::string path = Write("open.obj", "v 0 0 0\nv 1 0 0\nv 1 2 0\nv 1 2 3\nl 1 2 3 4\n");
  const std::vector<placement::Polyline> polylines = LoadPaths(path, 1.0);
  ASSERT_EQ(polylines.size(), 1u);
  EXPECT_EQ(polylines[0].name, path);  // no object name in the file
  EXPECT_FALSE(polylines[0].closed);
  ASSERT_EQ(polylines[0].points_P.size(), 4u);
  EXPECT_EQ(polylines[0].points_P[0], Eigen::Vector3d(0, 0, 0));
  EXPECT_EQ(polylines[0].points_P[1], Eigen::Vector3d(1, 0, 0));
  EXPECT_EQ(polylines[0].points_P[2], Eigen::Vector3d(1, 2, 0));
  EXPECT_EQ(polylines[0].points_P[3], Eigen::Vector3d(1, 2, 3));
}

TEST_F(PathsTest, ObjClosedLoop) {
  const std::string path = Write("loop.obj", "v 0 0 0\nv 2 0 0\nv 2 1 0\nv 0 1 0\nl 1 2 3 4 1\n");
  const std::vector<placement::Polyline> polylines = LoadPaths(path, 1.0);
  ASSERT_EQ(polylines.size(), 1u);
  EXPECT_TRUE(polylines[0].closed);
  ASSERT_EQ(polylines[0].points_P.size(), 4u);
  EXPECT_EQ(polylines[0].points_P[0], Eigen::Vector3d(0, 0, 0));
  EXPECT_EQ(polylines[0].points_P[3], Eigen::Vector3d(0, 1, 0));
}

TEST_F(PathsTest, ObjTwoObjectsGiveTwoNamedPolylines) {
  const std::string path = Write("seams.obj",
                                 "v 0 0 0\nv 1 0 0\nv 2 0 0\n"
                                 "v 0 5 0\nv 0 5 1\n"
                                 "o seamA\nl 1 2 3\n"
                                 "o seamB\nl 4 5\n");
  const std::vector<placement::Polyline> polylines = LoadPaths(path, 1.0);
  ASSERT_EQ(polylines.size(), 2u);
  EXPECT_EQ(polylines[0].name, path + ":seamA");
  EXPECT_EQ(polylines[0].points_P.size(), 3u);
  EXPECT_EQ(polylines[0].points_P[2], Eigen::Vector3d(2, 0, 0));
  EXPECT_EQ(polylines[1].name, path + ":seamB");
  ASSERT_EQ(polylines[1].points_P.size(), 2u);
  EXPECT_EQ(polylines[1].points_P[0], Eigen::Vector3d(0, 5, 0));
  EXPECT_EQ(polylines[1].points_P[1], Eigen::Vector3d(0, 5, 1));
}

TEST_F(PathsTest, ObjSeparateLineStatementsChainWhenTheyShareAVertex) {
  const std::string path = Write("chain.obj",
                                 "v 0 0 0\nv 1 0 0\nv 2 0 0\nv 3 0 0\nv 9 9 9\nv 9 9 8\n"
                                 "l 1 2\nl 2 3\nl 4 3\n"  // the last one written backwards
                                 "l 5 6\n");
  const std::vector<placement::Polyline> polylines = LoadPaths(path, 1.0);
  ASSERT_EQ(polylines.size(), 2u);
  ASSERT_EQ(polylines[0].points_P.size(), 4u);
  EXPECT_EQ(polylines[0].points_P[3], Eigen::Vector3d(3, 0, 0));
  EXPECT_EQ(polylines[1].points_P.size(), 2u);
}

TEST_F(PathsTest, ObjTrianglesAndLinesKeepOnlyLines) {
  const std::string path = Write("mixed.obj",
                                 "v 0 0 0\nv 4 0 0\nv 4 4 0\nv 0 4 0\n"
                                 "f 1 2 3\nf 1 3 4\n"
                                 "l 1 3\n");
  const std::vector<placement::Polyline> polylines = LoadPaths(path, 0.5);
  ASSERT_EQ(polylines.size(), 1u);
  ASSERT_EQ(polylines[0].points_P.size(), 2u);
  EXPECT_EQ(polylines[0].points_P[0], Eigen::Vector3d(0, 0, 0));
  EXPECT_EQ(polylines[0].points_P[1], Eigen::Vector3d(2, 2, 0));
}

TEST_F(PathsTest, ObjLengthScale) {
  const std::string path = Write("mm.obj", "v 1000 0 -500\nv 0 250 0\nl 1 2\n");
  const std::vector<placement::Polyline> polylines = LoadPaths(path, 0.001);
  ASSERT_EQ(polylines.size(), 1u);
  ExpectPoint(polylines[0].points_P[0], 1.0, 0.0, -0.5);
  ExpectPoint(polylines[0].points_P[1], 0.0, 0.25, 0.0);
}

TEST_F(PathsTest, ColladaNodeTransformsAreApplied) {
  // part: translation (10, 20, 30); seam node below it: 90 degrees about z. Z_UP is not turned
  // into Y_UP: the part frame is the file's frame.
  const std::string path = Write("part.dae", R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="meter" meter="1"/><up_axis>Z_UP</up_axis></asset>
  <library_geometries>
    <geometry id="seam-geom" name="seam">
      <mesh>
        <source id="pos">
          <float_array id="pos-array" count="9">1 0 0 2 0 0 2 1 0</float_array>
          <technique_common><accessor source="#pos-array" count="3" stride="3">
            <param name="X" type="float"/><param name="Y" type="float"/>
            <param name="Z" type="float"/>
          </accessor></technique_common>
        </source>
        <vertices id="verts"><input semantic="POSITION" source="#pos"/></vertices>
        <lines count="2"><input semantic="VERTEX" source="#verts" offset="0"/><p>0 1 1 2</p></lines>
      </mesh>
    </geometry>
  </library_geometries>
  <library_visual_scenes>
    <visual_scene id="scene">
      <node id="part" name="part">
        <matrix>1 0 0 10 0 1 0 20 0 0 1 30 0 0 0 1</matrix>
        <node id="seam" name="seam">
          <matrix>0 -1 0 0 1 0 0 0 0 0 1 0 0 0 0 1</matrix>
          <instance_geometry url="#seam-geom"/>
        </node>
      </node>
    </visual_scene>
  </library_visual_scenes>
  <scene><instance_visual_scene url="#scene"/></scene>
</COLLADA>
)");
  const std::vector<placement::Polyline> polylines = LoadPaths(path, 1.0);
  ASSERT_EQ(polylines.size(), 1u);
  EXPECT_EQ(polylines[0].name.rfind(path + ":", 0), 0u) << polylines[0].name;
  ASSERT_EQ(polylines[0].points_P.size(), 3u);
  EXPECT_EQ(polylines[0].points_P[0], Eigen::Vector3d(10, 21, 30));
  EXPECT_EQ(polylines[0].points_P[1], Eigen::Vector3d(10, 22, 30));
  EXPECT_EQ(polylines[0].points_P[2], Eigen::Vector3d(9, 22, 30));
}

// ---------------------------------------------------------------------------------------------
// Bad files

TEST_F(PathsTest, MissingFile) {
  for (const std::string name : {"missing.csv", "missing.dxf", "missing.obj"}) {
    const std::string path = (dir_ / name).string();
    EXPECT_TRUE(Contains(LoadError(path), {path, "no such file"}));
  }
}

TEST_F(PathsTest, Directory) {
  // dxflib would loop forever reading a directory.
  for (const std::string name : {"folder.csv", "folder.dxf", "folder.obj"}) {
    const std::string path = (dir_ / name).string();
    fs::create_directories(path);
    EXPECT_TRUE(Contains(LoadError(path), {path, "directory"}));
  }
}

TEST_F(PathsTest, BinaryGarbageNamedObj) {
  std::mt19937 random(12345);
  std::string bytes(4096, '\0');
  // No 'l' bytes: a statement starting with one is the line-element check's (a test of its own).
  for (char& byte : bytes) byte = static_cast<char>(random() & 0xff);
  for (char& byte : bytes) byte = byte == 'l' ? 'k' : byte;
  const std::string path = Write("garbage.obj", bytes);
  EXPECT_TRUE(Contains(LoadError(path), {path, "expected a mesh file"}));
}

// assimp 5.2 reserves no vertex for a line of one vertex but stores one: a later line of 3 or
// more vertices then writes past the vertex array (heap corruption, found by the OBJ fuzzer).
TEST_F(PathsTest, ObjLineOfOneVertexIsRejectedBeforeAssimpReadsIt) {
  const std::string vertices = "v 1 1 1\nv 2 2 2\nv 3 3 3\n";
  const std::string path = Write("short.obj", vertices + "l 1\nl 1\nl 1 2 3\n");
  EXPECT_TRUE(Contains(LoadError(path),
                       {path + ": line 4: 'l 1': expected a line element ('l') of at least 2 "
                               "vertices, found 1"}));
  // Texture-only references ("/2") are no vertices; the keyword may be glued to more letters.
  EXPECT_TRUE(Contains(LoadError(Write("slash.obj", vertices + "l 1 2\nlx 3 /2\n")),
                       {"line 5:", "found 1"}));
  EXPECT_TRUE(
      Contains(LoadError(Write("empty.obj", vertices + "l 1 2\nl\n")), {"line 5:", "found 0"}));
  // A continuation ('\\' before the line end) joins the next line to the statement, so that
  // "l 1 \\" + "2" is a line of two vertices, and a continued line's first byte starts
  // nothing.
  const std::vector<placement::Polyline> joined =
      LoadPaths(Write("joined.obj", vertices + "l 1 \\\n2 3\n# a note \\\nl 3\n"), 1.0);
  ASSERT_EQ(joined.size(), 1u);
  EXPECT_EQ(joined[0].points_P.size(), 3u);
  // ... but a continuation onto an empty line ends the statement there: one vertex.
  EXPECT_TRUE(Contains(LoadError(Write("cont.obj", vertices + "l 1 2\nl 3 \\\n\nl 1 2 3\n")),
                       {"line 5:", "found 1"}));
}

// Two readers claim .gltf (glTF 1 and 2): when neither recognises the bytes assimp 5.2 offers
// them to every reader, the OBJ reader among them, which would read these as OBJ.
TEST_F(PathsTest, GltfThatNoGltfReaderRecognisesIsNotHandedToOtherReaders) {
  const std::string path = Write("paths.gltf", "v 1 1 1\nv 2 2 2\nl 1 2\n");
  EXPECT_TRUE(Contains(LoadError(path), {path,
                                         "expected a .gltf file that one of assimp's "
                                         "readers of the extension (",
                                         "glTF"}));
}

TEST_F(PathsTest, TextFileNamedStl) {
  const std::string path = Write("notes.stl", std::string(200, 'x') + "\nnot a mesh at all\n");
  EXPECT_TRUE(Contains(LoadError(path), {path, "STL"}));
}

TEST_F(PathsTest, ObjWithOnlyTriangles) {
  const std::string path = Write("part.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  EXPECT_TRUE(Contains(LoadError(path),
                       {path, "no line elements (paths need OBJ 'l' lines, a DXF or a CSV)"}));
}

TEST_F(PathsTest, ObjLinesOfZeroLengthHaveNoUsablePoint) {
  // 'l 1 1', two vertices at one position (joined into one by assimp), and NaN vertices.
  for (const auto& [name, text] : std::vector<std::pair<std::string, std::string>>{
           {"same_vertex.obj", "v 0 0 0\nv 1 0 0\nl 1 1\n"},
           {"same_position.obj", "v 1 2 3\nv 1 2 3\nl 1 2\n"},
           {"nan.obj", "v nan nan nan\nv nan nan nan\nl 1 2\n"}}) {
    const std::string path = Write(name, text);
    EXPECT_TRUE(Contains(LoadError(path), {path, "no usable point"}));
  }
}

TEST_F(PathsTest, UnknownExtension) {
  const std::string path = Write("seam.xyz123", "1,2,3\n4,5,6\n");
  EXPECT_TRUE(Contains(LoadError(path), {path, "'.xyz123'", ".csv", ".dxf", ".obj", ".stl"}));
  const std::string bare = Write("seam", "1,2,3\n4,5,6\n");
  EXPECT_TRUE(Contains(LoadError(bare), {bare, "no extension"}));
}

TEST_F(PathsTest, ExtensionsAreCaseInsensitive) {
  const std::string csv = Write("SEAM.CSV", "1,2,3\n4,5,6\n");
  EXPECT_EQ(LoadPaths(csv, 1.0).size(), 1u);
  const std::string dxf = Write("PART.DXF", Dxf(EntitiesSection(Line())));
  EXPECT_EQ(LoadPaths(dxf, 1.0).size(), 1u);
}

TEST_F(PathsTest, BadLengthScale) {
  const std::string path = Write("seam.csv", "1,2,3\n4,5,6\n");
  EXPECT_THROW(LoadPaths(path, 0.0), std::logic_error);
  EXPECT_THROW(LoadPaths(path, -1.0), std::logic_error);
  EXPECT_THROW(LoadPaths(path, std::numeric_limits<double>::quiet_NaN()), std::logic_error);
}

}  // namespace
}  // namespace workcell::io
