#pragma once
// The scalar settings of a scene's `hpa:`, `process:` and `placement:` sections, each declared
// once: its key, kind, bounds, flag and one-line doc, with the field it sets. The scene reader, the
// flags of `check` and `place`, the run's settings record (the "settings" of check.json and
// placement.json, scene.placed.yaml's header) and docs/scene.md's tables all come from these
// lists (VisitHpaSettings, VisitProcessSettings, VisitPlacementSettings), in the shape of Drake's
// Serialize(Archive*). Keys with a structure of their own (hpa.file, hpa.tool_axis, hpa.tilt,
// hpa.cone_sampling, process.tool_axis, process.spin, placement.vary) are read where they are.
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>

#include "workcell/hpa/hpa.h"
#include "workcell/hpa/smoothing.h"
#include "workcell/placement/process.h"
#include "workcell/placement/scene.h"
#include "workcell/robot/performance_index.h"

namespace workcell::io {

/// What a setting holds, which says how it is read, checked, written and documented.
enum class SettingKind {
  kNumber,  ///< a number
  kLength,  ///< a length: m inside, the scene's length unit in its file, m on the command line
  kAngle,   ///< an angle: rad inside, the scene's angle unit in its file, deg in the docs
  kWhole,   ///< a whole number
  kWord,    ///< one of the words `Setting::words` lists
};

/// One setting's declaration.
struct Setting {
  std::string_view section = {};  ///< "hpa"
  std::string_view key = {};      ///< "samples"
  SettingKind kind = SettingKind::kNumber;
  /// Bounds (SI), inclusive, or exclusive below when `above` and above when `below`; infinite:
  /// none (a length is within a kilometre anyway).
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool above = false;
  bool below = false;
  /// Whether messages state `max`; false for a cap against overflow, below which the options'
  /// own IsValid states the real limit (hpa.samples: HpaOptions, with the time it takes).
  bool stated_max = true;
  std::string_view flag =
      {};  ///< the flag of check and place that sets it ("--samples"); empty: none
  std::string_view metavar = {};  ///< the flag's value in --help ("N")
  /// kWord: the words, as a message lists them ("tls or ols").
  std::string_view words = {};
  /// An hpa: setting that applies to a computed HPA only (refused beside hpa.file).
  bool computed_only = false;
  /// Recorded in the run's settings (reports, placed scene) with where its value came from.
  bool recorded = false;
  /// The default as the docs state it; empty: the default-constructed field's value.
  std::string_view default_text = {};
  /// What Expected() says, where the kind's own words would not (angles, stated in degrees).
  std::string_view expected_text = {};
  std::string_view doc = {};  ///< one line: what it sets, for --help and docs/scene.md

