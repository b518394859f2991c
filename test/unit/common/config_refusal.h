#pragma once
// A node's configuration checked without a master: validate() accepts it, or refuses it with one
// line that names the parameter the way the user wrote it ("~port").
#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <vector>

#include "rover_turn_assist/common/errors.h"

namespace rover_turn_assist::test
{
/// What validate() says against the config; "" when it accepts it.
template <class Config>
std::string refusal(const Config& config)
{
  try
  {
    config.validate();
  }
  catch (const ConfigError& e)
  {
    return e.what();
  }
  return "";
}

/// validate() refuses the config with one line containing name.
template <class Config>
::testing::AssertionResult refusedNaming(const Config& config, const std::string& name)
{
  const std::string why = refusal(config);
  if (why.empty())
    return ::testing::AssertionFailure() << "accepted; expected a refusal naming " << name;
  if (why.find(name) == std::string::npos)
    return ::testing::AssertionFailure() << "'" << why << "' does not name " << name;
  if (why.find('\n') != std::string::npos)
    return ::testing::AssertionFailure() << "'" << why << "' is more than one line";
  return ::testing::AssertionSuccess();
}

/// One bad value: the parameter that must be named, and how to set the value.
template <class Config>
struct BadValue
{
  std::string name;
  std::function<void(Config&)> set;
};

/// Each bad value, set alone on a copy of valid, is refused with one line naming its parameter.
template <class Config>
void expectEachRefused(const Config& valid, const std::vector<BadValue<Config>>& bad_values)
{
  for (const auto& bad : bad_values)
  {
    Config config = valid;
    bad.set(config);
    EXPECT_TRUE(refusedNaming(config, bad.name));
  }
}
}  // namespace rover_turn_assist::test
