// cell.glb in a real browser: `workcell place` on the welding cell, then headless Chromium loads
// tests/apps/browser/view.html, where three.js's GLTFLoader (fetched from the npm registry by
// scripts/fetch-three.sh, not committed) draws the file as any glTF viewer would, each body
// flat-coloured by its node's name. The screenshot must show the table seen from the side as a
// thin level bar (the image's up is the cell's up), the robot above it and the HPA region.
// A second glb, the same file with its root node's Z-up to Y-up matrix removed, must fail the
// first of these: the check can tell a cell lying on its side. Skipped, with the reason, where
// Chromium is absent (scripts/install-deps.sh --browser installs it) or three.js cannot be fetched.
#include <gtest/gtest.h>
#include <zlib.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "apps/run_workcell.h"

namespace workcell::test {
namespace {

namespace fs = std::filesystem;

// The page's viewport: bodies in the left half, the region in the right.
constexpr int kWidth = 1200, kHeight = 600;

std::string ChromiumPath() {
  if (const char* env = std::getenv("WORKCELL_CHROMIUM"); env != nullptr && *env != '\0')
    return env;
  for (const char* path : {"/usr/bin/chromium", "/usr/bin/chromium-browser"}) {
    if (fs::exists(path)) return path;
  }
  return "";
}

struct Image {
  int width = 0, height = 0;
  std::vector<std::array<std::uint8_t, 3>> rgb;  // row-major, top row first
  const std::array<std::uint8_t, 3>& at(int x, int y) const { return rgb[y * width + x]; }
};

std::uint32_t BigEndian32(const std::string& b, std::size_t at) {
  return (std::uint32_t{static_cast<std::uint8_t>(b[at])} << 24) |
         (std::uint32_t{static_cast<std::uint8_t>(b[at + 1])} << 16) |
         (std::uint32_t{static_cast<std::uint8_t>(b[at + 2])} << 8) |
         std::uint32_t{static_cast<std::uint8_t>(b[at + 3])};
}

// A PNG of 8-bit RGB or RGBA, not interlaced (what Chromium writes): its pixels, or "" and a
// message in *error.
bool DecodePng(const std::string& bytes, Image* image, std::string* error) {
  if (bytes.size() < 8 || bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") != 0) {
    *error = "not a PNG";
    return false;
  }
  int channels = 0;
  std::string idat;
  for (std::size_t at = 8; at + 12 <= bytes.size();) {
    const std::uint32_t length = BigEndian32(bytes, at);
    const std::string type = bytes.substr(at + 4, 4);
    if (at + 12 + length > bytes.size()) break;
    const std::string data = bytes.substr(at + 8, length);
    if (type == "IHDR" && length >= 13) {
      image->width = static_cast<int>(BigEndian32(data, 0));
      image->height = static_cast<int>(BigEndian32(data, 4));
      const int depth = static_cast<std::uint8_t>(data[8]),
                colour = static_cast<std::uint8_t>(data[9]);
      if (depth != 8 || (colour != 2 && colour != 6) || data[12] != 0) {
        *error = "PNG of depth " + std::to_string(depth) + ", colour type " +
                 std::to_string(colour) + ": only 8-bit RGB or RGBA, not interlaced, is read";
        return false;
      }
      channels = colour == 6 ? 4 : 3;
    } else if (type == "IDAT") {
      idat += data;
    }
    at += 12 + length;
  }
  if (channels == 0 || image->width <= 0 || image->height <= 0) {
    *error = "PNG without a header";
    return false;
  }
  const std::size_t stride = static_cast<std::size_t>(image->width) * channels;
  std::vector<std::uint8_t> raw(image->height * (stride + 1));
  uLongf raw_size = raw.size();
  if (uncompress(raw.data(), &raw_size, reinterpret_cast<const Bytef*>(idat.data()), idat.size()) !=
          Z_OK ||
      raw_size != raw.size()) {
    *error = "PNG data does not inflate to its size";
    return false;
  }
  // Undo the row filters (PNG spec 9.2), each byte against its left, upper and upper-left.
  std::vector<std::uint8_t> pixels(image->height * stride), previous(stride, 0);
  for (int y = 0; y < image->height; ++y) {
    const std::uint8_t filter = raw[y * (stride + 1)];
    const std::uint8_t* in = &raw[y * (stride + 1) + 1];
    std::uint8_t* out = &pixels[y * stride];
    for (std::size_t i = 0; i < stride; ++i) {
      const int a = i >= static_cast<std::size_t>(channels) ? out[i - channels] : 0;
      const int b = previous[i];
      const int c = i >= static_cast<std::size_t>(channels) ? previous[i - channels] : 0;
      int predictor = 0;
      switch (filter) {
        case 0:
          predictor = 0;
          break;
        case 1:
          predictor = a;
          break;
        case 2:
          predictor = b;
          break;
        case 3:
          predictor = (a + b) / 2;
          break;
        case 4: {
          const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
          predictor = pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
          break;
        }
        default:
          *error = "PNG row filter " + std::to_string(filter);
          return false;
      }
      out[i] = static_cast<std::uint8_t>(in[i] + predictor);
    }
    std::copy(out, out + stride, previous.begin());
  }
  image->rgb.resize(static_cast<std::size_t>(image->width) * image->height);
  for (std::size_t k = 0; k < image->rgb.size(); ++k) {
    for (int c = 0; c < 3; ++c) image->rgb[k][c] = pixels[k * channels + c];
  }
  return true;
}

// The pixels of one flat colour within columns [x_begin, x_end): how many, their bounding box,
// and each column's top-most one (-1 where it has none).
struct Blob {
  int count = 0;
  int x0 = 1 << 30, y0 = 1 << 30, x1 = -1, y1 = -1;
  std::vector<int> top;
};

template <typename Is>
Blob Find(const Image& image, int x_begin, int x_end, Is is) {
  Blob blob;
  blob.top.assign(image.width, -1);
  for (int y = 0; y < image.height; ++y) {
    for (int x = x_begin; x < x_end; ++x) {
      if (!is(image.at(x, y))) continue;
      ++blob.count;
      blob.x0 = std::min(blob.x0, x);
      blob.x1 = std::max(blob.x1, x);
      blob.y0 = std::min(blob.y0, y);
      blob.y1 = std::max(blob.y1, y);
      if (blob.top[x] < 0) blob.top[x] = y;
    }
  }
  return blob;
}

// What the screenshot shows, each with the figures that decided it.
struct Verdict {
  bool table_level = false;  // a thin bar, its top one row across
  bool robot_above_table = false;
  bool region_visible = false;
  std::string detail;
};

Verdict Judge(const Image& image) {
  const auto red = [](const auto& p) { return p[0] > 200 && p[1] < 60 && p[2] < 60; };
  const auto blue = [](const auto& p) { return p[2] > 200 && p[0] < 60 && p[1] < 60; };
  const auto green = [](const auto& p) { return p[1] > 200 && p[0] < 60 && p[2] < 60; };
  const int half = image.width / 2;
  const Blob table = Find(image, 0, half, red);
  const Blob robot = Find(image, 0, half, blue);
  const Blob region = Find(image, half, image.width, green);
  Verdict v;
  std::ostringstream detail;
  detail << "table " << table.count << " px, box x " << table.x0 << ".." << table.x1 << " y "
         << table.y0 << ".." << table.y1 << "; robot " << robot.count << " px, top row " << robot.y0
         << "; region " << region.count << " px of " << half * image.height;
  if (table.count >= 200) {
    const int w = table.x1 - table.x0 + 1, h = table.y1 - table.y0 + 1;
    std::vector<int> tops;
    for (int x = table.x0; x <= table.x1; ++x) {
      if (table.top[x] >= 0) tops.push_back(table.top[x]);
    }
    std::vector<int> sorted = tops;
    std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
    const int median = sorted[sorted.size() / 2];
    const auto level =
        std::count_if(tops.begin(), tops.end(), [&](int y) { return std::abs(y - median) <= 2; });
    // The table is 1.2 m by 5 cm seen from the side; from above (a cell on its side) 1.2 by 0.8.
    v.table_level = w >= 8 * h && level >= 0.9 * tops.size();
    detail << "; table " << w << " x " << h << " px, " << level << " of " << tops.size()
           << " columns' top within 2 px of row " << median;
  }
  v.robot_above_table = robot.count >= 200 && table.count >= 200 && robot.y0 < table.y0 - 5;
  v.region_visible = region.count >= 0.02 * half * image.height;
  v.detail = detail.str();
  return v;
}

// Writes `glb` to `out` with the root node's transform (its "matrix", the turn of the cell's
// Z-up to glTF's Y-up) removed, the GLB container rebuilt around the edited JSON chunk.
bool WithoutRootTurn(const std::string& glb, const fs::path& out, std::string* error) {
  const auto le32 = [&](std::size_t at) {
    std::uint32_t v = 0;
    for (int k = 3; k >= 0; --k) v = (v << 8) | static_cast<std::uint8_t>(glb[at + k]);
    return v;
  };
  if (glb.size() < 20 || glb.compare(0, 4, "glTF") != 0 || glb.compare(16, 4, "JSON") != 0) {
    *error = "not a GLB";
    return false;
  }
  const std::uint32_t length = le32(12);
  nlohmann::json gltf = nlohmann::json::parse(glb.substr(20, length), nullptr, false);
  if (gltf.is_discarded()) {
    *error = "the GLB's JSON chunk does not parse";
    return false;
  }
  const int root = gltf["scenes"][0]["nodes"][0].get<int>();
  if (!gltf["nodes"][root].contains("matrix")) {
    *error = "the root node has no matrix to remove";
    return false;
  }
  gltf["nodes"][root].erase("matrix");
  std::string json = gltf.dump();
  json.resize((json.size() + 3) / 4 * 4, ' ');
  const std::string rest = glb.substr(20 + length);
  std::string bytes = "glTF";
  const auto put = [&](std::uint32_t v) {
    for (int k = 0; k < 4; ++k) bytes.push_back(static_cast<char>((v >> (8 * k)) & 0xff));
  };
  put(2);
  put(static_cast<std::uint32_t>(20 + json.size() + rest.size()));
  put(static_cast<std::uint32_t>(json.size()));
  bytes += "JSON" + json + rest;
  std::ofstream(out, std::ios::binary) << bytes;
  return true;
}

class BrowserGlbTest : public ::testing::Test {
 protected:
  void SetUp() override {
    chromium_ = ChromiumPath();
    if (chromium_.empty()) {
      GTEST_SKIP() << "Chromium not found (/usr/bin/chromium, or WORKCELL_CHROMIUM): "
                      "scripts/install-deps.sh --browser installs Debian's chromium";
    }
    dir_ = ScratchDir("browser_glb");
    // three.js in a cache beside the scratch folders, fetched once.
    const fs::path cache = fs::temp_directory_path() / "workcell_three";
    const std::string fetch = std::string("'") + WORKCELL_SOURCE_DIR +
                              "/scripts/fetch-three.sh' '" + cache.string() + "' > '" +
                              (dir_ / "fetch.log").string() + "' 2>&1";
    if (std::system(fetch.c_str()) != 0) {
      GTEST_SKIP() << "three.js could not be fetched from the npm registry: "
                   << Slurp(dir_ / "fetch.log");
    }
    fs::create_directory_symlink(cache / "node_modules", dir_ / "node_modules");
    fs::copy_file(fs::path(WORKCELL_SOURCE_DIR) / "tests/apps/browser/view.html",
                  dir_ / "view.html");
  }