  /// "hpa.samples".
  std::string Name() const;
  /// What the value must be, as an error message says it after "expected ": "a whole number
  /// from 1 to 10000000000", "a length > 0", "tls or ols".
  std::string Expected() const;
  /// Whether `value` (SI) is within the bounds (and whole for kWhole).
  bool Accepts(double value) const;
};

/// A setting's enum, its words through the library's own ToString / FromString.
template <typename Enum>
struct SettingWords;
template <>
struct SettingWords<robot::PerformanceIndex> {
  static std::optional<robot::PerformanceIndex> Parse(std::string_view s) {
    return robot::PerformanceIndexFromString(s);
  }
  static std::string_view Name(robot::PerformanceIndex v) { return robot::ToString(v); }
};
template <>
struct SettingWords<hpa::LineFit> {
  static std::optional<hpa::LineFit> Parse(std::string_view s) { return hpa::LineFitFromString(s); }
  static std::string_view Name(hpa::LineFit v) { return hpa::ToString(v); }
};
template <>
struct SettingWords<hpa::ThresholdMode> {
  static std::optional<hpa::ThresholdMode> Parse(std::string_view s) {
    return hpa::ThresholdModeFromString(s);
  }
  static std::string_view Name(hpa::ThresholdMode v) { return hpa::ToString(v); }
};
template <>
struct SettingWords<placement::Objective> {
  static std::optional<placement::Objective> Parse(std::string_view s) {
    return placement::ObjectiveFromString(s);
  }
  static std::string_view Name(placement::Objective v) { return placement::ToString(v); }
};

inline constexpr Setting kHpaThreshold{
    .section = "hpa",
    .key = "threshold",
    .kind = SettingKind::kNumber,
    .flag = "--threshold",
    .metavar = "H",
    .recorded = true,
    .doc =
        "the threshold h of the HPA (Eq. 6): a fraction of index_max, or an index value with "
        "threshold_mode absolute"};
inline constexpr Setting kHpaThresholdMode{
    .section = "hpa",
    .key = "threshold_mode",
    .kind = SettingKind::kWord,
    .words = "relative or absolute",
    .computed_only = true,
    .doc = "relative: threshold is a fraction of index_max; absolute: an index value"};
inline constexpr Setting kHpaSamples{
    .section = "hpa",
    .key = "samples",
    .kind = SettingKind::kWhole,
    .min = 1,
    .max = 1e12,
    .stated_max = false,
    .flag = "--samples",
    .metavar = "N",
    .computed_only = true,
    .recorded = true,
    .doc =
        "Monte Carlo joint samples (Eq. 4), at most 10,000,000,000 (about 100 s a pass on 2 "
        "cores)"};
inline constexpr Setting kHpaCell{.section = "hpa",
                                  .key = "cell",
                                  .kind = SettingKind::kLength,
                                  .min = 0,
                                  .above = true,
                                  .flag = "--cell",
                                  .metavar = "M",
                                  .computed_only = true,
                                  .recorded = true,
                                  .doc = "the side of the (r, z) grid's square cells (Eq. 9)"};
inline constexpr Setting kHpaLists{
    .section = "hpa",
    .key = "lists",
    .kind = SettingKind::kWhole,
    .min = 1,
    .max = hpa::kMaxLists,
    .computed_only = true,
    .doc = "the point lists N_l of the boundary's smoothing (Section 2.5)"};
inline constexpr Setting kHpaSeed{
    .section = "hpa",
    .key = "seed",
    .kind = SettingKind::kWhole,
    .min = 0,
    .max = 9e15,
    .flag = "--hpa-seed",
    .metavar = "S",
    .computed_only = true,
    .recorded = true,
    .doc = "the seed of the sampling's counter-based generator (same seed, same HPA)"};
inline constexpr Setting kHpaIndex{.section = "hpa",
                                   .key = "index",
                                   .kind = SettingKind::kWord,
                                   .words = "yoshikawa, inverse_condition or min_singular",
                                   .computed_only = true,
                                   .doc = "the performance index"};
inline constexpr Setting kHpaFit{
    .section = "hpa",
    .key = "fit",
    .kind = SettingKind::kWord,
    .words = "tls or ols",
    .computed_only = true,
    .doc = "the smoothing's line fit: tls (orthogonal) or ols (Eq. 15)"};

inline constexpr Setting kPlacementMargin{
    .section = "placement",
    .key = "margin",
    .kind = SettingKind::kLength,
    .flag = "--margin",
    .metavar = "M",
    .recorded = true,
    .doc = "the least distance every path point keeps inside the HPA region"};
inline constexpr Setting kPlacementClearance{
    .section = "placement",
    .key = "clearance",
    .kind = SettingKind::kLength,
    .min = 0,
    .flag = "--clearance",
    .metavar = "M",
    .recorded = true,
    .doc = "the least distance between bodies (and between path points and obstacles)"};
inline constexpr Setting kPlacementObjective{
    .section = "placement",
    .key = "objective",
    .kind = SettingKind::kWord,
    .words = "max_margin, max_index or min_displacement",
    .default_text = "see its meaning",
    .doc =
        "what the search optimises (default: max_index where the paths give an "
        "orientation, else max_margin)"};
inline constexpr Setting kPlacementSeed{.section = "placement",
                                        .key = "seed",
                                        .kind = SettingKind::kWhole,
                                        .min = 0,
                                        .max = 9e15,
                                        .flag = "--seed",
                                        .metavar = "S",
                                        .recorded = true,
                                        .doc = "the seed of the search's global phase"};

inline constexpr double kSettingDeg = 3.14159265358979323846 / 180.0;

inline constexpr Setting kProcessTravelAngle{
    .section = "process",
    .key = "travel_angle",
    .kind = SettingKind::kAngle,
    .min = -90 * kSettingDeg,
    .max = 90 * kSettingDeg,
    .above = true,
    .below = true,
    .expected_text = "an angle between -90 and 90 deg",
    .doc =
        "the tool axis tilted in the plane of the axis and the path direction: towards the "
        "travel (push) when > 0, away from it (drag) when < 0"};
inline constexpr Setting kProcessTilt{
    .section = "process",
    .key = "tilt",
    .kind = SettingKind::kAngle,
    .min = 0,
    .max = 90 * kSettingDeg,
    .below = true,
    .expected_text = "a cone half-angle >= 0 and < 90 deg",
    .doc =
        "the half-angle of the cone about the (travel-tilted) axis the tool's z axis may "
        "lie in"};
inline constexpr Setting kProcessMinIndex{
    .section = "process",
    .key = "min_index",
    .kind = SettingKind::kNumber,
    .min = 0,
    .max = 1,
    .default_text = "hpa.threshold (relative)",
    .expected_text = "a fraction of index_max in [0, 1]",
    .doc = "the fraction of index_max every executed point must reach"};
inline constexpr Setting kProcessMaxJointStep{
    .section = "process",
    .key = "max_joint_step",
    .kind = SettingKind::kAngle,
    .min = 0,
    .max = 360 * kSettingDeg,
    .above = true,
    .expected_text = "an angle > 0 and <= 360 deg",
    .doc = "the largest move of any joint between consecutive path points"};

/// Visits the scalar settings of `hpa:` as a->Visit(setting, &field), fields being double,
/// std::int64_t, int, std::uint64_t or an enum with SettingWords, in the order docs list them.
template <typename Archive>
void VisitHpaSettings(placement::SceneHpa* h, Archive* a) {
  a->Visit(kHpaThreshold, &h->threshold);
  a->Visit(kHpaThresholdMode, &h->options.threshold_mode);
  a->Visit(kHpaSamples, &h->options.samples);
  a->Visit(kHpaCell, &h->options.cell);
  a->Visit(kHpaLists, &h->options.lists);
  a->Visit(kHpaSeed, &h->options.seed);
  a->Visit(kHpaIndex, &h->options.index);
  a->Visit(kHpaFit, &h->options.fit);
}

/// Visits the scalar settings of `process:` (and of each path, which may give its own) as
/// VisitHpaSettings does; min_index is a std::optional<double> (absent: the HPA's threshold).
template <typename Archive>
void VisitProcessSettings(placement::ProcessSettings* p, Archive* a) {
  a->Visit(kProcessTravelAngle, &p->travel_angle);
  a->Visit(kProcessTilt, &p->tilt);
  a->Visit(kProcessMinIndex, &p->min_index);
  a->Visit(kProcessMaxJointStep, &p->max_joint_step);
}

/// Visits the scalar settings of `placement:` as VisitHpaSettings does.
template <typename Archive>
void VisitPlacementSettings(placement::PlacementSettings* p, Archive* a) {
  a->Visit(kPlacementMargin, &p->margin);
  a->Visit(kPlacementClearance, &p->clearance);
  a->Visit(kPlacementObjective, &p->objective);
  a->Visit(kPlacementSeed, &p->seed);
}

namespace internal {
template <typename F>
struct SettingCaller {
  F* f;
  template <typename T>
  void Visit(const Setting& s, T*) {
    (*f)(s);
  }
};
}  // namespace internal

/// Calls f(setting) for each declared setting of `hpa:`, then (`with_placement`) of `placement:`:
/// the settings a run's overrides may name.
template <typename F>
void ForEachSetting(F&& f, bool with_placement = true) {
  placement::SceneHpa h;
  placement::PlacementSettings p;
  internal::SettingCaller<std::remove_reference_t<F>> caller{&f};
  VisitHpaSettings(&h, &caller);
  if (with_placement) VisitPlacementSettings(&p, &caller);
}

/// Calls f(setting) for each declared setting of `process:`.
template <typename F>
void ForEachProcessSetting(F&& f) {
  placement::ProcessSettings p;
  internal::SettingCaller<std::remove_reference_t<F>> caller{&f};
  VisitProcessSettings(&p, &caller);
}

/// docs/scene.md's reference tables of the three sections (Markdown: key, type, unit, default,
/// meaning), the defaults those of a default scene.
std::string SceneSettingsMarkdown();

}  // namespace workcell::io
