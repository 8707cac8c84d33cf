// The measurement CSV format (bit-exact round trip, every refusal names row and column) and the
// preprocessing: zero-phase Butterworth low-pass, differentiation and kinematics estimation,
// checked against closed-form properties (SciPy agreement is filtfilt_reference.py).
#define BOOST_TEST_MODULE test_measurement
#include <Eigen/QR>
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "ilc/identify/measurement.hpp"
#include "ilc/io/csv.hpp"

using ilc::Mat;
using namespace ilc::identify;
namespace fs = std::filesystem;

namespace {

const double kPi = std::acos(-1.0);

// A unique folder under the system temporary folder, removed with everything in it.
struct TempDir {
  fs::path dir;
  TempDir() {
    std::random_device rd;
    dir = fs::temp_directory_path() /
          ("ilc_identify_test_" + std::to_string(rd()) + "_" + std::to_string(rd()));
    fs::create_directories(dir);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
  std::string write(const std::string& name, const std::vector<std::string>& lines) const {
    const std::string path = (dir / name).string();
    std::ofstream out(path, std::ios::binary);
    for (const auto& l : lines) out << l << '\n';
    return path;
  }
};

// A record with awkward numbers: random mantissas over many exponents, negative zero, 0.1 steps.
Measurement random_measurement(int n, int samples, bool with_dq, unsigned seed) {
  std::mt19937_64 gen(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  std::uniform_int_distribution<int> e(-60, 60);
  Measurement m;
  for (int i = 0; i < samples; ++i) m.t.push_back(0.1 * i);
  m.q = Mat(samples, n);
  m.tau = Mat(samples, n);
  if (with_dq) m.dq = Mat(samples, n);
  for (Mat* x : {&m.q, &m.tau, &m.dq})
    for (long i = 0; i < x->rows(); ++i)
      for (long j = 0; j < x->cols(); ++j) (*x)(i, j) = std::ldexp(u(gen), e(gen) * (j + 1));
  m.q(0, 0) = -0.0;
  m.tau(1, 0) = 5e-324;  // the smallest subnormal
  return m;
}

// Lines of a good file: header in the given column order, `samples` rows at dt = 0.01.
std::vector<std::string> good_lines(const std::vector<std::string>& header, int samples) {
  std::string h;
  for (const auto& c : header) h += (h.empty() ? "" : ",") + c;
  std::vector<std::string> lines{h};
  for (int i = 0; i < samples; ++i) {
    std::string l;
    for (size_t c = 0; c < header.size(); ++c) {
      if (c > 0) l += ',';
      ilc::append_number(l,
                         header[c] == "t" ? 0.01 * i : std::sin(0.1 * i + static_cast<double>(c)));
    }
    lines.push_back(l);
  }
  return lines;
}

const std::vector<std::string> kHeader{"t", "q1", "q2", "tau1", "tau2"};
const std::vector<std::string> kHeaderDq{"tau2", "dq1", "q1", "t", "dq2", "tau1", "q2"};

// The reader refuses `lines` with a message holding "row <row>, column <col>:" and `also`.
void expect_refused(const TempDir& d, const std::vector<std::string>& lines, long row,
                    const std::string& col, const std::string& also = "") {
  const std::string path = d.write("bad.csv", lines);
  const std::string where = "row " + std::to_string(row) + ", column " + col + ":";
  try {
    read_measurement_csv(path, 2);
    BOOST_ERROR("accepted, expected a refusal at " << where);
  } catch (const ilc::InputError& e) {
    const std::string msg = e.what();
    BOOST_CHECK_MESSAGE(
        msg.find(where) != std::string::npos && msg.find(path) != std::string::npos &&
            msg.find(also) != std::string::npos,
        "message '" << msg << "' lacks '" << where << "', the path or '" << also << "'");
  }
}

bool same_bits(const Mat& a, const Mat& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() &&
         std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<size_t>(a.size())) == 0;
}

// Least-squares fit y ~ a sin(w t) + b cos(w t) over rows [from, to).
std::pair<double, double> fit_sine(const Mat& y, double w, double dt, long from, long to) {
  Eigen::MatrixXd A(to - from, 2);
  for (long i = from; i < to; ++i) A.row(i - from) << std::sin(w * i * dt), std::cos(w * i * dt);
  const Eigen::Vector2d c = A.colPivHouseholderQr().solve(y.col(0).segment(from, to - from));
  return {c[0], c[1]};
}

Mat sine(long samples, double w, double dt) {
  Mat x(samples, 1);
  for (long i = 0; i < samples; ++i) x(i, 0) = std::sin(w * i * dt);
  return x;
}

}  // namespace

// ------------------------------------------------------------------ CSV

BOOST_AUTO_TEST_CASE(csv_round_trip_is_bit_exact) {
  TempDir d;
  for (bool with_dq : {false, true}) {
    const Measurement m = random_measurement(3, 60, with_dq, with_dq ? 7 : 8);
    const std::string path = (d.dir / "m.csv").string();
    write_measurement_csv(path, m);
    const Measurement r = read_measurement_csv(path, 3);
    BOOST_CHECK_EQUAL(r.dof(), 3);
    BOOST_CHECK_EQUAL(r.samples(), 60);
    BOOST_CHECK(std::memcmp(r.t.data(), m.t.data(), sizeof(double) * m.t.size()) == 0);
    BOOST_CHECK(same_bits(r.q, m.q));
    BOOST_CHECK(same_bits(r.tau, m.tau));
    BOOST_CHECK(same_bits(r.dq, m.dq));
    BOOST_CHECK_EQUAL(r.dq.size(), with_dq ? 180 : 0);
    BOOST_CHECK(std::signbit(r.q(0, 0)));
  }
}

BOOST_AUTO_TEST_CASE(csv_accepts_any_order_comments_spaces_trailing_blanks) {
  TempDir d;
  std::vector<std::string> lines = good_lines(kHeaderDq, 55);
  lines[0] = " tau2 ,dq1, q1,t,dq2,tau1,q2\r";  // spaces around names, CRLF
  lines[3] = "  " + lines[3] + "  ";
  lines.insert(lines.begin(), "# a comment before the header");
  lines.insert(lines.begin() + 10, "# and one inside the data");
  lines.push_back("");
  lines.push_back("  ");
  const Measurement m = read_measurement_csv(d.write("ok.csv", lines), 2);
  BOOST_CHECK_EQUAL(m.samples(), 55);
  BOOST_CHECK_EQUAL(m.dq.rows(), 55);
  // Column c of good_lines holds sin(0.1 i + c): q1 is column 2, dq2 column 4, tau2 column 0.
  BOOST_CHECK_EQUAL(m.q(7, 0), std::sin(0.1 * 7 + 2.0));
  BOOST_CHECK_EQUAL(m.dq(7, 1), std::sin(0.1 * 7 + 4.0));
  BOOST_CHECK_EQUAL(m.tau(54, 1), std::sin(0.1 * 54 + 0.0));
  BOOST_CHECK_EQUAL(m.t[54], 0.01 * 54);
}

BOOST_AUTO_TEST_CASE(csv_refusals_name_row_and_column) {
  TempDir d;
  const auto good = good_lines(kHeader, 60);
  auto with = [&](size_t line, const std::string& text) {
    auto l = good;
    l[line] = text;
    return l;
  };
  // Header problems (row 1, or row 3 after two comment lines).
  expect_refused(d, with(0, "t,q1,q2,tau1,tau2,tau3"), 1, "tau3", "unknown");
  expect_refused(d, with(0, "t,Q1,q2,tau1,tau2"), 1, "Q1", "unknown");
  expect_refused(d, with(0, "t,q1,q2,tau1,q1"), 1, "q1", "twice");
  auto missing = with(0, "t,q1,q2,tau1,x");
  expect_refused(d, missing, 1, "x", "unknown");
  missing = good_lines({"t", "q1", "q2", "tau1"}, 60);
  missing.insert(missing.begin(), {"# c", "# c"});
  expect_refused(d, missing, 3, "tau2", "missing");
  expect_refused(d, good_lines({"t", "q1", "q2", "tau1", "tau2", "dq2"}, 60), 1, "dq1",
                 "all or none");
  // Field problems: line index k is row k + 1.
  expect_refused(d, with(5, "0.04,1,2,3"), 6, "tau2", "fields");
  expect_refused(d, with(5, "0.04,1,2,3,4,5"), 6, "tau2", "fields");
  expect_refused(d, with(7, "0.06,1,,3,4"), 8, "q2", "empty");
  expect_refused(d, with(7, "0.06,1, ,3,4"), 8, "q2", "empty");
  expect_refused(d, with(9, "0.08,1,2,3x,4"), 10, "tau1", "not a number");
  expect_refused(d, with(9, "0.08,1,2,1 2,4"), 10, "tau1", "not a number");
  expect_refused(d, with(9, "0.08,1,2,0x10,4"), 10, "tau1", "not a number");
  expect_refused(d, with(11, "0.1,nan,2,3,4"), 12, "q1", "not finite");
  expect_refused(d, with(11, "0.1,1,2,3,-inf"), 12, "tau2", "not finite");
  expect_refused(d, with(11, "0.1,1e999,2,3,4"), 12, "q1", "range");
  // Time problems.
  expect_refused(d, with(20, "0.18,1,2,3,4"), 21, "t", "strictly increasing");  // equals row 20
  expect_refused(d, with(20, "0.1,1,2,3,4"), 21, "t", "strictly increasing");
  expect_refused(d, with(30, "0.2905,1,2,3,4"), 31, "t", "uniform");  // step 0.0105 after 0.0095
  auto few = good_lines(kHeader, kMinSamples - 1);
  few.insert(few.begin() + 2, "# c");
  expect_refused(d, few, kMinSamples + 1, "t", "at least 50");
  // A blank line that does not end the file.
  auto blank = good;
  blank.insert(blank.begin() + 10, "");
  expect_refused(d, blank, 11, "t", "blank");
  // A file that cannot be opened.
  const std::string nowhere = (d.dir / "no_such_file.csv").string();
  BOOST_CHECK_EXCEPTION(read_measurement_csv(nowhere, 2), ilc::InputError,
                        [&](const ilc::InputError& e) {
                          return std::string(e.what()).find(nowhere) != std::string::npos;
                        });
}

// ------------------------------------------------------------------ filter

BOOST_AUTO_TEST_CASE(filter_options_are_validated) {
  auto refused = [&](FilterOptions o, double dt, long rows, const char* field) {
    try {
      filtfilt_lowpass(Mat::Ones(rows, 1), dt, o);
      BOOST_ERROR("accepted options, expected a refusal naming " << field);
    } catch (const ilc::InputError& e) {
      BOOST_CHECK_MESSAGE(std::string(e.what()).find(field) != std::string::npos, e.what());
    }
  };
  refused({0.0, 4}, 1e-3, 100, "filter.cutoff_hz");
  refused({-1.0, 4}, 1e-3, 100, "filter.cutoff_hz");
  refused({500.0, 4}, 1e-3, 100, "filter.cutoff_hz");  // the Nyquist frequency itself
  refused({std::nan(""), 4}, 1e-3, 100, "filter.cutoff_hz");
  refused({20.0, 3}, 1e-3, 100, "filter.order");
  refused({20.0, 0}, 1e-3, 100, "filter.order");
  refused({20.0, 10}, 1e-3, 100, "filter.order");
  refused({20.0, 4}, 1e-3, 15, "filter.order");  // padlen 15 needs 16 samples
  refused({20.0, 4}, 0.0, 100, "dt");
  BOOST_CHECK_EQUAL(filtfilt_lowpass(Mat::Ones(16, 1), 1e-3, {20.0, 4}).rows(), 16);
  BOOST_CHECK_EQUAL(filter_padlen({20.0, 8}), 27);
}

BOOST_AUTO_TEST_CASE(constant_passes_exactly) {
  // 1e-12: the steady-state start leaves only rounding of a few hundred multiply-adds.
  for (int order : {2, 4, 6, 8}) {
    const Mat x = Mat::Constant(300, 2, -3.7);
    const Mat y = filtfilt_lowpass(x, 1e-3, {20.0, order});
    BOOST_CHECK_MESSAGE((y - x).cwiseAbs().maxCoeff() <= 1e-12 * 3.7,
                        "order " << order << ": max error " << (y - x).cwiseAbs().maxCoeff());
  }
}

BOOST_AUTO_TEST_CASE(passband_sine_keeps_amplitude_and_phase) {
  // 2 Hz against a 20 Hz cutoff at 1 kHz: |H|^2 = 1 / (1 + 0.1^8), amplitude loss 1e-8.
  const double dt = 1e-3, w = 2 * kPi * 2.0;
  const Mat x = sine(5000, w, dt);
  const Mat y = filtfilt_lowpass(x, dt, {20.0, 4});
  // Interior (1 s from each end: edge transients decay long before), whole periods.
  const auto [a, b] = fit_sine(y, w, dt, 1000, 4000);
  BOOST_CHECK_MESSAGE(std::abs(std::hypot(a, b) - 1) <= 1e-3, "amplitude " << std::hypot(a, b));
  // Zero phase: the cosine part is what a lag would produce; 1e-6 rad is far below the 0.26 rad
  // lag of a single forward pass and above rounding and edge leftovers.
  BOOST_CHECK_MESSAGE(std::abs(std::atan2(b, a)) <= 1e-6, "phase " << std::atan2(b, a));
  // The peaks stay on the samples of the input peaks (t = 0.125 + 0.5 k s).
  for (long p = 1125; p < 4000; p += 500) {
    Eigen::Index at = 0;
    y.col(0).segment(p - 100, 200).maxCoeff(&at);
    BOOST_CHECK_EQUAL(p - 100 + at, p);
  }
}

BOOST_AUTO_TEST_CASE(stopband_sine_follows_squared_butterworth) {
  const double dt = 1e-3, fc = 20.0;
  for (int order : {2, 4}) {
    const double f = 5 * fc, w = 2 * kPi * f;
    const Mat y = filtfilt_lowpass(sine(5000, w, dt), dt, {fc, order});
    const double ratio = std::tan(kPi * f * dt) / std::tan(kPi * fc * dt);  // prewarped
    const double expected = 1 / (1 + std::pow(ratio, 2 * order));
    const auto [a, b] = fit_sine(y, w, dt, 1000, 4000);
    // 1e-2 relative: the formula is exact for the bilinear design; what is left is edge
    // transients (decayed below e^-40 at 1 s) and rounding, ~1e-16 / 2.5e-6 for order 4.
    BOOST_CHECK_MESSAGE(
        std::abs(std::hypot(a, b) / expected - 1) <= 1e-2,
        "order " << order << ": gain " << std::hypot(a, b) << ", expected " << expected);
  }
}

// ------------------------------------------------------------------ derivatives

BOOST_AUTO_TEST_CASE(differentiate_is_second_order) {
  const double w = 2 * kPi * 3.0;
  double previous_max = 0;
  for (double dt : {1e-3, 5e-4}) {
    const long N = static_cast<long>(std::lround(1.0 / dt)) + 1;
    const Mat d = differentiate(sine(N, w, dt), dt);
    double max_err = 0;
    for (long i = 0; i < N; ++i) {
      const double err = std::abs(d(i, 0) - w * std::cos(w * i * dt));
      // Taylor: central |err| <= dt^2/6 max|x'''|, one-sided <= dt^2/3 max|x'''|, x''' <= w^3;
      // plus rounding of the differences, about 3 eps / (2 dt) <= 1e-12.
      const double bound = (i == 0 || i == N - 1 ? 1.0 / 3 : 1.0 / 6) * dt * dt * w * w * w + 1e-12;
      BOOST_CHECK_MESSAGE(err <= bound,
                          "dt " << dt << " sample " << i << ": error " << err << " > " << bound);
      max_err = std::max(max_err, err);
    }
    // Halving dt divides the error by 4 (within 5%: the worst sample moves slightly).
    if (previous_max > 0)
      BOOST_CHECK_MESSAGE(std::abs(previous_max / max_err - 4) <= 0.2,
                          "ratio " << previous_max / max_err);
    previous_max = max_err;
  }
}

BOOST_AUTO_TEST_CASE(kinematics_of_a_smooth_signal) {
  // q_j = A_j sin(w_j t + p_j), 1 and 1.5 Hz, 1 kHz sampling, 20 Hz cutoff.
  const double dt = 1e-3;
  const long N = 4001;
  const double A[] = {0.8, 0.3}, w[] = {2 * kPi * 1.0, 2 * kPi * 1.5}, p[] = {0.3, -1.1};
  Measurement m;
  m.q = Mat(N, 2);
  m.tau = Mat::Zero(N, 2);
  Mat dq(N, 2), ddq(N, 2);
  for (long i = 0; i < N; ++i) {
    m.t.push_back(i * dt);
    for (int j = 0; j < 2; ++j) {
      const double ph = w[j] * i * dt + p[j];
      m.q(i, j) = A[j] * std::sin(ph);
      dq(i, j) = A[j] * w[j] * std::cos(ph);
      ddq(i, j) = -A[j] * w[j] * w[j] * std::sin(ph);
    }
  }
  for (bool measured_dq : {false, true}) {
    if (measured_dq) m.dq = dq;
    const Kinematics k = estimate_kinematics(m, {20.0, 4});
    // Interior: 0.5 s from each end, where the odd reflection's kink in the second derivative
    // (and its filter transient) has died out.
    for (int j = 0; j < 2; ++j) {
      const double scale = A[j] * w[j] * w[j];
      const long from = 500, len = N - 1000;
      const double eq = (k.q.col(j) - m.q.col(j)).segment(from, len).cwiseAbs().maxCoeff() / A[j];
      const double edq =
          (k.dq.col(j) - dq.col(j)).segment(from, len).cwiseAbs().maxCoeff() / (A[j] * w[j]);
      const double eddq =
          (k.ddq.col(j) - ddq.col(j)).segment(from, len).cwiseAbs().maxCoeff() / scale;
      BOOST_TEST_MESSAGE("dq " << (measured_dq ? "measured" : "estimated") << ", joint " << j
                               << ": relative errors q " << eq << ", dq " << edq << ", ddq "
                               << eddq);
      // q: passband loss (w/wc)^8 / 2 < 1e-10, with rounding 1e-9 is ample.
      BOOST_CHECK_MESSAGE(eq <= 1e-9, "q error " << eq);
      // dq, ddq: the difference error is (w dt)^2 / 6 = 1.5e-5 relative per differentiation at
      // 1.5 Hz; 1e-4 allows two of them with margin.
      BOOST_CHECK_MESSAGE(edq <= 1e-4, "dq error " << edq);
      BOOST_CHECK_MESSAGE(eddq <= 1e-4, "ddq error " << eddq);
    }
  }
}

BOOST_AUTO_TEST_CASE(kinematics_refuses_a_nonuniform_grid) {
  Measurement m;
  m.q = Mat::Zero(100, 1);
  m.tau = Mat::Zero(100, 1);
  for (int i = 0; i < 100; ++i) m.t.push_back(i * 1e-3 + (i >= 60 ? 1e-4 : 0));
  BOOST_CHECK_EXCEPTION(estimate_kinematics(m, {}), ilc::InputError, [](const ilc::InputError& e) {
    return std::string(e.what()).find("uniform") != std::string::npos;
  });
}
