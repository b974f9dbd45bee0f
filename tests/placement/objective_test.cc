// The objectives' table (placement/objective.h): each row's name reads back, the search
// minimises what the objective asks to maximise or minimise, and the value prints as reported.
#include "workcell/placement/objective.h"

#include <gtest/gtest.h>

#include <set>
#include <string>

namespace workcell::placement {
namespace {

TEST(ObjectiveTest, EveryRowReadsBackByNameAndInTheEnumsOrder) {
  std::set<std::string> names;
  int k = 0;
  for (const ObjectiveDef& def : Objectives()) {
    EXPECT_EQ(static_cast<int>(def.id), k++) << def.name;
    EXPECT_EQ(ToString(def.id), def.name);
    ASSERT_TRUE(ObjectiveFromString(def.name).has_value()) << def.name;
    EXPECT_EQ(*ObjectiveFromString(def.name), def.id);
    EXPECT_EQ(&ObjectiveOf(def.id), &def);
    EXPECT_FALSE(def.measures.empty()) << def.name;
    EXPECT_TRUE(names.insert(std::string(def.name)).second) << def.name;
  }
  EXPECT_FALSE(ObjectiveFromString("fastest").has_value());
}

TEST(ObjectiveTest, TheSearchMinimisesWhatEachObjectiveAsks) {
  // Better for each: a deeper margin, a higher index, a smaller displacement.
  const ObjectiveInputs worse{0.01, 0.4, 0.3}, better{0.02, 0.6, 0.1};
  for (const ObjectiveDef& def : Objectives()) {
    EXPECT_LT(def.minimised(better), def.minimised(worse)) << def.name;
  }
  const ObjectiveInputs at{0.6043, 0.838, 0.46};
  EXPECT_DOUBLE_EQ(ObjectiveOf(Objective::kMaxMargin).reported(at), 0.6043);
  EXPECT_DOUBLE_EQ(ObjectiveOf(Objective::kMaxIndex).reported(at), 0.838);
  EXPECT_DOUBLE_EQ(ObjectiveOf(Objective::kMinDisplacement).reported(at), 0.46);
  EXPECT_EQ(ObjectiveOf(Objective::kMaxMargin).Format(0.6043), "604.3 mm");
  EXPECT_EQ(ObjectiveOf(Objective::kMaxIndex).Format(0.838), "0.838 of index_max");
  EXPECT_EQ(ObjectiveOf(Objective::kMinDisplacement).Format(0.46), "0.460 m");
  // Only max_index lets the executed worst index choose among the candidates.
  for (const ObjectiveDef& def : Objectives()) {
    EXPECT_EQ(def.executed_index_decides, def.id == Objective::kMaxIndex) << def.name;
  }
}

}  // namespace
}  // namespace workcell::placement
