/// @file
/// Argument checks of the public algorithms (like Pinocchio's PINOCCHIO_CHECK_ARGUMENT_SIZE):
/// a wrong vector or matrix size throws rnsim::ArgumentError naming the function, the
/// argument, the expected and the actual size, instead of reading out of bounds.
///
/// On by default. Define RNSIM_NO_ARGUMENT_CHECKS (CMake option RNSIM_ARGUMENT_CHECKS=OFF)
/// to compile them out in builds whose inputs are known to be right.
#pragma once

#include <string>

#include "rnsim/errors.hpp"

namespace rnsim {

/// A function was called with an argument of the wrong size or an invalid value.
class ArgumentError : public Error {
 public:
  using Error::Error;
};

namespace detail {
[[noreturn]] inline void argumentSizeError(const char* function, const char* argument, long expected, long actual) {
  throw ArgumentError(std::string(function) + ": argument '" + argument + "' has size " + std::to_string(actual) +
                      ", expected " + std::to_string(expected));
}
[[noreturn]] inline void argumentIndexError(const char* function, const char* argument, long index, long count) {
  throw ArgumentError(std::string(function) + ": argument '" + argument + "' is " + std::to_string(index) +
                      ", expected 0 <= " + argument + " < " + std::to_string(count));
}
}  // namespace detail

}  // namespace rnsim

#ifdef RNSIM_NO_ARGUMENT_CHECKS
#define RNSIM_CHECK_ARGUMENT_SIZE(function, argument, actual, expected) ((void)0)
#else
/// Throws ArgumentError unless @p actual == @p expected (sizes of @p argument in @p function).
#define RNSIM_CHECK_ARGUMENT_SIZE(function, argument, actual, expected)                                   \
  do {                                                                                                    \
    const long rnsim_actual_ = static_cast<long>(actual), rnsim_expected_ = static_cast<long>(expected); \
    if (rnsim_actual_ != rnsim_expected_)                                                                 \
      ::rnsim::detail::argumentSizeError(function, argument, rnsim_expected_, rnsim_actual_);             \
  } while (false)
#endif

/// Throws ArgumentError unless 0 <= @p index < @p count (an index argument of @p function).
#define RNSIM_CHECK_INDEX(function, argument, index, count)                                             \
  do {                                                                                                  \
    const long rnsim_index_ = static_cast<long>(index), rnsim_count_ = static_cast<long>(count);        \
    if (rnsim_index_ < 0 || rnsim_index_ >= rnsim_count_)                                               \
      ::rnsim::detail::argumentIndexError(function, argument, rnsim_index_, rnsim_count_);              \
  } while (false)

/// Throws ArgumentError unless @p data was built for @p model (DataTpl(model)).
#define RNSIM_CHECK_DATA(function, model, data)                                            \
  do {                                                                                     \
    RNSIM_CHECK_ARGUMENT_SIZE(function, "data (bodies)", (data).angle.size(), (model).nb()); \
    RNSIM_CHECK_ARGUMENT_SIZE(function, "data (dofs)", (data).H.rows(), (model).nq());       \
  } while (false)
