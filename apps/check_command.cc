#include <filesystem>
#include <iostream>
#include <memory>

#include "cell.h"
#include "command_line.h"
#include "commands.h"
#include "progress_bar.h"
#include "verbose_log.h"
#include "workcell/io/figures.h"
#include "workcell/io/output_files.h"
#include "workcell/io/reports.h"
#include "workcell/placement/check.h"

namespace workcell::cli {
namespace {

struct CheckArgs {
  std::string scene;
  std::string out;
  bool quiet = false;
  bool verbose = false;
};

int RunCheck(const CheckArgs& a) {
  VerboseLog log("workcell check", a.verbose);
  // Taken first: a second run to the same folder is refused before any work.
  io::OutputSet outputs(OutputFolder(a.out, a.scene, "check"));
  log.Settings("scene " + a.scene + ", out " + outputs.dir().string());
  ProgressBar bar("HPA sampling", !a.quiet);
  const Cell cell =
      LoadCell(a.scene, [&](std::int64_t done, std::int64_t total) { bar(done, total); });
  log.Step("load scene and HPA");
  const placement::Scene& scene = cell.scene;
  placement::CheckResult result =
      placement::CheckPaths(cell.region, placement::SceneHpaPose(scene), scene.X_WP, scene.paths,
                            0.5 * cell.profiles.cell);
  result.scene = a.scene;
  log.Step("check paths");

  outputs.Write("check.json", io::CheckJson(result));
  outputs.Write("check.svg", io::CheckSvg(result, cell.region));
  outputs.Commit();
  log.Step("write outputs");
  const std::filesystem::path out = outputs.dir();
  std::cout << io::CheckSummary(result);
  std::cout << "wrote " << (out / "check.json").string() << " and "
            << (out / "check.svg").string() << "\n";
  return result.inside ? 0 : 1;
}

}  // namespace

Command AddCheckCommand(CLI::App* workcell) {
  auto a = std::make_shared<CheckArgs>();
  CLI::App* app = AddCommand(
      workcell, "check", "do the scene's workpiece paths lie in the revolved HPA region?",
      "Checks whether every point of the scene's workpiece paths, placed as the scene says,\n"
      "lies in the robot's HPA region (the profile revolved about joint 1 within its limits).\n"
      "Paths are densified to at most half an HPA cell between points. Writes check.json and\n"
      "check.svg, prints a table per path. Exit 0: all inside; 1: some outside; 2: bad input.");
  AddInput(app, "SCENE", &a->scene, "scene file (scenes/*/scene.yaml)");
  AddText(app, "-o,--out", &a->out, "a folder", "DIR",
          "output folder (default: SCENE_FOLDER_check): check.json, check.svg");
  AddFlag(app, "-q,--quiet", &a->quiet, "no progress bar");
  AddFlag(app, "-v,--verbose", &a->verbose, "print the settings and the time of each step");
  return {app, [a] { return RunCheck(*a); }};
}

}  // namespace workcell::cli