  // Screenshots view.html (with `hash`, "" or "#end") with `glb` as its cell.glb; false and a
  // message on failure.
  bool Render(const fs::path& glb, Image* image, std::string* error,
              const std::string& hash = "") const {
    fs::copy_file(glb, dir_ / "cell.glb", fs::copy_options::overwrite_existing);
    const fs::path shot = dir_ / "shot.png";
    fs::remove(shot);
    const std::string flags =
        " --headless=new --no-sandbox --use-angle=swiftshader --enable-unsafe-swiftshader"
        " --allow-file-access-from-files --hide-scrollbars --no-first-run"
        " --user-data-dir='" +
        (dir_ / "profile").string() + "' --window-size=" + std::to_string(kWidth) + "," +
        std::to_string(kHeight) + " --virtual-time-budget=20000 ";
    const std::string page = "'file://" + (dir_ / "view.html").string() + hash + "'";
    const std::string command = "timeout 120 '" + chromium_ + "'" + flags + "--screenshot='" +
                                shot.string() + "' " + page + " > '" +
                                (dir_ / "chromium.log").string() + "' 2>&1";
    if (std::system(command.c_str()) != 0 || !fs::exists(shot)) {
      *error = "chromium wrote no screenshot: " + Slurp(dir_ / "chromium.log");
      return false;
    }
    if (!DecodePng(Slurp(shot), image, error)) return false;
    if (image->width != kWidth || image->height != kHeight) {
      *error = "screenshot of " + std::to_string(image->width) + " x " +
               std::to_string(image->height) + " px";
      return false;
    }
    return true;
  }

