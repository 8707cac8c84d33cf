// A user's own arm model through every part of the toolkit: simulation (core), Theorem 1's
// check (verify), a tuning candidate (tuner) and identification (identify).
//
// BorrowedArm stands for a model from another dynamics library (Pinocchio, RBDL, a vendor's
// SDK): the toolkit sees it only through the Manipulator interface. Here it forwards to the
// toolkit's own planar arm, so every result must equal the built-in arm's bit for bit; any
// difference would mean an algorithm depends on which model it runs, not only on what the model
// computes. The program prints the figures and exits 1 on the first difference.
//
// Built in the tree (CTest example.custom_arm) and against the installed package
// (tests/package), where it links ilc::core, ilc::verify, ilc::tuner, ilc::identify and
// ilc::front (for the paper scenario).
#include <atomic>
#include <cstdio>
#include <memory>
#include <string>

#include "ilc/front/scenario_file.hpp"
#include "ilc/identify/identify.hpp"
#include "ilc/ilc.hpp"
#include "ilc/tuner/candidate.hpp"
#include "ilc/verify/verify.hpp"

namespace {

class BorrowedArm final : public ilc::Manipulator {
 public:
  explicit BorrowedArm(const ilc::Planar2LinkParams& p) : other_(p) {}

  std::string name() const override { return "borrowed 2-link arm"; }
  int dof() const override { return other_.dof(); }
  int num_params() const override { return other_.num_params(); }
  ilc::Vec theta() const override { return other_.theta(); }
  std::vector<std::string> parameter_names() const override { return other_.parameter_names(); }
  void mass(const ilc::Vec& q, ilc::Mat& M) const override { ++calls; other_.mass(q, M); }
  void mass_dot(const ilc::Vec& q, const ilc::Vec& dq, ilc::Mat& Md) const override { other_.mass_dot(q, dq, Md); }
  void coriolis(const ilc::Vec& q, const ilc::Vec& dq, ilc::Mat& C) const override { other_.coriolis(q, dq, C); }
  void gravity(const ilc::Vec& q, ilc::Vec& G) const override { ++calls; other_.gravity(q, G); }
  void regressor(const ilc::Vec& q, const ilc::Vec& dq, const ilc::Vec& v, const ilc::Vec& dv,
                 ilc::Mat& W) const override {
    ++calls;
    other_.regressor(q, dq, v, dv, W);
  }
  void regressor_partials(const ilc::Vec& q, const ilc::Vec& dq, const ilc::Vec& v, const ilc::Vec& dv,
                          const ilc::Vec& theta, ilc::Mat& Yq, ilc::Mat& Ydq, ilc::Mat& Yv,
                          ilc::Mat& Ydv) const override {
    ++calls;
    other_.regressor_partials(q, dq, v, dv, theta, Yq, Ydq, Yv, Ydv);
  }
  void dynamics(const ilc::Vec& q, const ilc::Vec& dq, const ilc::Vec& v, const ilc::Vec& dv, ilc::Mat& M,
                ilc::Vec& cdq, ilc::Vec& G, ilc::Mat& W) const override {
    ++calls;
    other_.dynamics(q, dq, v, dv, M, cdq, G, W);
  }

  // Calls into the model: a part that ran the built-in arm instead would leave it unchanged.
  mutable std::atomic<long> calls{0};

 private:
  ilc::Planar2Link other_;  // "the other library"
};

int failures = 0;

void used(const char* part, const BorrowedArm& arm, long before) {
  const long calls = arm.calls - before;
  std::printf("%-44s %ld calls into the custom model%s\n", part, calls, calls > 0 ? "" : ": NOT USED");
  failures += calls == 0;
}

void same(const char* what, double built_in, double custom) {
  const bool ok = built_in == custom || (built_in != built_in && custom != custom);  // NaN == NaN here
  std::printf("%-44s built-in %.17g  custom %.17g  %s\n", what, built_in, custom, ok ? "same" : "DIFFERENT");
  failures += !ok;
}

}  // namespace

int main() {
  const ilc::ScenarioFile paper = ilc::paper_scenario_file();  // the tuner's and identifier's specs too
  ilc::Scenario built_in = paper.scenario;
  built_in.iterations = 3;
  built_in.store.clear();  // the last two iterations
  ilc::Scenario custom = built_in;
  const auto arm = std::make_shared<BorrowedArm>(built_in.arm.planar_2link);
  custom.arm = ilc::custom_arm(arm);
  ilc::validate(custom);

  // core: both schemes, every iteration.
  long before = arm->calls;
  for (const ilc::Scheme scheme : {ilc::Scheme::kErrorTracking, ilc::Scheme::kInitialRectifying}) {
    const auto a = ilc::run_scheme(built_in, scheme, ilc::scenario_draws(built_in));
    const auto b = ilc::run_scheme(custom, scheme, ilc::scenario_draws(custom));
    for (size_t k = 0; k < a.records.size(); ++k) {
      const std::string at = ilc::to_string(scheme) + " k = " + std::to_string(k);
      same((at + ": J").c_str(), a.records[k].J, b.records[k].J);
      same((at + ": max|tau_2|").c_str(), a.records[k].max_abs_tau[1], b.records[k].max_abs_tau[1]);
    }
  }

  used("core", *arm, before);

  // verify: every claim's margin.
  before = arm->calls;
  ilc::verify::Options vo;
  vo.property_points = 200;
  const ilc::verify::Report va = ilc::verify::run(built_in, vo), vb = ilc::verify::run(custom, vo);
  for (size_t c = 0; c < va.claims.size(); ++c) same(("verify " + va.claims[c].id).c_str(), va.claims[c].margin, vb.claims[c].margin);

  used("verify", *arm, before);

  // tuner: one candidate on two draws.
  before = arm->calls;
  const ilc::tuner::DrawSet draws{built_in.seed, 2, true};
  same("tuner candidate objective", ilc::tuner::evaluate_candidate(built_in, paper.tuning, draws, 1, false).objective,
       ilc::tuner::evaluate_candidate(custom, paper.tuning, draws, 1, false).objective);

  used("tuner", *arm, before);

  // identify: least squares and output error on synthetic data of each arm.
  before = arm->calls;
  ilc::identify::IdentifyOptions io;
  io.compare = false;
  const auto ia = ilc::identify::identify(built_in, paper.identification, io);
  const auto ib = ilc::identify::identify(custom, paper.identification, io);
  used("identify", *arm, before);
  for (size_t e = 0; e < ia.estimates.size(); ++e)
    for (Eigen::Index i = 0; i < ia.estimates[e].theta.size(); ++i)
      same(("identify " + ia.estimates[e].method + " theta_" + std::to_string(i + 1)).c_str(),
           ia.estimates[e].theta[i], ib.estimates[e].theta[i]);

  std::printf("%s\n", failures ? "the custom arm's results differ from the built-in arm's"
                               : "the custom arm's results equal the built-in arm's in every part");
  return failures ? 1 : 0;
}
