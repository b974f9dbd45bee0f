// Prints the capability map's agreement with inverse kinematics for every shipped model (the
// docs/benchmarks.md's table): `map_agreement_report [SAMPLES] [POINTS] [MAP_CELL] [BINS_PER_SIDE]
// [touch|centre]`, defaults 100,000,000, 5,000, 0.02 m, 16 and touch (the UR5, without a closed
// form, a tenth of the points).
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "capability_agreement.h"
#include "workcell/hpa/hpa.h"
#include "workcell/io/model_file.h"
#include "workcell/robot/inverse_kinematics.h"

int main(int argc, char** argv) {
  using namespace workcell;
  const long long samples = argc > 1 ? std::atoll(argv[1]) : 100'000'000;
  const int points = argc > 2 ? std::atoi(argv[2]) : 5000;
  const double map_cell = argc > 3 ? std::atof(argv[3]) : 0.02;
  const int bins = argc > 4 ? std::atoi(argv[4]) : 16;
  const bool centre = argc > 5 && std::string(argv[5]) == "centre";
  std::vector<std::string> models;
  for (const auto& e :
       std::filesystem::directory_iterator(std::string(WORKCELL_SOURCE_DIR) + "/models")) {
    if (e.path().extension() == ".yaml") models.push_back(e.path().string());
  }
  std::sort(models.begin(), models.end());
  std::printf(
      "| model | points | agree | both pass | both fail | map only | IK only | of those near h "
      "|\n");
  std::printf("|---|---|---|---|---|---|---|---|\n");
  for (const std::string& path : models) {
    const robot::RobotModel model = io::LoadRobotModel(path);
    hpa::HpaOptions options;
    options.samples = samples;
    options.map_bins = bins;
    options.map_cell = map_cell;
    const hpa::HpaResult result = hpa::ComputeHpa(model, options);
    hpa::AgreementOptions agreement;
    agreement.points = robot::IkData(model).closed_form ? points : points / 10;
    agreement.rule = centre ? hpa::ConeRule::kCentre : hpa::ConeRule::kTouch;
    const hpa::AgreementReport r = hpa::CompareMapWithIk(model, result, agreement);
    std::printf("| %s | %d | %.1f %% | %d | %d | %d | %d | %d |\n", model.name.c_str(), r.points,
                100.0 * r.agreement(), r.both_pass, r.both_fail, r.map_only, r.ik_only,
                r.near_threshold);
    std::fflush(stdout);
  }
  return 0;
}
