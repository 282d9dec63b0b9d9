// Three tiers of checks (house style 5):
//  - VOLOHM_THROW_UNLESS: bad input; throws volohm::core::InputError with the
//  message.
//  - VOLOHM_DEMAND: a broken invariant; prints and aborts, in every build.
//  - VOLOHM_ASSERT: an expensive invariant; checked in debug builds only.
#pragma once

#include <sstream>
#include <stdexcept>
#include <string>

namespace volohm::core {

// Bad input from a user: a file, a flag or an option value. The CLI maps it to
// exit code 2.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

[[noreturn]] void AbortWithMessage(const char* file, int line,
                                   const std::string& what);

}  // namespace volohm::core

// `message` is a stream expression: VOLOHM_THROW_UNLESS(x > 0, "x = " << x <<
// ", expected > 0").
#define VOLOHM_THROW_UNLESS(condition, message)                    \
  do {                                                             \
    if (!(condition)) {                                            \
      std::ostringstream volohm_check_stream;                      \
      volohm_check_stream << message;                              \
      throw ::volohm::core::InputError(volohm_check_stream.str()); \
    }                                                              \
  } while (false)

#define VOLOHM_DEMAND(condition)                                         \
  do {                                                                   \
    if (!(condition)) {                                                  \
      ::volohm::core::AbortWithMessage(__FILE__, __LINE__,               \
                                       "invariant failed: " #condition); \
    }                                                                    \
  } while (false)

#ifdef NDEBUG
#define VOLOHM_ASSERT(condition) \
  do {                           \
  } while (false)
#else
#define VOLOHM_ASSERT(condition) VOLOHM_DEMAND(condition)
#endif
