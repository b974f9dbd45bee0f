#include <filesystem>
#include <iostream>

#include "cli.h"
#include "commands.h"
#include "cell.h"
#include "progress_bar.h"
#include "workcell/common/input_error.h"
#include "workcell/io/output_files.h"
#include "workcell/placement/check.h"
#include "workcell/io/figures.h"
#include "workcell/io/reports.h"

namespace workcell::cli {
namespace {

const std::vector<OptionSpec> kSpecs = {
    {"out", "DIR", "output directory (default .): check.json, check.svg"},
    {"quiet", "", "no progress bar"},
};

}  // namespace

int RunCheck(const std::vector<std::string>& args) {
  if (WantsHelp(args)) {
    std::cout << Usage(
        "workcell check SCENE [--out DIR]",
        "Checks whether every point of the scene's workpiece paths, placed as the scene says,\n"
        "lies in the robot's HPA region (the profile revolved about joint 1 within its limits).\n"
        "Paths are densified to at most half an HPA cell between points. Writes check.json and\n"
        "check.svg, prints a table per path. Exit 0: all inside; 1: some outside; 2: bad input.",
        kSpecs);
    return 0;
  }
  const Arguments a("check", kSpecs, args);
  const std::string& input = a.OnlyPositional("SCENE");
  ProgressBar bar("HPA sampling", !a.has("quiet"));
  const Cell cell =
      LoadCell(input, [&](std::int64_t done, std::int64_t total) { bar(done, total); });
  const placement::Scene& scene = cell.scene;
  placement::CheckResult result = placement::CheckPaths(
      cell.region, placement::SceneHpaPose(scene), scene.X_WP, scene.paths, 0.5 * cell.profiles.cell);
  result.scene = input;

  const std::filesystem::path out = io::PrepareOutputDir(a.get("out").value_or("."));
  io::WriteTextFile(out / "check.json", io::CheckJson(result));
  io::WriteTextFile(out / "check.svg", io::CheckSvg(result, cell.region));
  std::cout << io::CheckSummary(result);
  std::cout << "wrote " << (out / "check.json").string() << " and "
            << (out / "check.svg").string() << "\n";
  return result.inside ? 0 : 1;
}

}  // namespace workcell::cli
