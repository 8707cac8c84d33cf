#include "ilc/sim/scenario_fields.hpp"

namespace ilc::fields {

DisturbanceColumns columns_of(const DisturbanceModel& d) {
  DisturbanceColumns c;
  const auto n = static_cast<Eigen::Index>(d.joints.size());
  c.amplitude.resize(n);
  c.omega.resize(n);
  c.phase.resize(n);
  for (Eigen::Index j = 0; j < n; ++j) {
    const DisturbanceModel::Joint& J = d.joints[static_cast<size_t>(j)];
    c.amplitude[j] = J.amplitude;
    c.omega[j] = J.omega;
    c.phase[j] = J.phase;
    c.use_sin.push_back(J.use_sin);
  }
  c.bound = d.bound;
  return c;
}

DisturbanceModel model_of(const DisturbanceColumns& c) {
  DisturbanceModel d;
  for (Eigen::Index j = 0; j < c.amplitude.size(); ++j)
    d.joints.push_back({c.amplitude[j], c.omega[j], c.phase.size() ? c.phase[j] : 0.0,
                        c.use_sin[static_cast<size_t>(j)]});
  d.bound = c.bound;
  return d;
}

}  // namespace ilc::fields
