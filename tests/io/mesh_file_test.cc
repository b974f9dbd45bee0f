#include "mesh_file.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <bit>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "workcell/common/input_error.h"

namespace workcell::io {
namespace {

namespace fs = std::filesystem;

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

/// Volume enclosed by a closed mesh (divergence theorem): positive when every triangle is
/// counter-clockwise seen from outside, so it checks completeness and orientation at once.
double SignedVolume(const placement::TriangleMesh& mesh) {
  double volume = 0.0;
  for (const Eigen::Vector3i& t : mesh.triangles) {
    volume += mesh.vertices[t[0]].dot(mesh.vertices[t[1]].cross(mesh.vertices[t[2]])) / 6.0;
  }
  return volume;
}

void ExpectValidIndices(const placement::TriangleMesh& mesh) {
  for (const Eigen::Vector3i& t : mesh.triangles) {
    for (int c = 0; c < 3; ++c) {
      EXPECT_GE(t[c], 0);
      EXPECT_LT(t[c], static_cast<int>(mesh.vertices.size()));
    }
  }
}

/// An axis-aligned cube with edge `side` as six quads, counter-clockwise seen from outside.
std::string CubeObj(const std::string& side) {
  const std::string s = side;
  return "v 0 0 0\nv " + s + " 0 0\nv " + s + " " + s + " 0\nv 0 " + s + " 0\n" +  //
         "v 0 0 " + s + "\nv " + s + " 0 " + s + "\nv " + s + " " + s + " " + s + "\nv 0 " + s +
         " " + s + "\n" + "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n";
}

// The tetrahedron (0,0,0), (1,0,0), (0,1,0), (0,0,1): volume 1/6.
const std::array<std::array<std::array<float, 3>, 3>, 4> kTetrahedron = {{
    {{{0, 0, 0}, {0, 1, 0}, {1, 0, 0}}},
    {{{0, 0, 0}, {1, 0, 0}, {0, 0, 1}}},
    {{{0, 0, 0}, {0, 0, 1}, {0, 1, 0}}},
    {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}},
}};

std::string AsciiStl() {
  std::string text = "solid tetra\n";
  for (const auto& facet : kTetrahedron) {
    const Eigen::Vector3f a(facet[0].data()), b(facet[1].data()), c(facet[2].data());
    const Eigen::Vector3f n = (b - a).cross(c - a).normalized();
    text += "  facet normal " + std::to_string(n.x()) + " " + std::to_string(n.y()) + " " +
            std::to_string(n.z()) + "\n    outer loop\n";
    for (const auto& v : facet) {
      text += "      vertex " + std::to_string(v[0]) + " " + std::to_string(v[1]) + " " +
              std::to_string(v[2]) + "\n";
    }
    text += "    endloop\n  endfacet\n";
  }
  return text + "endsolid tetra\n";
}

/// A binary STL: an 80-byte header, a little-endian triangle count, 50 bytes per triangle.
std::string BinaryStl(const std::string& header) {
  static_assert(std::endian::native == std::endian::little, "the test writes host floats");
  std::string bytes = header;
  bytes.resize(80, ' ');
  const std::uint32_t count = kTetrahedron.size();
  bytes.append(reinterpret_cast<const char*>(&count), sizeof count);
  for (const auto& facet : kTetrahedron) {
    const std::array<float, 3> normal = {0, 0, 0};  // readers recompute it
    bytes.append(reinterpret_cast<const char*>(normal.data()), sizeof normal);
    for (const auto& v : facet) bytes.append(reinterpret_cast<const char*>(v.data()), sizeof v);
    bytes.append(2, '\0');  // attribute byte count
  }
  return bytes;
}

/// A COLLADA file with one triangle under a node with `matrix` (row-major 4x4), in metres.
std::string ColladaTriangle(const std::string& matrix, const std::string& unit = "1",
                            const std::string& up = "Z_UP") {
  return R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="unit" meter=")" +
         unit + R"("/><up_axis>)" + up + R"(</up_axis></asset>
  <library_geometries>
    <geometry id="tri-geom" name="tri">
      <mesh>
        <source id="pos">
          <float_array id="pos-array" count="9">1 0 0 2 0 0 1 1 0</float_array>
          <technique_common><accessor source="#pos-array" count="3" stride="3">
            <param name="X" type="float"/><param name="Y" type="float"/>
            <param name="Z" type="float"/>
          </accessor></technique_common>
        </source>
        <vertices id="verts"><input semantic="POSITION" source="#pos"/></vertices>
        <triangles count="1"><input semantic="VERTEX" source="#verts" offset="0"/><p>0 1 2</p>
        </triangles>
      </mesh>
    </geometry>
  </library_geometries>
  <library_visual_scenes>
    <visual_scene id="scene">
      <node id="part" name="part">
        <matrix>)" +
         matrix + R"(</matrix>
        <instance_geometry url="#tri-geom"/>
      </node>
    </visual_scene>
  </library_visual_scenes>
  <scene><instance_visual_scene url="#scene"/></scene>
</COLLADA>
)";
}

class MeshTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("workcell_mesh_test_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }

  /// Writes `bytes` to `name` in the test's directory and returns its path.
  std::string Write(const std::string& name, const std::string& bytes) const {
    const std::string path = (dir_ / name).string();
    std::ofstream out(path, std::ios::binary);
    out << bytes;
    EXPECT_TRUE(out.good()) << path;
    return path;
  }

  /// The message of the InputError that LoadMesh(path) throws; a failure if it does not.
  static std::string LoadError(const std::string& path) {
    try {
      const placement::TriangleMesh mesh = LoadMesh(path, 1.0);
      ADD_FAILURE() << path << ": expected an InputError, read " << mesh.triangles.size()
                    << " triangles";
    } catch (const InputError& e) {
      return e.what();
    } catch (const std::exception& e) {
      ADD_FAILURE() << path << ": expected an InputError, caught: " << e.what();
    }
    return "";
  }

  fs::path dir_;
};

TEST_F(MeshTest, ObjCubeQuadsAreTriangulated) {
  const placement::TriangleMesh mesh = LoadMesh(Write("cube.obj", CubeObj("1")), 1.0);
  EXPECT_EQ(mesh.vertices.size(), 8u);
  EXPECT_EQ(mesh.triangles.size(), 12u);
  ExpectValidIndices(mesh);
  EXPECT_NEAR(SignedVolume(mesh), 1.0, 1e-12);
  // Every triangle faces away from the cube's centre.
  const Eigen::Vector3d centre(0.5, 0.5, 0.5);
  for (const Eigen::Vector3i& t : mesh.triangles) {
    const Eigen::Vector3d& a = mesh.vertices[t[0]];
    const Eigen::Vector3d normal = (mesh.vertices[t[1]] - a).cross(mesh.vertices[t[2]] - a);
    EXPECT_GT(normal.dot(a - centre), 0.0);
  }
}

TEST_F(MeshTest, LengthScaleIsApplied) {
  const placement::TriangleMesh mesh = LoadMesh(Write("cube_mm.obj", CubeObj("1000")), 0.001);
  ASSERT_EQ(mesh.vertices.size(), 8u);
  EXPECT_NEAR(SignedVolume(mesh), 1.0, 1e-12);
  for (const Eigen::Vector3d& v : mesh.vertices) {
    for (int i = 0; i < 3; ++i) EXPECT_TRUE(v[i] == 0.0 || std::abs(v[i] - 1.0) < 1e-15) << v;
  }
}

TEST_F(MeshTest, AsciiStl) {
  const placement::TriangleMesh mesh = LoadMesh(Write("tetra.stl", AsciiStl()), 1.0);
  // STL repeats each corner per facet; equal positions become one vertex.
  EXPECT_EQ(mesh.vertices.size(), 4u);
  EXPECT_EQ(mesh.triangles.size(), 4u);
  ExpectValidIndices(mesh);
  EXPECT_NEAR(SignedVolume(mesh), 1.0 / 6.0, 1e-12);
}

TEST_F(MeshTest, BinaryStl) {
  const placement::TriangleMesh mesh =
      LoadMesh(Write("tetra.stl", BinaryStl("binary tetrahedron")), 2.0);
  EXPECT_EQ(mesh.vertices.size(), 4u);
  EXPECT_EQ(mesh.triangles.size(), 4u);
  EXPECT_NEAR(SignedVolume(mesh), 8.0 / 6.0, 1e-12);  // scale 2: volume times 8
}

