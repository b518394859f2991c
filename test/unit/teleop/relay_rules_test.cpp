#include <gtest/gtest.h>

#include <limits>

#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/teleop/relay_rules.h"

using rover_turn_assist::ConfigError;
using rover_turn_assist::teleop::RelayRule;
using rover_turn_assist::teleop::twoWayRules;
using rover_turn_assist::teleop::validateRelayRules;

TEST(RelayRules, AcceptsAValidSet)
{
  EXPECT_NO_THROW(validateRelayRules({{"a", "operator/a", 1.0}, {"operator/b", "b", 0.0}}));
}

TEST(RelayRules, RejectsEmptyNames)
{
  EXPECT_THROW(validateRelayRules({{"", "b", 0.0}}), ConfigError);
  EXPECT_THROW(validateRelayRules({{"a", "", 0.0}}), ConfigError);
}

TEST(RelayRules, RejectsSelfLoopsDuplicatesAndChains)
{
  EXPECT_THROW(validateRelayRules({{"a", "a", 0.0}}), ConfigError);
  EXPECT_THROW(validateRelayRules({{"a", "c", 0.0}, {"b", "c", 0.0}}), ConfigError);
  EXPECT_THROW(validateRelayRules({{"a", "b", 0.0}, {"b", "c", 0.0}}), ConfigError);
}

TEST(RelayRules, RejectsBadDelays)
{
  EXPECT_THROW(validateRelayRules({{"a", "b", -1.0}}), ConfigError);
  EXPECT_THROW(validateRelayRules({{"a", "b", std::numeric_limits<double>::quiet_NaN()}}), ConfigError);
}

TEST(RelayRules, ErrorNamesTheRule)
{
  try
  {
    validateRelayRules({{"x", "y", 0.0}, {"goal", "goal", 0.0}});
    FAIL() << "no exception";
  }
  catch (const ConfigError& e)
  {
    EXPECT_NE(std::string(e.what()).find("rule 1"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("goal"), std::string::npos) << e.what();
  }
}

TEST(RelayRules, TwoWayRulesPutTheOperatorSideInItsNamespace)
{
  const auto rules = twoWayRules("/operator/", {"/move_base_simple/goal"}, {"maneuver_preview"}, 5.0);
  ASSERT_EQ(rules.size(), 2u);
  EXPECT_EQ(rules[0].input, "/operator/move_base_simple/goal");
  EXPECT_EQ(rules[0].output, "/move_base_simple/goal");
  EXPECT_EQ(rules[1].input, "maneuver_preview");
  EXPECT_EQ(rules[1].output, "/operator/maneuver_preview");
  EXPECT_DOUBLE_EQ(rules[1].delay_s, 5.0);
  EXPECT_NO_THROW(validateRelayRules(rules));
}

TEST(RelayRules, TwoWayRulesNeedANamespace)
{
  EXPECT_THROW(twoWayRules("/", {"a"}, {}, 0.0), ConfigError);
  EXPECT_THROW(twoWayRules("", {"a"}, {}, 0.0), ConfigError);
}
