#pragma once

#include <stdexcept>

namespace pivot {

/// Bad input: the message names the file, the field and what is wrong ("scenes/x.json:
/// obstacles[2].box.size[0]: must be > 0, got -1"). Every stage may throw it; the app turns it
/// into a message and exit code 2.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace pivot
