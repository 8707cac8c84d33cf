#include "ilc/model/manipulator.hpp"

namespace ilc {

void Manipulator::regressor_partials(const Vec&, const Vec&, const Vec&, const Vec&, const Vec&,
                                     Mat&, Mat&, Mat&, Mat&) const {
  throw InputError("model '" + name() +
                   "' gives no regressor partials, which output-error identification needs");
}

}  // namespace ilc
