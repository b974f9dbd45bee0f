#include "workcell/hpa/hpa.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <cmath>
#include <numbers>
#include <thread>

#include "workcell/common/input_error.h"
#include "workcell/common/number_format.h"
#include "workcell/hpa/boundary.h"
#include "workcell/hpa/fast_kernel.h"
#include "workcell/hpa/hpa_frame.h"
#include "workcell/hpa/polygon.h"
#include "workcell/hpa/sampler.h"
#include "wrist_solve.h"

namespace workcell::hpa {
namespace {

// Samples per work unit. Fixed, so the work split never depends on the thread count (and the
// per-sample generator makes even that irrelevant to the result).
constexpr std::int64_t kBlockSize = 1 << 14;

// An IsValid's failure: "KEY: WHAT" in *error, the key in *key, what in *detail (each when not
// null); false.
bool Invalid(const std::string& name, const std::string& what, std::string* error,
             std::string* key, std::string* detail) {
  if (error != nullptr) *error = name + ": " + what;
  if (key != nullptr) *key = name;
  if (detail != nullptr) *detail = what;
  return false;
}

}  // namespace

std::string_view ToString(SamplingKernel kernel) {
  return kernel == SamplingKernel::kFast ? "fast" : "reference";
}

std::optional<SamplingKernel> SamplingKernelFromString(std::string_view s) {
  if (s == "fast") return SamplingKernel::kFast;
  if (s == "reference") return SamplingKernel::kReference;
  return std::nullopt;
}

std::string_view ToString(ConeSampling sampling) {
  return sampling == ConeSampling::kConditioned ? "conditioned" : "rejection";
}

std::optional<ConeSampling> ConeSamplingFromString(std::string_view s) {
  if (s == "conditioned") return ConeSampling::kConditioned;
  if (s == "rejection") return ConeSampling::kRejection;
  return std::nullopt;
}

bool ToolCone::IsValid(std::string* error, std::string* key, std::string* detail) const {
  auto fail = [&](const std::string& name, const std::string& what) {
    return Invalid(name, what, error, key, detail);
  };
  const auto deg = [](double rad) { return FormatFixed(rad * 180.0 / std::numbers::pi, 1) + " deg"; };
  if (!axis_H.allFinite() || std::abs(axis_H.norm() - 1.0) > 1e-9) {
    return fail("tool_axis", "expected a unit vector, found length " + FormatNumber(axis_H.norm()));
  }
  if (axis_H.head<2>().norm() > 1e-9) {
    return fail("tool_axis", "the process HPA revolves about joint 1 only for a tool axis along "
                "it (0,0,1 or 0,0,-1 in the HPA frame H); found one " +
                deg(std::acos(std::min(1.0, std::abs(axis_H.z())))) +
                " from it, whose cone turns with joint 1");
  }
  if (!std::isfinite(tilt) || tilt < 0.0 || tilt >= 0.5 * std::numbers::pi) {
    return fail("tilt", "expected a cone half-angle in [0, 90) deg, found " + deg(tilt));
  }
  return true;
}

std::string_view ToString(ThresholdMode mode) {
  return mode == ThresholdMode::kRelative ? "relative" : "absolute";
}

std::optional<ThresholdMode> ThresholdModeFromString(std::string_view s) {
  if (s == "relative") return ThresholdMode::kRelative;
  if (s == "absolute") return ThresholdMode::kAbsolute;
  return std::nullopt;
}

bool HpaOptions::IsValid(std::string* error, std::string* key, std::string* detail) const {
  auto fail = [&](const std::string& name, const std::string& what) {
    return Invalid(name, what, error, key, detail);
  };
  if (samples < 1 || samples > kMaxSamples) {
    return fail("samples", "expected a count from 1 to " + FormatNumber(double(kMaxSamples)) +
                " (about 100 s per pass on 2 cores), found " + std::to_string(samples));
  }
  if (thresholds.empty()) return fail("threshold", "expected at least one threshold, found none");
  if (thresholds.size() > kMaxThresholds) {
    return fail("threshold", "expected at most " + std::to_string(kMaxThresholds) +
                " thresholds, found " + std::to_string(thresholds.size()));
  }
  for (double h : thresholds) {
    if (!std::isfinite(h) || h <= 0.0) {
      return fail("threshold", "expected values > 0, found " + FormatNumber(h));
    }
    if (threshold_mode == ThresholdMode::kRelative && h >= 1.0) {
      return fail("threshold", "a relative threshold is a fraction of index_max in (0, 1) (1 or "
                  "more leaves no sample), found " +
                  FormatNumber(h) + " (an absolute threshold mode takes index units)");
    }
  }
  if (!std::isfinite(cell) || cell <= 0.0) {
    return fail("cell", "expected a cell size > 0 m, found " + FormatNumber(cell));
  }
  if (lists < 1 || lists > kMaxLists) {
    return fail("lists", "expected N_l from 1 to " + std::to_string(kMaxLists) + ", found " +
                std::to_string(lists));
  }
  if (tool_cone.has_value() && !tool_cone->IsValid(error, key, detail)) return false;
  if (map_bins != 0 &&
      (map_bins < DirectionBins::kMinPerSide || map_bins > DirectionBins::kMaxPerSide)) {
    return fail("map_bins", "expected 0 (no capability map) or " +
                std::to_string(DirectionBins::kMinPerSide) + " to " +
                std::to_string(DirectionBins::kMaxPerSide) + " direction bins a side, found " +
                std::to_string(map_bins));
  }
  if (!std::isfinite(map_cell) || map_cell <= 0.0) {
    return fail("map_cell", "expected a cell size > 0 m, found " + FormatNumber(map_cell));
  }
  if (threads < 0 || threads > kMaxThreads) {
    return fail("threads", "expected 0 (all cores) to " + std::to_string(kMaxThreads) +
                ", found " + std::to_string(threads));
  }
  return true;
}

const HpaProfile* FindProfile(const HpaResult& result, double threshold) {
  for (const HpaProfile& profile : result.profiles) {
    if (std::abs(profile.threshold - threshold) <= 1e-12 * std::max(1.0, threshold)) {
      return &profile;
    }
  }
  return nullptr;
}

double ReachBound(const robot::RobotModel& model) {
  double reach = (model.X_NF * model.X_FT).translation().norm();
  for (const robot::RevoluteJoint& joint : model.joints) reach += joint.X_PJ.translation().norm();
  return reach;
}

std::vector<HpaLoop> ExtractLoops(const Occupancy& occupancy, int lists, LineFit fit) {
  std::vector<HpaLoop> loops;
  for (std::vector<RowExtent>& run : SplitIntoRuns(SweepRows(occupancy))) {
    CorrectNeighbours(&run);
    HpaLoop loop;
    loop.rough = BoundaryPointArray(run, occupancy);
    const SmoothedBoundary smoothed = SmoothBoundary(loop.rough, lists, fit);
    loop.smoothed = smoothed.polygon;
    loop.lists = smoothed.lists;
    loop.guarded = smoothed.guarded;
    loop.area_m2 = std::abs(SignedArea(loop.smoothed));
    loops.push_back(std::move(loop));
  }
  // Largest first; runs come bottom to top, so stable_sort keeps ties deterministic.
  std::stable_sort(loops.begin(), loops.end(),
                   [](const HpaLoop& a, const HpaLoop& b) { return a.area_m2 > b.area_m2; });
  return loops;
}

double BoundaryCoverage(const Occupancy& occupancy) {
  std::int64_t inside = 0, sampled = 0;
  for (std::vector<RowExtent>& run : SplitIntoRuns(SweepRows(occupancy))) {
    CorrectNeighbours(&run);
    for (const RowExtent& row : run) {
      for (int i = row.first; i <= row.last; ++i) {
        ++inside;
        if (occupancy.at(i, row.row)) ++sampled;
      }
    }
  }
  return inside == 0 ? 1.0 : static_cast<double>(sampled) / static_cast<double>(inside);
}

std::string CoverageWarning(const HpaResult& result, const HpaProfile& profile) {
  if (profile.coverage >= kMinCoverage) return "";
  return "threshold " + FormatShortest(profile.threshold) + ": " +
         FormatFixed(100.0 * profile.coverage, 1) + " % of the cells inside the boundary hold a " +
         "sample above h (expected at least " + FormatNumber(100.0 * kMinCoverage) + " %): " +
         std::to_string(result.options.samples) + " samples are too few for " +
         FormatNumber(result.options.cell) + " m cells; the profile is speckled with empty " +
         "cells (raise the samples or the cell size)";
}

void HpaOptions::RequireValid() const {
  std::string key, detail;
  if (!IsValid(nullptr, &key, &detail)) throw InputError(key, detail);
}

HpaResult ComputeHpa(const robot::RobotModel& model, const HpaOptions& options,
                     const ProgressCallback& progress) {
  options.RequireValid();
  robot::RequireSixJoints(model);

  HpaResult result;
  result.robot = model.name;
  result.options = options;
  result.chain = RecordChain(model);
  const int threads =
      options.threads > 0 ? options.threads
                          : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  result.options.threads = threads;
  if (!FastKernel::Supports(options.index)) result.options.kernel = SamplingKernel::kReference;
  const bool fast = result.options.kernel == SamplingKernel::kFast;
  const bool process = options.tool_cone.has_value();
  const bool conditioned = process && options.cone_sampling == ConeSampling::kConditioned;
  std::optional<FastKernel> fast_kernel;
  // Its points are in H already; the cone only for conditioned samples (rejection filters the
  // paper's, and needs no wrist to solve).
  if (fast) {
    fast_kernel.emplace(model, options.index, true,
                        conditioned ? options.tool_cone : std::optional<ToolCone>());
  }
  if (conditioned && !fast) RequireSolvableWrist(model, WristAxesOf(model));
  // The HPA is about joint 1's axis: every reference point goes into the grid in H. The origin
  // of H is the point of that axis nearest B's origin, so ReachBound still bounds |p_H|.
  result.X_BH = HpaFrame(model);
  result.joint1_sense = Joint1Sense(model);
  const bool in_base_frame = result.X_BH.matrix() == Eigen::Matrix4d::Identity();
  const Eigen::Isometry3d X_HB = result.X_BH.inverse();

  const double reach = ReachBound(model);
  if (!std::isfinite(reach) || reach > kMaxReach) {
    throw InputError(model.source + ": joints: the chain's reach is " + FormatNumber(reach) +
                     " m; expected a robot within " + FormatNumber(kMaxReach) + " m");
  }
  if (options.cell > 0.5 * reach) {
    throw InputError("cell", "expected a cell smaller than half the robot's reach of " +
                     FormatNumber(reach) + " m (" + model.source + "), found " +
                     FormatNumber(options.cell) + " m");
  }
  const double grid_reach = reach * (1.0 + 1e-9) + options.cell;
  // One grid per worker and the merged one: bound their memory before any is allocated.
  PerformanceGrid::CheckSize(options.cell, grid_reach);
  const double grid_bytes =
      PerformanceGrid::CellCount(options.cell, grid_reach) * PerformanceGrid::kBytesPerCell;
  if (grid_bytes * (threads + 1) * (process ? 2 : 1) > kMaxGridBytes) {
    throw InputError("threads", std::to_string(threads) + " workers with a grid of " +
                     FormatNumber(std::round(grid_bytes / 1e6)) + " MB each (cell " +
                     FormatNumber(options.cell) + " m) need more than " +
                     FormatNumber(kMaxGridBytes / 1e9) + " GB: use fewer threads or a larger cell");
  }
  const PerformanceGrid empty_grid(options.cell, grid_reach);
  const bool with_map = options.map_bins > 0;
  const double map_reach = reach * (1.0 + 1e-9) + options.map_cell;
  if (with_map) {
    if (options.map_cell > 0.5 * reach) {
      throw InputError("map_cell", "expected a cell smaller than half the robot's reach of " +
                       FormatNumber(reach) + " m (" + model.source + "), found " +
                       FormatNumber(options.map_cell) + " m");
    }
    try {
      PerformanceGrid::CheckSize(options.map_cell, map_reach);
    } catch (const InputError& e) {
      throw InputError("map_" + e.key(), e.detail());  // the map's cell
    }
    const double map_bytes = CapabilityMap::Bytes(options.map_cell, map_reach, options.map_bins);
    if (map_bytes * (threads + 1) > kMaxGridBytes) {
      throw InputError("threads", std::to_string(threads) + " workers with a capability map of " +
                       FormatNumber(std::round(map_bytes / 1e6)) + " MB each (map cell " +
                       FormatNumber(options.map_cell) + " m, " +
                       std::to_string(options.map_bins * options.map_bins) +
                       " bins) need more than " + FormatNumber(kMaxGridBytes / 1e9) +
                       " GB: use fewer threads, a larger map cell or fewer bins");
    }
  }
  // One capability map per worker, merged after pass 1 (maxima: the same bytes for any count).
  std::vector<CapabilityMap> maps;
  if (with_map) {
    maps.emplace_back(options.map_cell, map_reach, options.map_bins);
    for (int t = 1; t < threads; ++t) maps.push_back(maps[0]);
  }

  const std::int64_t n_blocks = (options.samples + kBlockSize - 1) / kBlockSize;
  const bool relative = options.threshold_mode == ThresholdMode::kRelative;
  // A relative threshold is known only once index_max is: the filtered points of Eq. 6 are then
  // counted in a second pass over the same samples (the generator reproduces them exactly).
  // Conditioned sampling draws a pass of its own.
  const int passes = (relative ? 2 : 1) + (conditioned ? 1 : 0);
  std::atomic<std::int64_t> done{0};

  // One pass over every sample on `threads` workers: `sink(t, block, n)` gets each chunk of
  // kFastBlock evaluated samples (reference points in H, index values) on worker t.
  // `in_cone`: the conditioned samples (SampleJointsInCone) instead of the paper's.
  using Sink = std::function<void(int, const SampleBlock&, int)>;
  auto run_pass = [&](const Sink& sink, bool in_cone) {
    std::atomic<std::int64_t> next_block{0};
    std::mutex finished_mutex;
    std::condition_variable finished_cv;
    int finished = 0;
    auto worker = [&](int t) {
      robot::KinematicsData data;
      robot::JointVector q;
      SampleBlock block;
      for (std::int64_t b = next_block++; b < n_blocks; b = next_block++) {
        const std::int64_t begin = b * kBlockSize;
        const std::int64_t end = std::min(options.samples, begin + kBlockSize);
        for (std::int64_t k = begin; k < end; k += kFastBlock) {
          const int n = static_cast<int>(std::min<std::int64_t>(kFastBlock, end - k));
          const std::uint64_t first = static_cast<std::uint64_t>(k);
          if (fast && in_cone) {
            fast_kernel->EvaluateInCone(options.seed, first, n, &block);
          } else if (fast) {
            fast_kernel->Evaluate(options.seed, first, n, &block);
          } else {
            for (int l = 0; l < n; ++l) {
              if (in_cone) {
                if (!SampleJointsInCone(model, *options.tool_cone, result.X_BH.linear(),
                                        options.seed, first + l, &q)) {
                  block.w[l] = -1.0;
                  continue;
                }
              } else {
                SampleJoints(model, options.seed, first + l, &q);
              }
              const SamplePoint s = EvaluateSample(model, options.index, q, &data);
              const Eigen::Vector3d p_H =
                  in_base_frame ? s.p_BT : Eigen::Vector3d(X_HB * s.p_BT);
              const Eigen::Vector3d z_H = X_HB.linear() * s.z_BT;
              block.x[l] = p_H.x();
              block.y[l] = p_H.y();
              block.z[l] = p_H.z();
              block.w[l] = s.index;
              block.ax[l] = z_H.x();
              block.ay[l] = z_H.y();
              block.az[l] = z_H.z();
            }
          }
          sink(t, block, n);
        }
        done += end - begin;
      }
      {
        const std::lock_guard<std::mutex> lock(finished_mutex);
        ++finished;
      }
      finished_cv.notify_all();
    };
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t) pool.emplace_back(worker, t);
    {
      // Progress every 100 ms until every worker has finished (woken at once when they do).
      std::unique_lock<std::mutex> lock(finished_mutex);
      while (!finished_cv.wait_for(lock, std::chrono::milliseconds(100),
                                   [&] { return finished == threads; })) {
        if (progress) progress(done.load(), passes * options.samples);
      }
    }
    for (std::thread& thread : pool) thread.join();
  };

