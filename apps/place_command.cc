#include <filesystem>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>

#include "cell.h"
#include "command_line.h"
#include "commands.h"
#include "progress_bar.h"
#include "verbose_log.h"
#include "workcell/io/figures.h"
#include "workcell/io/gltf_export.h"
#include "workcell/io/output_files.h"
#include "workcell/io/placed_scene.h"
#include "workcell/io/reports.h"
#include "workcell/placement/check.h"
#include "workcell/placement/optimizer.h"

namespace workcell::cli {
namespace {

struct PlaceArgs {
  std::string scene;
  std::string out;
  std::optional<std::uint64_t> seed;  ///< std::nullopt: the scene's placement.seed
  bool quiet = false;
  bool verbose = false;
};

int RunPlace(const PlaceArgs& a) {
  VerboseLog log("workcell place", a.verbose);
  // Taken first: a second run to the same folder is refused before any work.
  io::OutputSet outputs(OutputFolder(a.out, a.scene, "place"));
  ProgressBar sampling("HPA sampling", !a.quiet);
  const Cell cell =
      LoadCell(a.scene, [&](std::int64_t done, std::int64_t total) { sampling(done, total); });
  const placement::Scene& scene = cell.scene;
  const placement::HpaRegion& region = cell.region;
  placement::PlacementOptions options;
  options.seed = a.seed.value_or(scene.placement.seed);
  log.Settings("scene " + a.scene + ", vary " + std::string(ToString(scene.placement.vary)) +
               ", objective " + std::string(ToString(scene.placement.objective)) + ", seed " +
               std::to_string(options.seed) + (a.seed ? "" : " (the scene's)") + ", out " + outputs.dir().string());
  log.Step("load scene and HPA");
  ProgressBar searching("placement search", !a.quiet);
  const placement::PlacementResult result = placement::OptimizePlacement(
      scene, region, cell.profiles, options, [&](int done, int budget) { searching(done, budget); });
  log.Step("placement search");

  const std::filesystem::path out = outputs.dir();
  outputs.Write("placement.json", io::PlacementJson(result, a.scene));
  outputs.Write("scene.placed.yaml", io::PlacedSceneYaml(scene, result, out.string()));
  outputs.Write("place.svg", io::PlaceSvg(scene, result, region));
  io::ExportPlacedCell(scene, result, region, outputs.Path("cell.glb").string());
  outputs.Commit();
  log.Step("write outputs");
  std::cout << result.BriefReport() << "\n";
  std::cout << "wrote " << (out / "placement.json").string() << ", scene.placed.yaml, place.svg "
            << "and cell.glb\n";
  return result.feasible() ? 0 : 1;
}

}  // namespace

Command AddPlaceCommand(CLI::App* workcell) {
  auto a = std::make_shared<PlaceArgs>();
  CLI::App* app = AddCommand(
      workcell, "place",
      "place the workpiece or the robot base so that they do, without collisions",
      "Places the workpiece and/or the robot base (the scene's placement.vary) within their\n"
      "bounds so that every path point lies at least placement.margin inside the HPA region\n"
      "and no two bodies (workpiece, obstacles, robot footprint) come closer than\n"
      "placement.clearance, optimising placement.objective. Halton points over the bounds,\n"
      "then NLopt's COBYLA from the best of them; FCL distances for the clearance.\n"
      "Exit 0: a feasible placement was found; 1: none (placement.json says which constraint\n"
      "fails by how much at the best point); 2: bad input.");
  AddInput(app, "SCENE", &a->scene, "scene file (scenes/*/scene.yaml)");
  AddText(app, "-o,--out", &a->out, "a folder", "DIR",
          "output folder (default: named after the input, e.g. weld_bracket_place): placement.json, scene.placed.yaml, place.svg, cell.glb");
  // The range of hpa --seed.
  AddWholeNumber(app, "--seed", &a->seed, 0, std::numeric_limits<std::int64_t>::max(), "S",
                 "seed of the search (default: the scene's placement.seed, else 1)");
  AddFlag(app, "-q,--quiet", &a->quiet, "no progress bars");
  AddFlag(app, "-v,--verbose", &a->verbose, "print the settings and the time of each step");
  return {app, [a] { return RunPlace(*a); }};
}

}  // namespace workcell::cli
