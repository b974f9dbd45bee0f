// The declared settings of hpa: and placement: (io/scene_settings.h): the scene reader takes
// each as declared, refuses what its bounds refuse with the declared words, and docs/scene.md's
// tables are the declarations' (WORKCELL_UPDATE_DOCS=1 rewrites them from the declarations).
#include "workcell/io/scene_settings.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include "workcell/common/input_error.h"
#include "workcell/io/scene_file.h"
#include "workcell/placement/objective.h"

namespace workcell::io {
namespace {

namespace fs = std::filesystem;

const char* const kBegin =
    "<!-- settings: generated from io/include/workcell/io/scene_settings.h -->\n";
const char* const kEnd = "<!-- settings: end -->\n";

std::string Slurp(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A value each setting takes that is not its default, and one its bounds refuse: the scene text
// of both, and the value read back (SI).
struct Probe {
  std::string good, bad;
  double good_si = 0.0;
};
Probe ProbeOf(const Setting& s) {
  switch (s.kind) {
    case SettingKind::kWord: {
      // The last word of the list (not the default of any declared setting).
      const std::string words(s.words);
      return {words.substr(words.rfind(' ') + 1), "no_such_word", 0.0};
    }
    case SettingKind::kWhole:
      return {"7", std::to_string(static_cast<long long>(s.min) - 1), 7.0};
    case SettingKind::kLength:
      return {"0.037", s.above || s.min == 0 ? "-1" : "5000", 0.037};
    case SettingKind::kAngle:  // degrees, the scene's default unit
      return {"12", s.below ? "90" : "-1", 12 * kSettingDeg};
    case SettingKind::kNumber:
      return {"0.55", std::isfinite(s.max) ? "2" : ".nan", 0.55};
  }
  return {};
}

// Checks each field against the probe's good value.
struct ExpectProbed {
  template <typename T>
  void Visit(const Setting& s, T* field) {
    const Probe p = ProbeOf(s);
    if constexpr (std::is_enum_v<T>) {
      EXPECT_EQ(std::string(SettingWords<T>::Name(*field)), p.good) << s.Name();
    } else if constexpr (std::is_same_v<T, std::optional<double>>) {
      ASSERT_TRUE(field->has_value()) << s.Name();
      EXPECT_DOUBLE_EQ(**field, p.good_si) << s.Name();
    } else {
      EXPECT_DOUBLE_EQ(static_cast<double>(*field), p.good_si) << s.Name();
    }
  }
};

class SceneSettingsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("scene_settings_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    std::ofstream(dir_ / "seam.csv") << "0,0,0\n0.1,0,0\n";
  }
  void TearDown() override { fs::remove_all(dir_); }

  // A scene whose hpa:, placement: and process: sections (and its path's own) hold these
  // (flow mappings' bodies).
  std::string Write(const std::string& hpa, const std::string& placement,
                    const std::string& process = "", const std::string& path_process = "") const {
    const fs::path path = dir_ / "scene.yaml";
    std::ofstream(path) << "robot: {model: " << WORKCELL_SOURCE_DIR
                        << "/models/motoman_mh12.yaml}\n"
                        << "hpa: {" << hpa << "}\n"
                        << "process: {tool_axis: [0, 0, -1]" << (process.empty() ? "" : ", ")
                        << process << "}\n"
                        << "workpiece: {paths: [{file: seam.csv"
                        << (path_process.empty() ? "" : ", ") << path_process
                        << "}], pose: {xyz: [1, 0, 0.5]}}\n"
                        << "placement: {" << placement << "}\n";
    return path.string();
  }

  fs::path dir_;
};

// An unbounded length is refused beyond a kilometre, an unbounded number when not finite, the
// rest as their declaration words it.
void ExpectRefusedAsDeclared(const Setting& s, const InputError& e) {
  const bool bounded = std::isfinite(s.min) || std::isfinite(s.max);
  const std::string expected =
      s.kind == SettingKind::kNumber && !bounded ? "expected a finite number"
      : s.Expected() == "a length"               ? "expected a length within"
                                                 : "expected " + s.Expected() + ", found";
  EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
}

TEST_F(SceneSettingsTest, TheReaderTakesEveryDeclaredSettingAndRefusesWhatItsBoundsRefuse) {
  std::string hpa, placement;
  ForEachSetting([&](const Setting& s) {
    std::string& section = s.section == kHpaThreshold.section ? hpa : placement;
    section += (section.empty() ? "" : ", ") + std::string(s.key) + ": " + ProbeOf(s).good;
  });
  placement::Scene scene = LoadScene(Write(hpa, placement));
  ExpectProbed expect;
  VisitHpaSettings(&scene.hpa, &expect);
  VisitPlacementSettings(&scene.placement, &expect);
  EXPECT_TRUE(scene.placement.objective_given);
  // process:, and a path's own process keys.
  std::string process;
  ForEachProcessSetting([&](const Setting& s) {
    process += (process.empty() ? "" : ", ") + std::string(s.key) + ": " + ProbeOf(s).good;
  });
  for (const bool own : {false, true}) {
    const placement::Scene with = LoadScene(Write("", "", own ? "" : process, own ? process : ""));
    placement::ProcessSettings read = own ? with.path_process.at(0) : with.process;
    VisitProcessSettings(&read, &expect);
  }

  ForEachSetting([&](const Setting& s) {
    const Probe p = ProbeOf(s);
    const bool in_hpa = s.section == kHpaThreshold.section;
    const std::string entry = std::string(s.key) + ": " + p.bad;
    try {
      LoadScene(Write(in_hpa ? entry : "", in_hpa ? "" : entry));
      ADD_FAILURE() << s.Name() << ": " << p.bad << " was accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.key(), s.Name()) << e.what();
      ExpectRefusedAsDeclared(s, e);
    }
  });
  ForEachProcessSetting([&](const Setting& s) {
    const std::string entry = std::string(s.key) + ": " + ProbeOf(s).bad;
    try {
      LoadScene(Write("", "", "", entry));
      ADD_FAILURE() << s.Name() << ": " << entry << " was accepted in a path";
    } catch (const InputError& e) {
      EXPECT_EQ(e.key(), "workpiece.paths[0]." + std::string(s.key)) << e.what();
      ExpectRefusedAsDeclared(s, e);
    }
  });
}

TEST(SettingTest, BoundsAndWordsAreStatedAsDeclared) {
  EXPECT_EQ(kHpaSamples.Name(), "hpa.samples");
  EXPECT_EQ(kHpaSamples.Expected(), "a whole number >= 1");  // its cap is left to HpaOptions
  EXPECT_EQ(kHpaSeed.Expected(), "a whole number from 0 to 9000000000000000");
  EXPECT_EQ(kHpaCell.Expected(), "a length > 0");
  EXPECT_EQ(kPlacementClearance.Expected(), "a length >= 0");
  EXPECT_EQ(kPlacementMargin.Expected(), "a length");
  EXPECT_EQ(kHpaFit.Expected(), "tls or ols");
  EXPECT_FALSE(kHpaSamples.Accepts(0));
  EXPECT_FALSE(kHpaSamples.Accepts(2.5));
  EXPECT_TRUE(kHpaSamples.Accepts(1));
  EXPECT_FALSE(kHpaCell.Accepts(0));
  EXPECT_TRUE(kPlacementClearance.Accepts(0));
  EXPECT_FALSE(kPlacementMargin.Accepts(INFINITY));
  // Every setting's name once, and a doc line for each.
  std::vector<std::string> names;
  ForEachSetting([&](const Setting& s) {
    EXPECT_FALSE(s.doc.empty()) << s.Name();
    EXPECT_EQ(std::count(names.begin(), names.end(), s.Name()), 0) << s.Name();
    names.push_back(s.Name());
  });
  EXPECT_EQ(names.size(), 12u);
  // placement.objective's words name every objective of placement's table.
  for (const placement::ObjectiveDef& def : placement::Objectives()) {
    EXPECT_NE(std::string(kPlacementObjective.words).find(std::string(def.name)), std::string::npos)
        << def.name;
  }
}

TEST(SettingTest, DocsSceneMdHoldsTheDeclaredTables) {
  const fs::path doc = fs::path(WORKCELL_SOURCE_DIR) / "docs" / "scene.md";
  std::string text = Slurp(doc);
  const std::size_t begin = text.find(kBegin), end = text.find(kEnd);
  ASSERT_NE(begin, std::string::npos) << doc << " lacks " << kBegin;
  ASSERT_NE(end, std::string::npos) << doc << " lacks " << kEnd;
  const std::size_t from = begin + std::string(kBegin).size();
  const std::string tables = SceneSettingsMarkdown();
  if (std::getenv("WORKCELL_UPDATE_DOCS") != nullptr) {
    text.replace(from, end - from, tables);
    std::ofstream(doc) << text;
  }
  EXPECT_EQ(text.substr(from, text.find(kEnd) - from), tables)
      << "docs/scene.md's settings tables differ from the declarations: run this test with "
         "WORKCELL_UPDATE_DOCS=1 to write them";
}

}  // namespace
}  // namespace workcell::io
