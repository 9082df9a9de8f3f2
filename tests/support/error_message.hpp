// The message of the error a call throws, for the tests that check what a refusal says.
#pragma once

#include <string>

#include <gtest/gtest.h>

namespace puma::testing {

// What `call()` throws as `Error` (its what()), "" when it returns; another exception passes.
template <class Error, class Call>
std::string error_message(Call&& call) {
  try {
    call();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

// Success when `call()` throws `Error` with a message naming `field` (a bad-parameter check).
template <class Error, class Call>
::testing::AssertionResult throws_naming(Call&& call, const std::string& field) {
  const std::string message = error_message<Error>(call);
  if (message.find(field) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "bad " << field << ": '" << message << "'";
}

}  // namespace puma::testing