TEST_F(MeshTest, BinaryStlWhoseHeaderBeginsWithSolid) {
  // Exporters do write "solid ..." into binary headers: the size decides, not the prefix.
  const placement::TriangleMesh mesh =
      LoadMesh(Write("tetra.stl", BinaryStl("solid tetra binary")), 1.0);
  EXPECT_EQ(mesh.vertices.size(), 4u);
  EXPECT_EQ(mesh.triangles.size(), 4u);
  EXPECT_NEAR(SignedVolume(mesh), 1.0 / 6.0, 1e-12);
}

TEST_F(MeshTest, ObjLinesAreIgnored) {
  const std::string path = Write("mixed.obj",
                                 "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 5 5 5\nv 6 6 6\n"
                                 "f 1 2 3\nl 4 5\nl 1 4\n");
  const placement::TriangleMesh mesh = LoadMesh(path, 1.0);
  ASSERT_EQ(mesh.triangles.size(), 1u);
  EXPECT_EQ(mesh.vertices.size(), 3u);  // the line-only vertices are not kept
  for (const Eigen::Vector3d& v : mesh.vertices) EXPECT_LE(v.norm(), 1.0);
}

TEST_F(MeshTest, NodeTransformIsApplied) {
  // Rotation by 90 degrees about z, then translation (10, 20, 30).
  const std::string path = Write("tri.dae", ColladaTriangle("0 -1 0 10 1 0 0 20 0 0 1 30 0 0 0 1"));
  const placement::TriangleMesh mesh = LoadMesh(path, 1.0);
  ASSERT_EQ(mesh.triangles.size(), 1u);
  ASSERT_EQ(mesh.vertices.size(), 3u);
  const Eigen::Vector3i& t = mesh.triangles[0];
  EXPECT_EQ(mesh.vertices[t[0]], Eigen::Vector3d(10, 21, 30));
  EXPECT_EQ(mesh.vertices[t[1]], Eigen::Vector3d(10, 22, 30));
  EXPECT_EQ(mesh.vertices[t[2]], Eigen::Vector3d(9, 21, 30));
}

TEST_F(MeshTest, MirroringNodeTransformKeepsTrianglesCounterClockwise) {
  const std::string path = Write("tri.dae", ColladaTriangle("-1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1"));
  const placement::TriangleMesh mesh = LoadMesh(path, 1.0);
  ASSERT_EQ(mesh.triangles.size(), 1u);
  const Eigen::Vector3i& t = mesh.triangles[0];
  const Eigen::Vector3d normal =
      (mesh.vertices[t[1]] - mesh.vertices[t[0]]).cross(mesh.vertices[t[2]] - mesh.vertices[t[0]]);
  // Unmirrored the triangle faces +z; a mirror in x keeps its outside at +z.
  EXPECT_GT(normal.z(), 0.0);
}

TEST_F(MeshTest, ColladaUnitIsAlreadyAppliedByAssimp) {
  // assimp scales a COLLADA file by its <unit meter=...> itself: such a file is already in
  // metres, and length_scale must then be 1.
  const std::string path =
      Write("tri_mm.dae", ColladaTriangle("1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1", "0.001"));
  const placement::TriangleMesh mesh = LoadMesh(path, 1.0);
  ASSERT_EQ(mesh.vertices.size(), 3u);
  for (const Eigen::Vector3d& v : mesh.vertices) EXPECT_LE(v.norm(), 0.003);
}

