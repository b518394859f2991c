#pragma once
// The conversions' errors name what is wrong: check the exception type and a part of its text.
#include <gtest/gtest.h>

#include <string>

template <class Error, class F>
void expectErrorWith(F&& f, const std::string& part)
{
  try
  {
    f();
    ADD_FAILURE() << "accepted; expected an error with '" << part << "'";
  }
  catch (const Error& e)
  {
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
}
