#include "ilc/model/manipulator.hpp"

namespace ilc {

void Manipulator::regressor_partials(const Vec&, const Vec&, const Vec&, const Vec&, const Vec&,
                                     Mat&, Mat&, Mat&, Mat&) const {
  throw InputError("model '" + name() +
                   "' gives no regressor partials, which output-error identification needs");
}

std::vector<std::string> Manipulator::parameter_names() const {
  std::vector<std::string> v;
  for (int j = 1; j <= num_params(); ++j) v.push_back("theta" + std::to_string(j));
  return v;
}

void Manipulator::dynamics(const Vec& q, const Vec& dq, const Vec& v, const Vec& dv, Mat& M,
                           Vec& cdq, Vec& G, Mat& W) const {
  thread_local Mat C;
  C.resize(dof(), dof());  // a no-op once the size is right
  mass(q, M);
  coriolis(q, dq, C);
  cdq.noalias() = C * dq;
  gravity(q, G);
  regressor(q, dq, v, dv, W);
}

}  // namespace ilc
