#include "workcell/io/hpa_outputs.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "test_models.h"
#include "workcell/io/model_file.h"

namespace workcell::io {
namespace {

namespace fs = std::filesystem;

TEST(HpaOutputsTest, OneSetOfJsonSvgAndACsvPerThreshold) {
  EXPECT_EQ(ThresholdLabel(0.5), "0.5");
  EXPECT_EQ(ThresholdLabel(0.65), "0.65");
  hpa::HpaOptions options;
  options.samples = 20000;
  options.thresholds = {0.5, 0.65};
  options.cell = 0.05;
  const hpa::HpaResult result =
      hpa::ComputeHpa(LoadRobotModel(test::SourcePath("models/puma560.yaml")), options);
  const fs::path out =
      fs::temp_directory_path() / ("hpa_outputs_test_" + std::to_string(::getpid()));
  fs::remove_all(out);
  {
    OutputSet set(out.string());
    WriteHpaOutputs(result, &set);
    EXPECT_FALSE(fs::exists(out / "hpa.json"));  // staged, not in place
    set.Commit();
  }
  for (const char* name : {"hpa.json", "hpa.svg", "boundary_h0.5.csv", "boundary_h0.65.csv"}) {
    EXPECT_TRUE(fs::is_regular_file(out / name)) << name;
    EXPECT_GT(fs::file_size(out / name), 100u) << name;
  }
  fs::remove_all(out);
}

}  // namespace
}  // namespace workcell::io
