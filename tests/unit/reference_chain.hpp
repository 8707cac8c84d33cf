// An independent reference for SerialChain, test-only: the energy-based implementation the
// library had before its recursive algorithms. M is a sum over links of Jacobian products, G the
// gradient of the potential energy, C the Christoffel form from dM/dq by automatic
// differentiation, and the standard regressor column by column from unit parameter vectors.
// Slow (O(n^5)) but shares no code with lib/src/model/serial_chain.cpp.
#pragma once

#include "ilc/core/types.hpp"
#include "ilc/model/urdf_chain.hpp"

namespace ilc_test {

class ReferenceChain {
 public:
  explicit ReferenceChain(const ilc::ChainSpec& spec);
  int dof() const { return n_; }
  void mass(const ilc::Vec& q, ilc::Mat& M) const;
  void coriolis(const ilc::Vec& q, const ilc::Vec& dq, ilc::Mat& C) const;
  void gravity(const ilc::Vec& q, ilc::Vec& G) const;
  // In the ten standard parameters per link of serial_chain.hpp (n x 10 n).
  void regressor(const ilc::Vec& q, const ilc::Vec& dq, const ilc::Vec& v, const ilc::Vec& dv,
                 ilc::Mat& W) const;

 private:
  ilc::ChainSpec spec_;
  int n_;
};

}  // namespace ilc_test
