#include "workcell/cell/job_outputs.h"

#include "workcell/io/figures.h"
#include "workcell/io/gltf_export.h"
#include "workcell/io/placed_scene.h"
#include "workcell/io/reports.h"

namespace workcell::cell {

std::string CheckJson(const Cell& cell, const placement::CheckResult& result) {
  return io::CheckJson(result, cell.settings);
}

void WriteCheckOutputs(const Cell& cell, const placement::CheckResult& result,
                       io::OutputSet* outputs) {
  outputs->Write("check.json", CheckJson(cell, result));
  outputs->Write("check.svg", io::CheckSvg(cell.scene, result, cell.region));
  if (result.execution && result.execution->checked) {
    outputs->Write("trajectory.csv", io::TrajectoryCsv(*result.execution));
  }
}

std::string PlacementJson(const Cell& cell, const placement::PlacementResult& result) {
  return io::PlacementJson(result, cell.scene_path, cell.settings);
}

void WritePlaceOutputs(const Cell& cell, const placement::PlacementResult& result,
                       io::OutputSet* outputs) {
  outputs->Write("placement.json", PlacementJson(cell, result));
  // The placed scene names its files relative to the folder it is written to.
  outputs->Write("scene.placed.yaml",
                 io::PlacedSceneYaml(cell.scene, result, outputs->dir().string(), cell.settings));
  outputs->Write("place.svg", io::PlaceSvg(cell.scene, result, cell.region));
  io::ExportPlacedCell(cell.scene, result, cell.region, outputs->Path("cell.glb").string());
  if (result.execution && result.execution->checked) {
    outputs->Write("trajectory.csv", io::TrajectoryCsv(*result.execution));
  }
}

}  // namespace workcell::cell
