// Candidate evaluations per second of `ilc tune` on the paper scenario (tuning.draws draws of
// 21 iterations each), with 1 and 2 threads, at the paper's gains and at tuned gains; median,
// min and max of R evaluations each, and the 2-thread speed-up measured in the same run.
//   build/bench/bench_tune [R=5] [tuned.yaml]   (tuned.yaml: an `ilc tune` output; its gains and rtol)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "ilc/front/scenario_file.hpp"
#include "ilc/tuner/candidate.hpp"

#include "median.hpp"

using namespace ilc;

int main(int argc, char** argv) {
  const int R = argc > 1 ? std::max(1, std::atoi(argv[1])) : 5;
  const ScenarioFile paper = paper_scenario_file();
  const tuner::TuningSpec& spec = paper.tuning;
  std::vector<std::pair<std::string, Scenario>> cases{{"paper gains", paper.scenario}};
  if (argc > 2) {
    try {
      const Scenario t = load_scenario_file(argv[2]).scenario;
      Scenario p = paper.scenario;
      p.controller = t.controller;
      p.solver = t.solver;
      cases.emplace_back("tuned gains (" + std::string(argv[2]) + ")", p);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "bench_tune: %s\n", e.what());
      return 2;
    }
  }
  std::printf("candidate evaluations of the paper scenario: %d draws x %d iterations each, %d evaluations per row\n",
              spec.draws, cases[0].second.iterations, R);
  std::printf("%-44s %7s %8s %10s %10s %10s %8s\n", "gains", "threads", "rtol", "median s", "min s", "max s",
              "eval/s");
  for (const auto& [name, s] : cases) {
    const tuner::DrawSet set{s.seed, spec.draws, true};
    double med1 = 0;
    for (int threads : {1, 2}) {
      std::vector<double> t;
      for (int r = 0; r < R; ++r) {
        const auto a = std::chrono::steady_clock::now();
        const tuner::CandidateResult c = tuner::evaluate_candidate(s, spec, set, threads, false);
        t.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count());
        if (c.status == tuner::CandidateResult::Status::kFailed) {
          std::fprintf(stderr, "bench_tune: %s failed: %s\n", name.c_str(), c.reason.c_str());
          return 1;
        }
      }
      const double m = median(t);
      if (threads == 1) med1 = m;
      std::printf("%-44s %7d %8.0e %10.3f %10.3f %10.3f %8.2f%s\n", name.substr(0, 44).c_str(), threads,
                  s.solver.rtol, m, *std::min_element(t.begin(), t.end()), *std::max_element(t.begin(), t.end()),
                  1.0 / m, threads == 2 ? ("   speed-up " + std::to_string(med1 / m).substr(0, 4)).c_str() : "");
    }
  }
  return 0;
}
