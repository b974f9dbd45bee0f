// The cell library's jobs: a cell loaded with overrides, checked and placed as the commands do,
// and the options' checks.
#include <gtest/gtest.h>

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "apps/run_workcell.h"
#include "workcell/cell/cell.h"
#include "workcell/cell/check_job.h"
#include "workcell/cell/job_outputs.h"
#include "workcell/cell/place_job.h"
#include "workcell/common/input_error.h"
#include "workcell/io/output_files.h"
#include "workcell/io/scene_file.h"
#include "workcell/placement/check.h"

namespace workcell::cell {
namespace {

namespace fs = std::filesystem;
using test::ScratchDir;
using test::Slurp;

std::string FirstCell() {
  return std::string(WORKCELL_SOURCE_DIR) + "/scenes/first_cell/scene.yaml";
}

// The tutorial's cell with a smaller HPA (the run's own 2,000,000 samples take longer).
Cell Load(bool with_placement) {
  CellOverrides overrides;
  overrides.values[io::kHpaSamples.Name()] = 400000;
  return LoadCell(FirstCell(), overrides, with_placement);
}

TEST(JobsTest, LoadCellAppliesTheOverridesAndSaysWhereEachSettingCameFrom) {
  const Cell cell = Load(/*with_placement=*/true);
  EXPECT_EQ(cell.scene.hpa.options.samples, 400000);
  bool samples_from_flag = false, has_objective = false;
  for (const io::RunSetting& s : cell.settings) {
    if (s.key == "hpa.samples") samples_from_flag = s.from_command_line && s.flag == "--samples";
    has_objective = has_objective || s.key == "placement.objective";
  }
  EXPECT_TRUE(samples_from_flag);
  EXPECT_TRUE(has_objective);
  EXPECT_GT(cell.profiles.index_max, 0.0);

  CellOverrides bad;
  bad.values[io::kHpaCell.Name()] = -0.02;
  try {
    LoadCell(FirstCell(), bad, false);
    ADD_FAILURE() << "a negative --cell was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "--cell: expected a length > 0, found -0.02 m");
  }
  // A command's own spelling of a flag names it; a name no setting has is refused.
  bad.flags[io::kHpaCell.Name()] = "--grid";
  try {
    LoadCell(FirstCell(), bad, false);
    ADD_FAILURE() << "a negative --grid was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("--grid: ", 0), 0u) << e.what();
  }
  CellOverrides unknown;
  unknown.values["hpa.sample"] = 1000;
  try {
    LoadCell(FirstCell(), unknown, false);
    ADD_FAILURE() << "an unknown setting was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("hpa.sample: expected the name of a setting", 0), 0u)
        << e.what();
  }
  // placement: settings only where the run places.
  CellOverrides margin;
  margin.values[io::kPlacementMargin.Name()] = 0.01;
  EXPECT_THROW(LoadCell(FirstCell(), margin, false), InputError);
}

TEST(JobsTest, CheckRunsEveryStepAndExecutesThePaths) {
  const Cell cell = Load(/*with_placement=*/false);
  std::vector<std::string> steps;
  std::int64_t last = 0, total = 0;
  CheckOptions options;
  options.step_done = [&](std::string_view step) { steps.emplace_back(step); };
  options.progress = [&](std::int64_t done, std::int64_t all) {
    last = done;
    total = all;
  };
  const placement::CheckResult result = Check(cell, options);
  EXPECT_EQ(steps,
            (std::vector<std::string>{"check paths", "check collisions", "check execution"}));
  EXPECT_GT(result.points, 0);
  ASSERT_TRUE(result.collisions.has_value());
  ASSERT_TRUE(result.execution.has_value());
  EXPECT_TRUE(result.execution->checked);
  // Points are counted as they are solved (a path stops at its first failing point).
  EXPECT_GT(total, 0);
  EXPECT_GT(last, 0);
  EXPECT_LE(last, total);
  EXPECT_EQ(last == total, result.execution->executable);

  // The region alone: the same points, no execution, nothing said about why (the caller does).
  CheckOptions region_only;
  region_only.execute = false;
  const placement::CheckResult alone = Check(cell, region_only);
  EXPECT_EQ(alone.points, result.points);
  EXPECT_EQ(alone.outside, result.outside);
  EXPECT_FALSE(alone.execution.has_value());
  EXPECT_TRUE(alone.execution_skipped.empty());
  EXPECT_EQ(result.scene, FirstCell());  // as LoadCell was given it

  // The set: check.json as CheckJson gives it, the figure, the trajectory of the execution.
  const fs::path out = ScratchDir("jobs_check");
  {
    io::OutputSet outputs(out.string());
    WriteCheckOutputs(cell, result, &outputs);
    EXPECT_EQ(outputs.Listing(), (out / "check.json").string() + ", check.svg and trajectory.csv");
    outputs.Commit();
  }
  EXPECT_EQ(Slurp(out / "check.json"), CheckJson(cell, result));
  EXPECT_EQ(Passed(result),
            result.inside && result.execution->executable && result.collisions->ok());
  placement::CheckResult outside = result;
  outside.inside = false;
  EXPECT_FALSE(Passed(outside));
  {
    io::OutputSet outputs(out.string());
    WriteCheckOutputs(cell, alone, &outputs);  // not executed: no trajectory
    EXPECT_EQ(outputs.Listing(), (out / "check.json").string() + " and check.svg");
  }
}

TEST(JobsTest, PlaceFindsTheFirstCellsPlacementAndItExecutes) {
  const Cell cell = Load(/*with_placement=*/true);
  int executions = 0;
  PlaceOptions options;
  options.execution_progress = [&](int, int) { ++executions; };
  const placement::PlacementResult result = Place(cell, options);
  EXPECT_TRUE(result.feasible()) << result.BriefReport();
  ASSERT_TRUE(result.execution.has_value());
  EXPECT_TRUE(result.execution->executable);
  EXPECT_GT(executions, 0);

  const fs::path out = ScratchDir("jobs_place");
  {
    io::OutputSet outputs(out.string());
    WritePlaceOutputs(cell, result, &outputs);
    EXPECT_EQ(outputs.Listing(), (out / "placement.json").string() +
                                     ", scene.placed.yaml, place.svg, cell.glb and trajectory.csv");
    outputs.Commit();
  }
  EXPECT_EQ(Slurp(out / "placement.json"), PlacementJson(cell, result));
  // The placed scene is a scene: it loads, with the placed workpiece pose.
  const placement::Scene placed = io::LoadScene((out / "scene.placed.yaml").string());
  EXPECT_LT((placed.X_WP.translation() - result.X_WP.translation()).norm(), 1e-5);

  PlaceOptions search_only;
  search_only.execute = false;
  const placement::PlacementResult searched = Place(cell, search_only);
  EXPECT_FALSE(searched.execution.has_value());
  EXPECT_EQ(searched.candidates_verified, 0);
}

TEST(JobsTest, OptionsThatDoNotGoTogetherAreNamed) {
  std::string error;
  CheckOptions check;
  check.execute = false;
  check.continue_past_failures = true;
  EXPECT_FALSE(check.IsValid(&error));
  EXPECT_NE(error.find("continue_past_failures"), std::string::npos) << error;
  const Cell cell = Load(/*with_placement=*/false);
  EXPECT_THROW(Check(cell, check), std::invalid_argument);

  for (const int candidates : {0, 1001}) {
    PlaceOptions place;
    place.candidates = candidates;
    error.clear();
    EXPECT_FALSE(place.IsValid(&error)) << candidates;
    EXPECT_NE(error.find("candidates"), std::string::npos) << error;
  }
  EXPECT_TRUE(PlaceOptions{}.IsValid(&error));
}

}  // namespace
}  // namespace workcell::cell