TEST_F(MeshTest, ColladaUpAxisIsHonouredAsInRos) {
  // The triangle (1,0,0) (2,0,0) (1,1,0): in a Y_UP file its +y is up, so (1,1,0) becomes
  // (1,0,1); in an X_UP file +x is up, so (2,0,0) becomes (0,0,2).
  const std::string identity = "1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1";
  const placement::TriangleMesh y_up =
      LoadMesh(Write("y.dae", ColladaTriangle(identity, "1", "Y_UP")), 1.0);
  const placement::TriangleMesh x_up =
      LoadMesh(Write("x.dae", ColladaTriangle(identity, "1", "X_UP")), 1.0);
  const placement::TriangleMesh z_up =
      LoadMesh(Write("z.dae", ColladaTriangle(identity, "1", "Z_UP")), 1.0);
  auto has = [](const placement::TriangleMesh& m, const Eigen::Vector3d& p) {
    for (const auto& v : m.vertices) {
      if ((v - p).norm() < 1e-6) return true;
    }
    return false;
  };
  EXPECT_TRUE(has(y_up, {1, 0, 1}));
  EXPECT_TRUE(has(x_up, {0, 0, 2}));
  EXPECT_TRUE(has(z_up, {1, 1, 0}));
}

TEST_F(MeshTest, MissingFile) {
  const std::string path = (dir_ / "missing.stl").string();
  EXPECT_TRUE(Contains(LoadError(path), {path, "no such file"}));
}

TEST_F(MeshTest, Directory) {
  const std::string path = (dir_ / "folder.obj").string();
  fs::create_directories(path);
  EXPECT_TRUE(Contains(LoadError(path), {path, "directory"}));
}

TEST_F(MeshTest, BinaryGarbageNamedObj) {
  std::mt19937 random(54321);
  std::string bytes(4096, '\0');
  // No 'l' bytes: a statement starting with one is the line-element check's (a test of its own).
  for (char& byte : bytes) byte = static_cast<char>(random() & 0xff);
  for (char& byte : bytes) byte = byte == 'l' ? 'k' : byte;
  const std::string path = Write("garbage.obj", bytes);
  EXPECT_TRUE(Contains(LoadError(path), {path, "expected a mesh file"}));
}

TEST_F(MeshTest, TextFileNamedStl) {
  const std::string path = Write("notes.stl", std::string(200, 'x') + "\nnot a mesh at all\n");
  EXPECT_TRUE(Contains(LoadError(path), {path, "expected a mesh file", "STL"}));
}

TEST_F(MeshTest, ObjWithOnlyLines) {
  const std::string path = Write("seam.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nl 1 2 3\n");
  EXPECT_TRUE(Contains(LoadError(path), {path, "expected triangles", "line or point"}));
}

// The OBJ check of the path reader guards meshes too: assimp's OBJ reader is the same
// (tests/io/path_file_test.cc has the cases).
TEST_F(MeshTest, ObjLineOfOneVertexIsRejectedBeforeAssimpReadsIt) {
  const std::string path =
      Write("part.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nl 1\nl 1\nl 1 2 3\n");
  EXPECT_TRUE(Contains(LoadError(path), {path + ": line 5: 'l 1': expected a line element"}));
}

TEST_F(MeshTest, UnknownExtension) {
  const std::string path = Write("part.xyz123", CubeObj("1"));
  EXPECT_TRUE(Contains(LoadError(path), {path, "'.xyz123'", ".obj", ".stl"}));
}

TEST_F(MeshTest, BadLengthScale) {
  const std::string path = Write("cube.obj", CubeObj("1"));
  EXPECT_THROW(LoadMesh(path, 0.0), std::logic_error);
  EXPECT_THROW(LoadMesh(path, -0.001), std::logic_error);
}

}  // namespace
}  // namespace workcell::io

namespace workcell::io {
namespace {

// A mesh file one byte over kMaxMeshFileBytes (a sparse file: a valid binary STL header, then
// zeros) is refused by its size, before assimp reads it; one of the limit's size is read.
TEST_F(MeshTest, FileBeyondTheSizeLimitIsRefusedBeforeItIsRead) {
  const std::string path = Write("huge.stl", BinaryStl("binary tetrahedron"));
  fs::resize_file(path, kMaxMeshFileBytes + 1);
  try {
    LoadMesh(path, 1.0);
    ADD_FAILURE() << "no error for a file of " << kMaxMeshFileBytes + 1 << " bytes";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path + ": the mesh file is " + std::to_string(kMaxMeshFileBytes + 1) +
                        " bytes: expected at most " + std::to_string(kMaxMeshFileBytes)),
              std::string::npos)
        << what;
  }
}

}  // namespace
}  // namespace workcell::io