  // Per worker: the unconditioned grid, maximum and counts above each h, and the same for the
  // process HPA's kept samples.
  struct Tally {
    PerformanceGrid grid;
    double max = 0.0;
    std::int64_t accepted = 0;
    std::vector<std::int64_t> counts;
  };
  const std::size_t n_thresholds = options.thresholds.size();
  const Tally empty_tally{empty_grid, 0.0, 0, std::vector<std::int64_t>(n_thresholds, 0)};
  std::vector<Tally> plain(threads, empty_tally);
  std::vector<Tally> cone(process ? threads : 0, empty_tally);
  auto count = [&](Tally* tally, const SampleBlock& block, int n, const std::vector<double>& h) {
    for (std::size_t k = 0; k < h.size(); ++k) {
      std::int64_t above = 0;
      for (int l = 0; l < n; ++l) above += block.w[l] > h[k] ? 1 : 0;  // Eq. 6
      tally->counts[k] += above;
    }
  };
  // The samples of `block` whose tool axis lies in the cone (a conditioned sample dropped by the
  // wrist solution has w < 0), moved to the front of `kept`; returns their number.
  auto keep_in_cone = [&](const SampleBlock& block, int n, SampleBlock* kept) {
    int m = 0;
    for (int l = 0; l < n; ++l) {
      if (block.w[l] < 0.0 ||
          !InCone(*options.tool_cone, Eigen::Vector3d(block.ax[l], block.ay[l], block.az[l]))) {
        continue;
      }
      kept->x[m] = block.x[l];
      kept->y[m] = block.y[l];
      kept->z[m] = block.z[l];
      kept->w[m] = block.w[l];
      ++m;
    }
    return m;
  };
  auto add = [&](Tally* tally, const SampleBlock& block, int n) {
    tally->grid.AddPoints(block.x.data(), block.y.data(), block.z.data(), block.w.data(), n);
    for (int l = 0; l < n; ++l) tally->max = std::max(tally->max, block.w[l]);
    tally->accepted += n;
  };
  // Each worker's scratch for the kept samples.
  std::vector<SampleBlock> kept_blocks(process ? threads : 0);

