#include "workcell/common/precondition.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "workcell/common/input_error.h"

namespace workcell {
namespace {

int Half(int even) {
  WORKCELL_CHECK(even % 2 == 0);
  return even / 2;
}

TEST(PreconditionTest, APreconditionThatHoldsPassesThrough) { EXPECT_EQ(Half(8), 4); }

TEST(PreconditionTest, ABrokenPreconditionIsALogicErrorNamingTheCondition) {
  try {
    Half(3);
    FAIL() << "no exception";
  } catch (const InputError&) {
    FAIL() << "a broken precondition is not bad input";
  } catch (const std::logic_error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("precondition failed: even % 2 == 0"), std::string::npos) << message;
    EXPECT_NE(message.find("precondition_test.cc:"), std::string::npos) << message;
  }
}

}  // namespace
}  // namespace workcell
