// The two kinds of failure the tools report: bad input (a scene, a file; exit 1) and bad usage
// (an unknown strategy, parameter or flag; exit 2). Messages are one line and name the place.
#pragma once

#include <stdexcept>
#include <string>

namespace cb {

struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace cb
