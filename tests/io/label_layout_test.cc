// Names placed without overprinting one another (io/src/figures/label_layout.cc).
#include "figures/label_layout.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace workcell::io {
namespace {

using Eigen::Vector2d;

TEST(LabelLayoutTest, ANameTakesTheFirstFreeSpotAndStaysInsideTheFrame) {
  LabelLayout layout(0, 0, 400, 300);
  const Vector2d first = layout.Place("workpiece", {{100, 100}});
  EXPECT_EQ(first, Vector2d(100, 100));
  // Its first choice is taken: the second, free, is used.
  const Vector2d second = layout.Place("fixture_stand", {{105, 102}, {100, 130}});
  EXPECT_EQ(second, Vector2d(100, 130));
  EXPECT_EQ(BoxOf("workpiece", first).Overlap(BoxOf("fixture_stand", second)), 0.0);
  // A spot past the frame's right or top edge is moved inside it.
  const Vector2d edge = layout.Place("floor", {{398, 2}});
  EXPECT_LE(edge.x() + TextWidth("floor"), 397.0 + 1e-9);
  EXPECT_GE(edge.y(), 12.0);
}

TEST(LabelLayoutTest, WhereEverySpotIsTakenTheLeastOverlapWinsAndAvoidedBoxesCount) {
  LabelLayout layout(0, 0, 400, 300);
  layout.Avoid({0, 90, 400, 110});  // a band kept clear
  // Both spots overlap the band: the one that overlaps it less is chosen.
  const Vector2d at = layout.Place("abc", {{10, 100}, {10, 118}});
  EXPECT_EQ(at, Vector2d(10, 118));
  // Several names of equal spots end up on distinct lines when given somewhere to go.
  std::vector<TextBox> boxes;
  for (int k = 0; k < 4; ++k) {
    const std::string name = "body " + std::to_string(k);
    boxes.push_back(
        BoxOf(name, layout.Place(name, {{200, 200}, {200, 186}, {200, 214}, {200, 228}})));
  }
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    for (std::size_t j = i + 1; j < boxes.size(); ++j) EXPECT_EQ(boxes[i].Overlap(boxes[j]), 0.0);
  }
}

}  // namespace
}  // namespace workcell::io
