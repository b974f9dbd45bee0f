#include "label_layout.h"

#include <algorithm>
#include <limits>

namespace workcell::io {

double TextBox::Overlap(const TextBox& other) const {
  const double w = std::min(x1, other.x1) - std::max(x0, other.x0);
  const double h = std::min(y1, other.y1) - std::max(y0, other.y0);
  return w > 0.0 && h > 0.0 ? w * h : 0.0;
}

double TextWidth(const std::string& text, double size) { return 0.56 * size * text.size(); }

TextBox BoxOf(const std::string& text, const Eigen::Vector2d& at) {
  return {at.x(), at.y() - 10.0, at.x() + TextWidth(text), at.y() + 3.0};
}

Eigen::Vector2d LabelLayout::Inside(const Eigen::Vector2d& at, double width) const {
  return {std::clamp(at.x(), x0_ + 3, std::max(x0_ + 3, x0_ + w_ - 3 - width)),
          std::clamp(at.y(), y0_ + 12, y0_ + h_ - 4)};
}

Eigen::Vector2d LabelLayout::Place(const std::string& text,
                                   const std::vector<Eigen::Vector2d>& candidates) {
  Eigen::Vector2d best = Inside(candidates.front(), TextWidth(text));
  double least = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector2d& candidate : candidates) {
    const Eigen::Vector2d at = Inside(candidate, TextWidth(text));
    const TextBox box = BoxOf(text, at);
    double overlap = 0.0;
    for (const TextBox& other : placed_) overlap += box.Overlap(other);
    if (overlap < least) {
      least = overlap;
      best = at;
    }
    if (overlap == 0.0) break;
  }
  placed_.push_back(BoxOf(text, best));
  return best;
}

}  // namespace workcell::io