  // Pass 1: the performance grid and index_max (and, for absolute thresholds, the counts); under
  // rejection, the process HPA's grid from the same samples.
  const bool rejection = process && !conditioned;
  run_pass([&](int t, const SampleBlock& block, int n) {
    add(&plain[t], block, n);
    if (with_map) maps[t].AddBlock(block, n);
    if (!relative) count(&plain[t], block, n, options.thresholds);
    if (rejection) {
      const int m = keep_in_cone(block, n, &kept_blocks[t]);
      add(&cone[t], kept_blocks[t], m);
      if (!relative) count(&cone[t], kept_blocks[t], m, options.thresholds);
    }
  }, false);
  // The workers' grids merged (the first one's moved), maxima and kept counts; the counts above
  // h stay in each worker's tally (pass 2 may still add to them).
  auto merge = [&](std::vector<Tally>* tallies) {
    Tally total{std::move((*tallies)[0].grid), (*tallies)[0].max, (*tallies)[0].accepted, {}};
    for (int t = 1; t < threads; ++t) {
      const Tally& other = (*tallies)[t];
      total.grid.Merge(other.grid);
      total.max = std::max(total.max, other.max);
      total.accepted += other.accepted;
    }
    return total;
  };
  Tally plain_total = merge(&plain);
  if (with_map) {
    maps[0].Flush();
    for (int t = 1; t < threads; ++t) maps[0].Merge(maps[t]);
    result.capability = std::move(maps[0]);
    maps.clear();
  }
  result.grid = std::move(plain_total.grid);
  result.index_max = plain_total.max;
  std::vector<double> h(n_thresholds);
  for (std::size_t k = 0; k < n_thresholds; ++k) {
    h[k] = relative ? options.thresholds[k] * result.index_max : options.thresholds[k];
  }
  // The conditioned samples' pass, once h is known: their grid and counts.
  if (conditioned) {
    run_pass([&](int t, const SampleBlock& block, int n) {
      const int m = keep_in_cone(block, n, &kept_blocks[t]);
      add(&cone[t], kept_blocks[t], m);
      count(&cone[t], kept_blocks[t], m, h);
    }, true);
  }
  // Pass 2 (relative thresholds): count the samples above each h.
  if (relative) {
    run_pass([&](int t, const SampleBlock& block, int n) {
      count(&plain[t], block, n, h);
      if (rejection) {
        const int m = keep_in_cone(block, n, &kept_blocks[t]);
        count(&cone[t], kept_blocks[t], m, h);
      }
    }, false);
  }
  if (progress) progress(passes * options.samples, passes * options.samples);

