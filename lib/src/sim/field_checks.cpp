#include "ilc/sim/field_checks.hpp"

#include <cmath>

#include "ilc/core/text.hpp"
#include "ilc/io/csv.hpp"

namespace ilc::checks {

void fail(const std::string& field, double value, const std::string& rule) {
  std::string v;
  append_number(v, value);  // shortest exact text (to_chars): 7e-04, not 0.00069999999999999999
  throw InputError("scenario: " + field + " = " + v + ": " + rule);
}

void finite(const std::string& field, double v) {
  if (!std::isfinite(v)) fail(field, v, "must be a finite number");
}

void positive(const std::string& field, double v) {
  finite(field, v);
  if (!(v > 0)) fail(field, v, "must be > 0");
}

void length(const std::string& field, Eigen::Index got, int n, const std::string& what) {
  if (got != n)
    throw InputError("scenario: " + field + " has " + std::to_string(got) + " entries: must have " +
                     what + " (" + std::to_string(n) + ")");
}

}  // namespace ilc::checks
