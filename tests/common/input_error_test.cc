#include "workcell/common/input_error.h"

#include <gtest/gtest.h>

#include <string>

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

TEST(InputErrorTest, AnErrorInAFileCarriesTheFileLineAndKey) {
  const InputError at("scene.yaml", 14, "obstacles[0].name", "expected a non-empty name, found ''");
  EXPECT_EQ(std::string(at.what()),
            "scene.yaml:14: obstacles[0].name: expected a non-empty name, found ''");
  EXPECT_EQ(at.file(), "scene.yaml");
  EXPECT_EQ(at.line(), 14);
  EXPECT_EQ(at.key(), "obstacles[0].name");
  EXPECT_EQ(at.detail(), "expected a non-empty name, found ''");
  // Line and key unknown: the file alone.
  EXPECT_EQ(std::string(InputError("part.obj", 0, "", "empty mesh").what()),
            "part.obj: empty mesh");
}

}  // namespace
}  // namespace workcell
