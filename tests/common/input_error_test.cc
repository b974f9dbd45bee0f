#include "workcell/common/input_error.h"

#include <string>

#include <gtest/gtest.h>

namespace workcell {
namespace {

TEST(InputErrorTest, AKeyedErrorCarriesItsKeyAndDetailBesideTheMessage) {
  const InputError keyed("map_cell", "expected a cell size > 0 m, found -1");
  EXPECT_EQ(std::string(keyed.what()), "map_cell: expected a cell size > 0 m, found -1");
  EXPECT_EQ(keyed.key(), "map_cell");
  EXPECT_EQ(keyed.detail(), "expected a cell size > 0 m, found -1");
  // A message that names its input itself (a file and line) has no key to map.
  const InputError located("scene.yaml:3: robot: expected a map, found a list");
  EXPECT_EQ(std::string(located.what()), "scene.yaml:3: robot: expected a map, found a list");
  EXPECT_TRUE(located.key().empty());
  EXPECT_TRUE(located.detail().empty());
}

}  // namespace
}  // namespace workcell
