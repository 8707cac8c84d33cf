#include "ilc/core/types.hpp"

namespace ilc {

void check_size(const std::string& what, Eigen::Index got, Eigen::Index expected) {
  if (got != expected)
    throw InputError(what + ": expected " + std::to_string(expected) + " entries, got " +
                     std::to_string(got));
}

}  // namespace ilc
