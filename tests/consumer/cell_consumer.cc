// A program outside the workcell build that links only workcell::cell: it loads the tutorial's
// cell, checks it and places it through the cell library, writes each job's output set, runs
// the installed `workcell check` and `workcell place` on the same scene with the same settings,
// and compares the sets byte for byte (placement.json up to its wall times). Exit 0 when every
// file agrees, 1 otherwise.
//
// usage: cell_consumer REPO_DIR WORK_DIR WORKCELL   (WORKCELL: the installed command)
#include <sys/wait.h>

#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "workcell/cell/cell.h"
#include "workcell/cell/check_job.h"
#include "workcell/cell/job_outputs.h"
#include "workcell/cell/place_job.h"
#include "workcell/io/output_files.h"
#include "workcell/io/scene_settings.h"

namespace {

namespace fs = std::filesystem;
using namespace workcell;

// The HPA's samples, fewer than the scene's own for a quick run; the same for both sides.
constexpr double kSamples = 300000;

int failures = 0;

std::string Slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "(" + path.string() + " not found)";
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// placement.json up to its wall times, which the JSON writes last.
std::string WithoutTimes(const std::string& json) {
  return json.substr(0, json.find("\"seconds\""));
}

void Compare(const fs::path& library, const fs::path& command, const std::string& name,
             bool without_times = false) {
  std::string a = Slurp(library / name), b = Slurp(command / name);
  if (without_times) {
    a = WithoutTimes(a);
    b = WithoutTimes(b);
  }
  if (a.empty() || a != b) {
    std::cerr << "cell_consumer: FAILED: " << name << " differs between " << library << " ("
              << a.size() << " bytes) and " << command << " (" << b.size() << " bytes)\n";
    ++failures;
  }
}

// Runs `workcell JOB SCENE --samples N -q --out DIR`; returns its exit code.
int RunCommand(const std::string& workcell, const std::string& job, const std::string& scene,
               const fs::path& out) {
  const std::string command = "'" + workcell + "' " + job + " '" + scene + "' --samples " +
                              std::to_string(static_cast<long long>(kSamples)) + " -q --out '" +
                              out.string() + "' > '" + out.string() + ".log' 2>&1";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

cell::Cell Load(const std::string& scene, bool with_placement) {
  cell::CellOverrides overrides;
  overrides.values[io::kHpaSamples.Name()] = kSamples;
  return cell::LoadCell(scene, overrides, with_placement);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::cerr << "usage: cell_consumer REPO_DIR WORK_DIR WORKCELL\n";
    return 2;
  }
  const fs::path repo = argv[1], work = argv[2];
  const std::string workcell = argv[3];
  const std::string scene = (repo / "scenes/first_cell/scene.yaml").string();
  try {
    fs::create_directories(work);
    const cell::Cell checked = Load(scene, /*with_placement=*/false);
    const placement::CheckResult check = cell::Check(checked, {});
    {
      io::OutputSet outputs((work / "library_check").string());
      cell::WriteCheckOutputs(checked, check, &outputs);
      outputs.Commit();
    }
    const int check_exit = RunCommand(workcell, "check", scene, work / "command_check");
    if (check_exit != (cell::Passed(check) ? 0 : 1)) {
      std::cerr << "cell_consumer: FAILED: workcell check exits " << check_exit << ", the library "
                << (cell::Passed(check) ? "passes" : "fails") << " the check\n";
      ++failures;
    }
    for (const char* name : {"check.json", "check.svg", "trajectory.csv"}) {
      Compare(work / "library_check", work / "command_check", name);
    }

    const cell::Cell placing = Load(scene, /*with_placement=*/true);
    const placement::PlacementResult placed = cell::Place(placing, {});
    {
      io::OutputSet outputs((work / "library_place").string());
      cell::WritePlaceOutputs(placing, placed, &outputs);
      outputs.Commit();
    }
    const int place_exit = RunCommand(workcell, "place", scene, work / "command_place");
    if (place_exit != (placed.feasible() ? 0 : 1)) {
      std::cerr << "cell_consumer: FAILED: workcell place exits " << place_exit
                << ", the library's placement is " << (placed.feasible() ? "" : "not ")
                << "feasible\n";
      ++failures;
    }
    Compare(work / "library_place", work / "command_place", "placement.json",
            /*without_times=*/true);
    for (const char* name : {"scene.placed.yaml", "place.svg", "cell.glb", "trajectory.csv"}) {
      Compare(work / "library_place", work / "command_place", name);
    }
    std::cout << "cell_consumer: first_cell checked (" << check.points << " points, "
              << (cell::Passed(check) ? "passes" : "fails") << ") and placed ("
              << placed.BriefReport() << ") as workcell check and place do\n";
  } catch (const std::exception& e) {
    std::cerr << "cell_consumer: " << e.what() << "\n";
    return 1;
  }
  return failures == 0 ? 0 : 1;
}