  // The page's title after it ran: "rendered", or the loader's error.
  std::string PageTitle(const std::string& hash = "") const {
    const std::string command = "timeout 120 '" + chromium_ +
                                "' --headless=new --no-sandbox --use-angle=swiftshader "
                                "--enable-unsafe-swiftshader --allow-file-access-from-files "
                                "--user-data-dir='" +
                                (dir_ / "profile").string() +
                                "' --virtual-time-budget=20000 --dump-dom 'file://" +
                                (dir_ / "view.html").string() + hash + "' 2>/dev/null";
    std::string dom;
    if (FILE* pipe = popen(command.c_str(), "r")) {
      char buffer[4096];
      for (std::size_t n; (n = fread(buffer, 1, sizeof buffer, pipe)) > 0;) dom.append(buffer, n);
      pclose(pipe);
    }
    const std::size_t a = dom.find("<title>"), b = dom.find("</title>");
    return a == std::string::npos || b == std::string::npos ? "(no title)"
                                                            : dom.substr(a + 7, b - a - 7);
  }

  std::string chromium_;
  fs::path dir_;
};

TEST_F(BrowserGlbTest, ThreeJsShowsTheCellUprightWithTheRobotAndTheRegion) {
  const RunResult placed = RunWorkcell("place scenes/weld_bracket/scene.yaml --quiet --out '" +
                                       (dir_ / "place").string() + "'");
  ASSERT_EQ(placed.exit_code, 0) << placed.err;
  const fs::path glb = dir_ / "place" / "cell.glb";
  Image image;
  std::string error;
  ASSERT_TRUE(Render(glb, &image, &error)) << error;
  const Verdict v = Judge(image);
  std::printf("upright cell.glb: %s\n", v.detail.c_str());
  EXPECT_TRUE(v.table_level) << v.detail << "; page: " << PageTitle();
  EXPECT_TRUE(v.robot_above_table) << v.detail;
  EXPECT_TRUE(v.region_visible) << v.detail;

  // The control: the same file with its root's turn to Y-up undone lies on its side.
  const fs::path side = dir_ / "lying.glb";
  std::string lying_error;
  ASSERT_TRUE(WithoutRootTurn(Slurp(glb), side, &lying_error)) << lying_error;
  Image lying_image;
  ASSERT_TRUE(Render(side, &lying_image, &error)) << error;
  const Verdict control = Judge(lying_image);
  std::printf("cell.glb without its Y-up turn: %s\n", control.detail.c_str());
  EXPECT_FALSE(control.table_level) << "a Z-up glb passed as upright: " << control.detail;
}

// The pixel column and row of a point of the cell's x-z plane (the camera looks along its +y):
// from the table's box in the screenshot, whose x extent [x_lo, x_hi] and top z are known.
struct TableScale {
  double px_per_m = 0.0, x0 = 0.0, row_top = 0.0, x_lo = 0.0, z_top = 0.0;
  std::array<double, 2> Pixel(double x, double z) const {
    return {x0 + (x - x_lo) * px_per_m, row_top - (z - z_top) * px_per_m};
  }
};

// cell.glb plays the job: at the animation's start the torch's tip is at the first executed
// point of the first path, at its end at the last point of the last path (each within the
// torch's box in the screenshot, a few pixels of slack), and the torch has moved between them.
TEST_F(BrowserGlbTest, TheAnimationTakesTheTorchFromTheFirstPathPointToTheLast) {
  const RunResult placed = RunWorkcell("place scenes/weld_bracket/scene.yaml --quiet --out '" +
                                       (dir_ / "place").string() + "'");
  ASSERT_EQ(placed.exit_code, 0) << placed.err;
  const RunResult checked =
      RunWorkcell("check '" + (dir_ / "place" / "scene.placed.yaml").string() +
                  "' --quiet --out '" + (dir_ / "check").string() + "'");
  ASSERT_EQ(checked.exit_code, 0) << checked.err;
  const nlohmann::json check = nlohmann::json::parse(Slurp(dir_ / "check" / "check.json"));
  const nlohmann::json& paths = check["paths"];
  const std::vector<double> first =
      paths.front()["points"].front()["p_W"].get<std::vector<double>>();
  const std::vector<double> last = paths.back()["points"].back()["p_W"].get<std::vector<double>>();
  const fs::path glb = dir_ / "place" / "cell.glb";
  // The table of scenes/weld_bracket: 1.2 m along x centred at x = 1.0, its top at z = 0.325.
  constexpr double kTableXLo = 0.4, kTableLength = 1.2, kTableTop = 0.325;
  const auto red = [](const auto& p) { return p[0] > 200 && p[1] < 60 && p[2] < 60; };
  const auto magenta = [](const auto& p) { return p[0] > 200 && p[1] < 60 && p[2] > 200; };
  std::array<Blob, 2> torch;
  std::array<TableScale, 2> scale;
  for (int k = 0; k < 2; ++k) {
    const std::string hash = k == 0 ? "" : "#end";
    Image image;
    std::string error;
    ASSERT_TRUE(Render(glb, &image, &error, hash)) << error;
    const Blob table = Find(image, 0, image.width / 2, red);
    torch[k] = Find(image, 0, image.width / 2, magenta);
    ASSERT_GE(table.count, 200) << "page: " << PageTitle(hash);
    ASSERT_GE(torch[k].count, 20) << "page: " << PageTitle(hash);
    scale[k].px_per_m = (table.x1 - table.x0 + 1) / kTableLength;
    scale[k].x0 = table.x0;
    scale[k].row_top = table.y0;
    scale[k].x_lo = kTableXLo;
    scale[k].z_top = kTableTop;
  }
  EXPECT_NE(PageTitle("#end").find("rendered at "), std::string::npos) << PageTitle("#end");
  constexpr double kSlack = 4.0;  // px: the blob's edge pixels and the table's
  for (int k = 0; k < 2; ++k) {
    const std::vector<double>& p = k == 0 ? first : last;
    const std::array<double, 2> at = scale[k].Pixel(p[0], p[2]);
    std::printf("%s: the path point at pixel (%.1f, %.1f), the torch's box x %d..%d y %d..%d\n",
                k == 0 ? "start" : "end", at[0], at[1], torch[k].x0, torch[k].x1, torch[k].y0,
                torch[k].y1);
    EXPECT_GE(at[0], torch[k].x0 - kSlack) << k;
    EXPECT_LE(at[0], torch[k].x1 + kSlack) << k;
    EXPECT_GE(at[1], torch[k].y0 - kSlack) << k;
    EXPECT_LE(at[1], torch[k].y1 + kSlack) << k;
  }
  const int moved = std::abs(torch[1].x0 - torch[0].x0) + std::abs(torch[1].x1 - torch[0].x1) +
                    std::abs(torch[1].y0 - torch[0].y0) + std::abs(torch[1].y1 - torch[0].y1);
  EXPECT_GT(moved, 4) << "the torch did not move";
}

}  // namespace
}  // namespace workcell::test
