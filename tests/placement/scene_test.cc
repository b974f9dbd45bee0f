#include "workcell/placement/scene.h"

#include <gtest/gtest.h>

namespace workcell::placement {
namespace {

TEST(SceneTest, VaryNamesRoundTrip) {
  for (Vary v : {Vary::kWorkpiece, Vary::kBase, Vary::kBoth}) {
    EXPECT_EQ(VaryFromString(ToString(v)), v);
  }
  EXPECT_EQ(ToString(Vary::kBoth), "both");
  EXPECT_FALSE(VaryFromString("table").has_value());
  EXPECT_FALSE(VaryFromString("").has_value());
}

TEST(SceneTest, ObjectiveNamesRoundTrip) {
  for (Objective o : {Objective::kMaxMargin, Objective::kMaxIndex, Objective::kMinDisplacement}) {
    EXPECT_EQ(ObjectiveFromString(ToString(o)), o);
  }
  EXPECT_EQ(ToString(Objective::kMinDisplacement), "min_displacement");
  EXPECT_FALSE(ObjectiveFromString("fastest").has_value());
}

TEST(SceneTest, DefaultsAreAFixedCellThatVariesTheWorkpiece) {
  const Scene dut;
  EXPECT_EQ(dut.placement.vary, Vary::kWorkpiece);
  EXPECT_EQ(dut.placement.objective, Objective::kMaxMargin);
  EXPECT_EQ(dut.footprint.kind, Shape::Kind::kNone);
  EXPECT_EQ(dut.workpiece_mesh.kind, Shape::Kind::kNone);
  EXPECT_FALSE(dut.workpiece_bounds.x.has_value());
}

}  // namespace
}  // namespace workcell::placement
