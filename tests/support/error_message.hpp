// The message of the error a call throws, for the tests that check what a refusal says.
#pragma once

#include <string>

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

}  // namespace puma::testing