  // Section 2.4-2.5 on `grid` at every threshold, `counts` summed over the workers' tallies.
  auto profiles_of = [&](const PerformanceGrid& grid, const std::vector<Tally>& tallies) {
    std::vector<HpaProfile> profiles;
    for (std::size_t k = 0; k < n_thresholds; ++k) {
      HpaProfile profile;
      profile.threshold = options.thresholds[k];
      profile.h = h[k];
      for (const Tally& tally : tallies) profile.points += tally.counts[k];
      const Occupancy occupancy = Threshold(grid, profile.h);
      profile.cells = occupancy.num_flagged();
      profile.coverage = BoundaryCoverage(occupancy);
      profile.loops = ExtractLoops(occupancy, options.lists, options.fit);
      profile.front =
          ExtractLoops(Threshold(grid, profile.h, ProfileSide::kFront), options.lists, options.fit);
      profile.back =
          ExtractLoops(Threshold(grid, profile.h, ProfileSide::kBack), options.lists, options.fit);
      for (const HpaLoop& loop : profile.loops) profile.area_m2 += loop.area_m2;
      profiles.push_back(std::move(profile));
    }
    return profiles;
  };
  result.profiles = profiles_of(result.grid, plain);
  if (process) {
    Tally cone_total = merge(&cone);
    ProcessHpa p;
    p.cone = *options.tool_cone;
    p.sampling = options.cone_sampling;
    p.drawn = options.samples;
    p.accepted = cone_total.accepted;
    p.index_max = cone_total.max;
    p.grid = std::move(cone_total.grid);
    p.profiles = profiles_of(p.grid, cone);
    result.process = std::move(p);
  }
  return result;
}

}  // namespace workcell::hpa
