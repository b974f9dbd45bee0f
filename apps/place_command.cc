#include <filesystem>
#include <iostream>

#include "cli.h"
#include "commands.h"
#include "cell.h"
#include "progress_bar.h"
#include "workcell/common/input_error.h"
#include "workcell/io/output_files.h"
#include "workcell/placement/check.h"
#include "workcell/placement/optimizer.h"
#include "workcell/io/figures.h"
#include "workcell/io/gltf_export.h"
#include "workcell/io/placed_scene.h"
#include "workcell/io/reports.h"

namespace workcell::cli {
namespace {

const std::vector<OptionSpec> kSpecs = {
    {"out", "DIR", "output directory (default .): placement.json, scene.placed.yaml, place.svg, "
                   "cell.glb"},
    {"seed", "S", "seed of the search (default: the scene's placement.seed, else 1)"},
    {"quiet", "", "no progress bars"},
};

}  // namespace

int RunPlace(const std::vector<std::string>& args) {
  if (WantsHelp(args)) {
    std::cout << Usage(
        "workcell place SCENE [--out DIR] [--seed S]",
        "Places the workpiece and/or the robot base (the scene's placement.vary) within their\n"
        "bounds so that every path point lies at least placement.margin inside the HPA region\n"
        "and no two bodies (workpiece, obstacles, robot footprint) come closer than\n"
        "placement.clearance, optimising placement.objective. Halton points over the bounds,\n"
        "then NLopt's COBYLA from the best of them; FCL distances for the clearance.\n"
        "Exit 0: a feasible placement was found; 1: none (placement.json says which constraint\n"
        "fails by how much at the best point); 2: bad input.",
        kSpecs);
    return 0;
  }
  const Arguments a("place", kSpecs, args);
  const std::string& input = a.OnlyPositional("SCENE");
  const std::string scene_path = input;
  ProgressBar sampling("HPA sampling", !a.has("quiet"));
  const Cell cell =
      LoadCell(scene_path, [&](std::int64_t done, std::int64_t total) { sampling(done, total); });
  const placement::Scene& scene = cell.scene;
  const placement::HpaRegion& region = cell.region;
  placement::PlacementOptions options;
  options.seed = static_cast<std::uint64_t>(
      a.GetInt("seed", static_cast<std::int64_t>(scene.placement.seed), 0));
  ProgressBar searching("placement search", !a.has("quiet"));
  const placement::PlacementResult result = placement::OptimizePlacement(
      scene, region, cell.profiles, options, [&](int done, int budget) { searching(done, budget); });

  const std::filesystem::path out = io::PrepareOutputDir(a.get("out").value_or("."));
  io::WriteTextFile(out / "placement.json", io::PlacementJson(result, scene_path));
  io::WriteTextFile(out / "scene.placed.yaml", io::PlacedSceneYaml(scene, result, out.string()));
  io::WriteTextFile(out / "place.svg", io::PlaceSvg(scene, result, region));
  io::ExportPlacedCell(scene, result, region, (out / "cell.glb").string());
  std::cout << result.BriefReport() << "\n";
  std::cout << "wrote " << (out / "placement.json").string() << ", scene.placed.yaml, place.svg "
            << "and cell.glb\n";
  return result.feasible() ? 0 : 1;
}

}  // namespace workcell::cli
