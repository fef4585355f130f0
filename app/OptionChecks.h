#pragma once

#include <CLI/CLI.hpp>

namespace pivot::app {

/// Checks of command-line values, stricter than CLI11's: NaN and infinities are refused (CLI11's
/// ranges let NaN through, as every comparison with it is false), a negative count is not
/// wrapped into a huge unsigned one, and a message never repeats hundreds of digits back.

/// A finite number in [lo, hi].
CLI::Validator numberIn(double lo, double hi);
/// A finite number > 0 and at most `most`.
CLI::Validator positiveUpTo(double most);
/// A whole number in [lo, hi], written in digits (an optional leading '-' only when lo < 0).
CLI::Validator integerIn(long long lo, unsigned long long hi);

}  // namespace pivot::app
