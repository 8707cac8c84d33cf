#include "ilc/identify/identify.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <glog/logging.h>

#include <mutex>
#include <nlohmann/json.hpp>

#include "ilc/identify/synthetic.hpp"
#include "ilc/io/atomic_file.hpp"
#include "ilc/io/csv.hpp"
#include "ilc/io/plots.hpp"
#include "ilc/io/results.hpp"

namespace ilc::identify {

std::uint64_t validation_seed(std::uint64_t seed) {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ull;  // splitmix64: far from seed + 1, the next run's
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return (z ^ (z >> 31)) >> 11;  // 53 bits: a seed the command line can give back
}

namespace {

// Only ilc identify writes this file: an earlier identification folder may be replaced, a
// verify report's (report.json too) may not.
constexpr const char* kMarker = "estimates.csv";

using json = nlohmann::json;

// The scenario's identification section, with its per-joint defaults filled in.
ExcitationSpec excitation_spec(const IdentificationSpec& I, int n, std::uint64_t seed) {
  ExcitationSpec e;
  e.harmonics = I.harmonics;
  e.period = I.period;
  e.q_min = I.q_min.size() ? I.q_min : Vec::Constant(n, -1.5);
  e.q_max = I.q_max.size() ? I.q_max : Vec::Constant(n, 1.5);
  e.dq_max = I.dq_max.size() ? I.dq_max : Vec::Constant(n, 3.0);
  e.max_evaluations = I.design_evals;
  e.seed = seed;
  return e;
}

SyntheticSpec synthetic_spec(const IdentificationSpec& I, int n, double q_noise, double tau_noise,
                             std::uint64_t seed) {
  SyntheticSpec s;
  s.pd.kp = I.kp.size() ? I.kp : Vec::Constant(n, 400.0);
  s.pd.kd = I.kd.size() ? I.kd : Vec::Constant(n, 40.0);
  s.sample_step = I.sample_step;
  s.duration = I.duration;
  s.q_noise = q_noise;
  s.tau_noise = tau_noise;
  s.seed = seed;
  return s;
}

Measurement slice(const Measurement& m, int first, int count) {
  Measurement r;
  r.t.assign(m.t.begin() + first, m.t.begin() + first + count);
  r.q = m.q.middleRows(first, count);
  r.tau = m.tau.middleRows(first, count);
  if (m.dq.size() > 0) r.dq = m.dq.middleRows(first, count);
  return r;
}

double sample_step(const Measurement& m) { return (m.t.back() - m.t.front()) / (m.samples() - 1); }

// RMS of W(q, q', q', q'') theta - tau over the noiseless truth (interior samples as for the
// measured figure, so the two are comparable).
Vec truth_rmse(const Manipulator& arm, const Measurement& truth, const Mat& ddq, const Vec& theta, int trim) {
  const int n = arm.dof();
  Mat W(n, arm.num_params());
  Vec sum = Vec::Zero(n);
  int count = 0;
  for (int i = trim; i < truth.samples() - trim; ++i, ++count) {
    arm.regressor(truth.q.row(i).transpose(), truth.dq.row(i).transpose(), truth.dq.row(i).transpose(),
                  ddq.row(i).transpose(), W);
    sum += (W * theta - truth.tau.row(i).transpose()).cwiseAbs2();
  }
  return (sum / std::max(count, 1)).cwiseSqrt();
}

double median_seconds(const std::function<void()>& f, int runs) {
  std::vector<double> t;
  for (int r = 0; r < runs; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    t.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

json vec_json(const Vec& v) { return std::vector<double>(v.data(), v.data() + v.size()); }

std::string num(double v) {
  std::string s;
  append_number(s, v);
  return s;
}

}  // namespace

void IdentifyOptions::validate() const {
  if (method != "least-squares" && method != "output-error" && method != "both")
    throw InputError("--method: expected least-squares, output-error or both, got '" + method + "'");
  if (q_noise && (!(*q_noise >= 0.0) || !std::isfinite(*q_noise))) throw InputError("--noise: must be >= 0 and finite");
  if (tau_noise && (!(*tau_noise >= 0.0) || !std::isfinite(*tau_noise)))
    throw InputError("--torque-noise: must be >= 0 and finite");
  if (!data.empty() && (q_noise || tau_noise))
    throw InputError("--noise and --torque-noise: only for synthetic data, not with --data");
  if (cutoff_hz && (!(*cutoff_hz > 0.0) || !std::isfinite(*cutoff_hz)))
    throw InputError("--cutoff: must be a positive frequency in Hz");
  if (ilc_draws < 1 || ilc_draws > 10000) throw InputError("--ilc-draws: must be in 1..10000, got " + std::to_string(ilc_draws));
  LeastSquaresOptions lo;
  lo.loss = loss;
  lo.loss_scale = loss_scale;
  lo.validate();
}

IdentifyResult identify(const Scenario& s, const IdentifyOptions& o, const std::string& out) {
  o.validate();
  static std::once_flag glog_once;  // Ceres logs through glog: errors only, to stderr, unless the
  std::call_once(glog_once, [] {     // host program set glog up itself
    if (google::IsGoogleLoggingInitialized()) return;
    FLAGS_logtostderr = true;
    FLAGS_minloglevel = 2;
    google::InitGoogleLogging("ilc");
  });
  if (o.compare && o.ilc_draws > 1 && !s.draws.empty())
    throw InputError("--ilc-draws: the scenario gives its random numbers explicitly (run.draws): use --ilc-draws 1");
  check_output_folder(out, kMarker);
  const std::shared_ptr<const Manipulator> arm_ptr = make_arm(s.arm);
  const Manipulator& arm = *arm_ptr;
  const int n = arm.dof(), m = arm.num_params();
  IdentifyResult res;

  // Data: fit record and validation record.
  Measurement fit, val;
  std::optional<SyntheticData> syn, syn_val;
  double syn_q_noise = NAN, syn_tau_noise = NAN;
  FilterOptions filter;
  OutputErrorOptions oe;
  if (o.data.empty()) {
    std::fprintf(stderr, "ilc identify: designing the excitation (seed %llu)...\n",
                 static_cast<unsigned long long>(o.seed));
    const IdentificationSpec& I = s.identification;
    const double qn = o.q_noise.value_or(I.q_noise), tn = o.tau_noise.value_or(I.tau_noise);
    syn_q_noise = qn;
    syn_tau_noise = tn;
    ExcitationSpec es = excitation_spec(I, n, o.seed);
    res.excitation = design_excitation(arm, es);
    es.seed = validation_seed(o.seed);
    const ExcitationDesign val_design = design_excitation(arm, es);
    const SyntheticSpec ss = synthetic_spec(I, n, qn, tn, o.seed);
    syn = simulate_excitation(arm, arm.theta(), res.excitation->excitation, ss);
    syn_val = simulate_excitation(arm, arm.theta(), val_design.excitation, synthetic_spec(I, n, qn, tn, validation_seed(o.seed)));
    fit = syn->measured;
    val = syn_val->measured;
    res.truth = arm.theta();
    filter.cutoff_hz = o.cutoff_hz.value_or(I.cutoff_hz > 0 ? I.cutoff_hz : 10.0 * es.harmonics / es.period);
    oe.pd = ss.pd;
    oe.reference = tracking(res.excitation->excitation);
    oe.x0 = syn->x0;
  } else {
    const Measurement all = read_measurement_csv(o.data, n);
    // The last quarter validates; the rest is fitted.
    const int nv = all.samples() / 4, nf = all.samples() - nv;
    if (nv < kMinSamples)
      throw InputError(o.data + ": " + std::to_string(all.samples()) + " samples; the validation quarter needs at least " +
                       std::to_string(kMinSamples) + ", so the log needs " + std::to_string(4 * kMinSamples));
    fit = slice(all, 0, nf);
    val = slice(all, nf, nv);
    filter.cutoff_hz = o.cutoff_hz.value_or(s.identification.cutoff_hz > 0 ? s.identification.cutoff_hz : 20.0);
    oe.segment_seconds = s.identification.segment_seconds;
  }
  filter.order = s.identification.filter_order;
  oe.filter = filter;
  if (o.cutoff_hz && !(*o.cutoff_hz < 0.5 / sample_step(fit)))
    throw InputError("--cutoff " + num(*o.cutoff_hz) + ": must be below the record's Nyquist frequency, " +
                     num(0.5 / sample_step(fit)) + " Hz (sample step " + num(sample_step(fit)) + " s)");
  // Least squares and the validation RMSE drop trimmed_samples at each end of their records.
  for (const auto& [what, rec] : {std::pair{"fitted", &fit}, {"validation", &val}}) {
    const int trim = trimmed_samples(filter, sample_step(*rec)), need = 2 * trim + kMinSamples;
    if (rec->samples() < need)
      throw InputError((o.data.empty() ? std::string("synthetic data") : o.data) + ": the " + what + " record has " +
                       std::to_string(rec->samples()) + " samples; at a " + num(filter.cutoff_hz) +
                       " Hz cutoff the filter's ends drop " + std::to_string(trim) + " at each end, so it needs " +
                       std::to_string(need) + (o.data.empty() ? "" : " (the log: " + std::to_string(4 * need) +
                       ", a quarter validates)") + ", or a higher --cutoff");
  }

  LeastSquaresOptions lo;
  lo.filter = filter;
  lo.loss = o.loss;
  lo.loss_scale = o.loss_scale;
  std::fprintf(stderr, "ilc identify: least squares on %d samples...\n", fit.samples());
  const Estimate ls = least_squares(arm, fit, lo, Vec::Zero(m));
  // Refuse data that do not excite theta: the estimates would be arbitrary. 1e8 lets noise of
  // 1e-8 of the torque move theta by 100%.
  if (!(ls.jacobian_condition < 1e8))
    throw InputError((o.data.empty() ? std::string("synthetic data") : o.data) +
                     ": the record does not excite every parameter: the regressor stacked over its samples has "
                     "condition number " + num(ls.jacobian_condition) + " (limit 1e8)");
  if (o.method != "output-error") res.estimates.push_back(ls);
  if (o.method != "least-squares") {
    std::fprintf(stderr, "ilc identify: output error from the least-squares estimate%s...\n",
                 oe.segment_seconds > 0 ? " (multiple shooting)" : "");
    res.estimates.push_back(output_error(arm, fit, oe, ls.theta));
    // The cost of sensitivities: one simulation of the first segment (the whole record in closed
    // loop) without and with them, at the least-squares theta (output error's may have failed).
    const auto seg = segments_of(fit, oe.segment_seconds).front();
    const Vec x0 = oe.x0.size() > 0 && oe.segment_seconds == 0
                       ? oe.x0
                       : Vec((Vec(2 * n) << estimate_kinematics(fit, filter).q.row(0).transpose(),
                              estimate_kinematics(fit, filter).dq.row(0).transpose()).finished());
    try {
      Mat dt, dx;
      res.seconds_without_sensitivities =
          median_seconds([&] { simulate_segment(arm, fit, oe, ls.theta, x0, seg.first, seg.second, nullptr, nullptr); }, 5);
      res.seconds_with_sensitivities = median_seconds([&] {
        simulate_segment(arm, fit, oe, ls.theta, x0, seg.first, seg.second, &dt, oe.segment_seconds > 0 ? &dx : nullptr);
      }, 5);
      res.sensitivity_parameters = m + (oe.segment_seconds > 0 ? 2 * n : 0);
    } catch (const SolverError&) {
      res.seconds_without_sensitivities = res.seconds_with_sensitivities = NAN;
    }
  }
  const int trim = trimmed_samples(filter, sample_step(val));
  for (const Estimate& e : res.estimates) {
    res.validation_rmse.push_back(torque_rmse(arm, val, filter, e.theta));
    if (syn_val) res.validation_rmse_truth.push_back(truth_rmse(arm, syn_val->truth, syn_val->ddq, e.theta, trim));
  }

  std::optional<Comparison> cmp;
  if (o.compare) {
    std::fprintf(stderr, "ilc identify: the error-tracking ILC from theta = 0 and warm-started, %d sequence%s of draws...\n",
                 o.ilc_draws, o.ilc_draws > 1 ? "s" : "");
    RunOptions ro;
    ro.quadratures = false;
    // From the last converged estimate (output error's, unless it failed).
    const Estimate* from = &ls;
    for (const Estimate& e : res.estimates)
      if (e.converged) from = &e;
    cmp = compare_warm_start(s, from->theta, from->method, o.ilc_draws, ro);
    res.comparison = cmp->median;
    res.comparison_runs = cmp;
  }

  // Outputs, staged.
  StagedDirectory staged(out, kMarker);
  const std::filesystem::path dir = staged.path();
  write_measurement_csv((dir / "data.csv").string(), fit);
  write_measurement_csv((dir / "validation_data.csv").string(), val);
  {  // the fitted residuals: least squares' filtered torque minus W theta (interior samples, else
     // empty), output error's simulated minus measured q
    const int fit_trim = trimmed_samples(filter, sample_step(fit));
    const Kinematics k = estimate_kinematics(fit, filter);
    const Mat tau = filtered_torque(fit, filter);
    std::vector<Mat> q_sim;
    for (const Estimate& e : res.estimates)
      if (e.method == "output-error") {
        try {
          q_sim.push_back(simulate_output(arm, fit, oe, e.theta, e.segment_states));
        } catch (const SolverError&) {  // a failed estimate: its residuals stay empty
          q_sim.push_back(Mat::Constant(fit.samples(), n, NAN));
        }
      }
    std::string csv = "t";
    for (const Estimate& e : res.estimates)
      for (int j = 1; j <= n; ++j)
        csv += e.method == "least-squares" ? ",tau_residual_" + std::to_string(j) : ",q_residual_" + std::to_string(j);
    csv += "\n";
    Mat W(n, m);
    for (int i = 0; i < fit.samples(); ++i) {
      csv += num(fit.t[static_cast<size_t>(i)]);
      const bool interior = i >= fit_trim && i < fit.samples() - fit_trim;
      if (interior)
        arm.regressor(k.q.row(i).transpose(), k.dq.row(i).transpose(), k.dq.row(i).transpose(), k.ddq.row(i).transpose(), W);
      size_t oe_index = 0;
      for (const Estimate& e : res.estimates) {
        if (e.method == "least-squares") {
          const Vec r = interior ? Vec(tau.row(i).transpose() - W * e.theta) : Vec();
          for (int j = 0; j < n; ++j) csv += interior ? "," + num(r[j]) : std::string(",");
        } else {
          const Mat& qs = q_sim[oe_index++];
          for (int j = 0; j < n; ++j) csv += "," + num(qs(i, j) - fit.q(i, j));
        }
      }
      csv += "\n";
    }
    write_file_atomic((dir / "residuals.csv").string(), csv);
  }
  {
    std::string csv = "method,parameter,estimate,std_error,truth,relative_error\n";
    for (const Estimate& e : res.estimates)
      for (int i = 0; i < m; ++i) {
        csv += e.method + ",theta" + std::to_string(i + 1) + "," + num(e.theta[i]) + "," + num(e.std_error[i]) + ",";
        csv += res.truth ? num((*res.truth)[i]) + "," + num(e.theta[i] / (*res.truth)[i] - 1.0) : std::string(",");
        csv += "\n";
      }
    write_file_atomic((dir / "estimates.csv").string(), csv);
  }
  std::string vdata;  // the same table, space-separated, for gnuplot
  {  // validation torque: measured (filtered) and predicted by each estimate
    const Kinematics k = estimate_kinematics(val, filter);
    const Mat tau = filtered_torque(val, filter);
    std::string csv = "t";
    for (int j = 1; j <= n; ++j) csv += ",tau_measured_" + std::to_string(j);
    for (const Estimate& e : res.estimates)
      for (int j = 1; j <= n; ++j) csv += ",tau_" + e.method + "_" + std::to_string(j);
    csv += "\n";
    Mat W(n, m);
    for (int i = trim; i < val.samples() - trim; ++i) {
      csv += num(val.t[static_cast<size_t>(i)]);
      for (int j = 0; j < n; ++j) csv += "," + num(tau(i, j));
      arm.regressor(k.q.row(i).transpose(), k.dq.row(i).transpose(), k.dq.row(i).transpose(), k.ddq.row(i).transpose(), W);
      for (const Estimate& e : res.estimates) {
        const Vec p = W * e.theta;
        for (int j = 0; j < n; ++j) csv += "," + num(p[j]);
      }
      csv += "\n";
    }
    vdata = csv.substr(csv.find('\n') + 1);
    std::replace(vdata.begin(), vdata.end(), ',', ' ');
    write_file_atomic((dir / "validation_torque.csv").string(), csv);
  }
  json rep;
  rep["command_line"] = o.command_line;
  rep["data"] = o.data.empty() ? json("synthetic") : json(o.data);
  rep["seed"] = o.seed;
  rep["seeds"] = {{"excitation", o.seed}, {"noise", o.seed}, {"validation_excitation", validation_seed(o.seed)},
                  {"validation_noise", validation_seed(o.seed)}, {"ilc_draws_first", s.seed}};
  rep["output_error"] = {{"loop", oe.pd.kp.size() > 0 ? "closed (PD law of the synthetic experiment)" : "open (measured torque)"},
                         {"segment_seconds", oe.segment_seconds}, {"rtol", oe.solver.rtol}, {"atol", oe.solver.atol}};
  rep["filter"] = {{"cutoff_hz", filter.cutoff_hz}, {"order", filter.order}, {"trimmed_samples_each_end", trim}};
  rep["samples"] = {{"fit", fit.samples()}, {"validation", val.samples()}, {"step", sample_step(fit)}};
  if (syn) {
    const ExcitationDesign& d = *res.excitation;
    rep["synthetic"] = {{"q_noise", syn_q_noise}, {"tau_noise", syn_tau_noise}, {"sample_step", s.identification.sample_step},
                        {"q_min", vec_json(excitation_spec(s.identification, n, 0).q_min)},
                        {"q_max", vec_json(excitation_spec(s.identification, n, 0).q_max)},
                        {"dq_max", vec_json(excitation_spec(s.identification, n, 0).dq_max)},
                        {"pd_kp", vec_json(oe.pd.kp)}, {"pd_kd", vec_json(oe.pd.kd)}};
    rep["excitation"] = {{"harmonics", d.excitation.harmonics()}, {"period", d.excitation.period()},
                         {"condition_number", d.condition_number}, {"start_condition_number", d.start_condition_number},
                         {"evaluations", d.evaluations}, {"q0", vec_json(d.excitation.q0)},
                         {"a", std::vector<double>(d.excitation.a.data(), d.excitation.a.data() + d.excitation.a.size())},
                         {"b", std::vector<double>(d.excitation.b.data(), d.excitation.b.data() + d.excitation.b.size())}};
  }
  if (res.truth) rep["truth"] = vec_json(*res.truth);
  json ests = json::array();
  for (size_t i = 0; i < res.estimates.size(); ++i) {
    const Estimate& e = res.estimates[i];
    json j = {{"method", e.method}, {"theta", vec_json(e.theta)}, {"std_error", vec_json(e.std_error)},
              {"std_error_white", vec_json(e.covariance_white.diagonal().cwiseSqrt())},
              {"covariance", e.method == "least-squares" && e.hac_lags > 0
                                 ? "Newey-West, " + std::to_string(e.hac_lags) + " lags, Ceres's (J^T J)^-1 as the bread"
                                 : std::string("Ceres, (J^T J)^-1 scaled by the residual variance")},
              {"residual_rms", e.residual_rms}, {"jacobian_condition", e.jacobian_condition}, {"residuals", e.residuals}, {"ceres_iterations", e.iterations},
              {"ceres_seconds", e.seconds}, {"termination", e.termination}, {"converged", e.converged},
              {"validation_torque_rmse", vec_json(res.validation_rmse[i])}};
    if (res.truth) j["relative_error"] = vec_json(e.theta.cwiseQuotient(*res.truth) - Vec::Ones(m));
    if (!res.validation_rmse_truth.empty()) j["validation_torque_rmse_truth"] = vec_json(res.validation_rmse_truth[i]);
    ests.push_back(j);
  }
  rep["estimates"] = ests;
  if (res.seconds_with_sensitivities > 0)
    rep["sensitivity_cost"] = {{"seconds_without", res.seconds_without_sensitivities},
                               {"seconds_with", res.seconds_with_sensitivities},
                               {"ratio", res.seconds_with_sensitivities / res.seconds_without_sensitivities},
                               {"parameters", res.sensitivity_parameters}, {"runs", 5}, {"statistic", "median"},
                               {"simulation", oe.segment_seconds > 0 ? "the first segment" : "the whole record"}};
  if (cmp) rep["comparison"] = json::parse(write_comparison(dir.string(), *cmp, res.truth ? &*res.truth : nullptr, o.plots));
  rep["scenario"] = json::parse(scenario_json_text(s));
  rep["versions"] = json::parse(versions_json_text());

  if (o.plots) {
    std::string body = "set xlabel 't [s]'; set ylabel 'tau [N m]'; set key outside; plot ";
    int col = 2;
    for (int j = 1; j <= n; ++j, ++col) {
      body += std::string(j > 1 ? ", " : "") + "@v@ u 1:" + std::to_string(col) + " w l lw 2 t 'measured tau_" + std::to_string(j) + "'";
    }
    for (const Estimate& e : res.estimates)
      for (int j = 1; j <= n; ++j, ++col)
        body += ", @v@ u 1:" + std::to_string(col) + " w l dt 2 t '" + e.method + " tau_" + std::to_string(j) + "'";
    gnuplot_png((dir / "validation_torque.png").string(), "set title 'validation: measured against predicted torque'; " + body,
                {{"v", vdata}}, 1000, 600);
    if (res.truth) {
      std::vector<std::pair<std::string, std::string>> data;
      std::string plot;
      for (size_t i = 0; i < res.estimates.size(); ++i) {
        const Estimate& e = res.estimates[i];
        std::string d;
        for (int p = 0; p < m; ++p)
          d += num(p + 1 + 0.1 * static_cast<double>(i)) + " " + num(100 * (e.theta[p] / (*res.truth)[p] - 1)) + " " +
               num(100 * e.std_error[p] / std::abs((*res.truth)[p])) + "\n";
        const std::string name = "e" + std::to_string(i);
        data.emplace_back(name, d);
        plot += std::string(i ? ", " : "") + "@" + name + "@ u 1:2:3 w yerrorbars pt 7 t '" + e.method + "'";
      }
      gnuplot_png((dir / "parameter_errors.png").string(),
                  "set title 'relative parameter error, bars: 1 standard error'; set xlabel 'parameter theta_i'; "
                  "set ylabel 'error [%]'; set xtics 1; set xrange [0.5:" + std::to_string(m) + ".5]; "
                  "set grid y; plot " + plot,
                  data, 800, 500);
    }
  }
  write_file_atomic((dir / "report.json").string(), rep.dump(2) + "\n");
  staged.commit();
  return res;
}

}  // namespace ilc::identify
