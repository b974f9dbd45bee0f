#pragma once
// Names in a figure's view placed so that none overprints another (cell_figure.cc).

#include <Eigen/Core>
#include <string>
#include <vector>

namespace workcell::io {

/// The box a line of text takes: from its baseline's start (x, y), TextWidth(text) wide, from
/// 10 units above the baseline to 3 below (11-unit sans-serif); SVG units, y down.
struct TextBox {
  double x0, y0, x1, y1;
  double Overlap(const TextBox& other) const;  ///< the area shared with `other`
};

/// Lays out the names of one view, inside its frame [x0, x0 + w] x [y0, y0 + h]: each name goes
/// to the first of its candidate positions (baseline starts, in the order of preference) where it
/// overlaps no name placed before it and no box kept clear (`Avoid`), moved inside the frame;
/// where every candidate overlaps, to the one that overlaps least (the first among equals).
class LabelLayout {
 public:
  LabelLayout(double x0, double y0, double w, double h) : x0_(x0), y0_(y0), w_(w), h_(h) {}

  /// Keeps `box` clear of later names (a mark, a legend inside the frame).
  void Avoid(const TextBox& box) { placed_.push_back(box); }

  /// The baseline start chosen for `text` among `candidates` (non-empty), which it then holds.
  Eigen::Vector2d Place(const std::string& text, const std::vector<Eigen::Vector2d>& candidates);

 private:
  Eigen::Vector2d Inside(const Eigen::Vector2d& at, double width) const;

  double x0_, y0_, w_, h_;
  std::vector<TextBox> placed_;
};

/// About how wide `text` is at `size` (sans-serif averages 0.56 em a character).
double TextWidth(const std::string& text, double size = 11);

/// The box of `text` with its baseline starting at `at` (11-unit text).
TextBox BoxOf(const std::string& text, const Eigen::Vector2d& at);

}  // namespace workcell::io
