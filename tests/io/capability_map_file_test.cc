// The capability map file: bytes read back into the same map, its header compared with what a
// scene expects, and every kind of broken file named.
#include "capability_map_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "performance_map.h"
#include "test_models.h"
#include "workcell/common/input_error.h"
#include "workcell/hpa/hpa.h"
#include "workcell/io/hpa_json.h"
#include "workcell/io/hpa_outputs.h"
#include "workcell/io/model_file.h"
#include "workcell/io/output_files.h"

namespace workcell::io {
namespace {

// The HPA and a small map (0.2 M samples, 8 x 8 bins) of a shipped model.
hpa::HpaResult SmallMapResult(const std::string& model_file) {
  const robot::RobotModel model = LoadRobotModel(test::SourcePath("models/" + model_file));
  hpa::HpaOptions options;
  options.samples = 200'000;
  options.cell = 0.04;
  options.map_bins = 8;
  options.map_cell = 0.05;
  return hpa::ComputeHpa(model, options);
}

// The MH12's, computed once.
const hpa::HpaResult& Mh12Result() {
  static const hpa::HpaResult result = SmallMapResult("motoman_mh12.yaml");
  return result;
}

void ExpectError(const std::string& bytes, const std::string& what) {
  try {
    static_cast<void>(ParseCapabilityMap(bytes, "dir/hpa_cmap.bin"));
    ADD_FAILURE() << "expected InputError containing: " << what;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("dir/hpa_cmap.bin: "), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
  }
}

TEST(CapabilityMapFileTest, BytesReadBackIntoTheSameMapAndHeader) {
  const hpa::HpaResult& result = Mh12Result();
  const CapabilityMapHeader header = HeaderOf(result);
  const std::string bytes = CapabilityMapBytes(header, *result.capability);
  EXPECT_EQ(bytes.substr(0, 8), "WCCMAP01");
  const CapabilityMapFile back = ParseCapabilityMap(bytes, "m");
  EXPECT_TRUE(HeaderDifferences(back.header, header).empty());
  EXPECT_EQ(back.header.robot, result.robot);
  EXPECT_EQ(back.header.samples, 200'000);
  EXPECT_EQ(back.header.bins_per_side, 8);
  const hpa::CapabilityMap& a = *result.capability;
  const hpa::CapabilityMap& b = back.map;
  ASSERT_EQ(a.num_cells(), b.num_cells());
  EXPECT_EQ(a.cell(), b.cell());
  EXPECT_EQ(a.z0(), b.z0());
  for (std::size_t c = 0; c < a.num_cells(); ++c) {
    for (int k = 0; k < a.bins().size(); ++k) ASSERT_EQ(a.values(c)[k], b.values(c)[k]);
  }
  EXPECT_EQ(CapabilityMapBytes(back.header, back.map), bytes);
}

TEST(CapabilityMapFileTest, AHeaderOfAnotherRobotToolOrSamplingIsNamed) {
  const CapabilityMapHeader header = HeaderOf(Mh12Result());
  CapabilityMapHeader other = header;
  other.chain_hash = "fnv1a64:0000000000000000";
  other.robot = "KUKA";
  other.X_FT.translation().z() += 0.1;
  other.limits[4].y() -= 0.2;
  other.samples += 1;
  other.bins_per_side = 16;
  const std::vector<std::string> d = HeaderDifferences(header, other);
  ASSERT_EQ(d.size(), 5u);
  EXPECT_NE(d[0].find("chain"), std::string::npos) << d[0];
  EXPECT_NE(d[1].find("TCP (X_FT) translation"), std::string::npos) << d[1];
  EXPECT_NE(d[2].find("joint 5 limits"), std::string::npos) << d[2];
  EXPECT_NE(d[3].find("direction bins"), std::string::npos) << d[3];
  EXPECT_NE(d[4].find("samples"), std::string::npos) << d[4];
  // The name alone is not compared: a DH table and a URDF of one robot share maps.
  CapabilityMapHeader renamed = header;
  renamed.robot = "another name";
  EXPECT_TRUE(HeaderDifferences(header, renamed).empty());
}

TEST(CapabilityMapFileTest, BrokenFilesAreNamed) {
  const hpa::HpaResult& result = Mh12Result();
  const std::string bytes = CapabilityMapBytes(HeaderOf(result), *result.capability);
  ExpectError("", "not a workcell capability map");
  ExpectError("WCCMAP02" + bytes.substr(8), "not a workcell capability map");
  ExpectError(bytes.substr(0, 20), "truncated");
  ExpectError(bytes.substr(0, bytes.size() - 1), "truncated or padded");
  ExpectError(bytes + "x", "truncated or padded");
  std::string flipped = bytes;
  flipped[bytes.size() / 2] ^= 0x01;  // one value's bit: the checksum catches it
  ExpectError(flipped, "checksum");
  std::string long_name = bytes;
  long_name.replace(8, 4, std::string("\xff\xff\xff\x7f", 4));  // robot name length
  ExpectError(long_name, "robot: expected at most 4096 bytes");
  // A header asking for a lattice far larger than the file (100,000 rows), its checksum
  // rewritten: refused before anything is allocated.
  const CapabilityMapHeader& h = HeaderOf(result);
  const std::size_t rows_at = 8 + 4 + h.robot.size() + 4 + h.chain_hash.size() + 12 * 8 + 4 +
                              16 * h.limits.size() + 4 + h.index.size() + 8;
  std::string huge = bytes;
  for (int k = 0; k < 4; ++k) huge[rows_at + k] = static_cast<char>((100000u >> (8 * k)) & 0xff);
  const std::uint64_t sum = Fnv1a64(std::string_view(huge).substr(0, huge.size() - 8));
  for (int k = 0; k < 8; ++k)
    huge[huge.size() - 8 + k] = static_cast<char>((sum >> (8 * k)) & 0xff);
  ExpectError(huge, "out of proportion to the file's");
}

TEST(CapabilityMapFileTest, HpaJsonNamesItsMapAndReadsItBackRefusingAnother) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("workcell_cmap_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  {
    OutputSet set(dir.string());
    WriteHpaOutputs(Mh12Result(), &set);
    set.Commit();
  }
  ASSERT_TRUE(std::filesystem::exists(dir / "hpa_cmap.bin"));
  const hpa::HpaResult back = ReadHpaJson((dir / "hpa.json").string());
  ASSERT_TRUE(back.capability.has_value());
  EXPECT_EQ(back.options.map_bins, 8);
  EXPECT_EQ(back.capability->values(0)[0], Mh12Result().capability->values(0)[0]);

  // Another robot's map in its place: refused, naming the file and the chain.
  const hpa::HpaResult other = SmallMapResult("kuka_kr16_2.yaml");
  {
    std::ofstream out(dir / "hpa_cmap.bin", std::ios::binary | std::ios::trunc);
    out << CapabilityMapBytes(HeaderOf(other), *other.capability);
  }
  try {
    static_cast<void>(ReadHpaJson((dir / "hpa.json").string()));
    ADD_FAILURE() << "expected the KUKA's map to be refused";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("hpa_cmap.bin"), std::string::npos) << what;
    EXPECT_NE(what.find("another robot, tool or sampling"), std::string::npos) << what;
    EXPECT_NE(what.find("chain"), std::string::npos) << what;
  }
  // A truncated map: refused as truncated.
  std::filesystem::resize_file(dir / "hpa_cmap.bin", 1000);
  try {
    static_cast<void>(ReadHpaJson((dir / "hpa.json").string()));
    ADD_FAILURE() << "expected the truncated map to be refused";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("truncated"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace workcell::io

namespace workcell::io {
namespace {

// A map whose own header and checksum are consistent but whose lattice is not the one the
// robot's reach gives (its half rows changed, as an edited file would have them), and an
// hpa.json whose bin count is not its bins a side squared: both refused, naming what differs.
TEST(CapabilityMapFileTest, HalfRowsAndBinCountsAreCheckedAgainstTheHpaJson) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("workcell_cmap_rows_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  {
    OutputSet set(dir.string());
    WriteHpaOutputs(Mh12Result(), &set);
    set.Commit();
  }
  const hpa::CapabilityMap& map = *Mh12Result().capability;
  CapabilityMapHeader header = HeaderOf(Mh12Result());
  header.half_rows = map.half_rows() + 2;
  const hpa::CapabilityMap wider =
      hpa::CapabilityMap::WithHalfRows(map.cell(), header.half_rows, map.bins().per_side());
  {
    std::ofstream out(dir / "hpa_cmap.bin", std::ios::binary | std::ios::trunc);
    out << CapabilityMapBytes(header, wider);
  }
  try {
    static_cast<void>(ReadHpaJson((dir / "hpa.json").string()));
    ADD_FAILURE() << "expected a map of " << header.half_rows << " half rows to be refused";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("has " + std::to_string(header.half_rows) + " half rows"),
              std::string::npos)
        << what;
  }
  // The right map back, and the bin count in hpa.json changed.
  {
    std::ofstream out(dir / "hpa_cmap.bin", std::ios::binary | std::ios::trunc);
    out << CapabilityMapBytes(HeaderOf(Mh12Result()), map);
  }
  EXPECT_NO_THROW(static_cast<void>(ReadHpaJson((dir / "hpa.json").string())));
  std::ifstream in(dir / "hpa.json");
  std::string json((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string bins = "\"bins\": " + std::to_string(map.bins().size());
  ASSERT_NE(json.find(bins), std::string::npos) << json.substr(0, 2000);
  json.replace(json.find(bins), bins.size(), "\"bins\": 65");
  std::ofstream(dir / "hpa.json", std::ios::trunc) << json;
  try {
    static_cast<void>(ReadHpaJson((dir / "hpa.json").string()));
    ADD_FAILURE() << "expected a bin count of 65 to be refused";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("expected 64 (8 bins a side, squared), found 65"),
              std::string::npos)
        << e.what();
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace workcell::io
