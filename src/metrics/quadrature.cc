#include "src/metrics/quadrature.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace mrms {
namespace {

// Kronrod 15-point nodes on [-1, 1] (positive half) and weights; Gauss 7-point weights on
// the shared nodes (odd indices). Standard tabulated values (Piessens et al., QUADPACK).
constexpr std::array<double, 8> kXgk = {
    0.991455371120812639206854697526329, 0.949107912342758524526189684047851,
    0.864864423359769072789712788640926, 0.741531185599394439863864773280788,
    0.586087235467691130294144845693013, 0.405845151377397166906606412076961,
    0.207784955007898467600689403773245, 0.000000000000000000000000000000000};
constexpr std::array<double, 8> kWgk = {
    0.022935322010529224963732008058970, 0.063092092629978553290700663189204,
    0.104790010322250183839876322541518, 0.140653259715525918745189590510238,
    0.169004726639267902826583426598550, 0.190350578064785409913256402421014,
    0.204432940075298892414161999234649, 0.209482141084727828012999174891714};
constexpr std::array<double, 4> kWg = {
    0.129484966168869693270611432679082, 0.279705391489276667901467771423780,
    0.381830050505118944950369775488975, 0.417959183673469387755102040816327};

struct Panel {
  double a, b, value, error;
  bool operator<(const Panel& o) const { return error < o.error; }  // max-heap on error
};

// One GK15 panel with QUADPACK's error estimate (qk15): |K15 - G7| scaled by
// min(1, (200 |K15 - G7| / resasc)^1.5), which tracks the true error of K15 far more
// closely than the raw difference (the raw difference is the error of G7).
Panel gk15(const std::function<double(double)>& f, double a, double b) {
  const double c = 0.5 * (a + b), h = 0.5 * (b - a);
  const double fc = f(c);
  double k = fc * kWgk[7];
  double g = fc * kWg[3];
  std::array<double, 15> fv;
  fv[7] = fc;
  for (int j = 0; j < 7; ++j) {
    const double dx = h * kXgk[j];
    const double f1 = f(c - dx), f2 = f(c + dx);
    fv[j] = f1;
    fv[14 - j] = f2;
    k += kWgk[j] * (f1 + f2);
    if (j % 2 == 1) g += kWg[j / 2] * (f1 + f2);
  }
  const double mean = 0.5 * k;
  double resasc = kWgk[7] * std::abs(fc - mean);
  for (int j = 0; j < 7; ++j) resasc += kWgk[j] * (std::abs(fv[j] - mean) + std::abs(fv[14 - j] - mean));
  resasc *= std::abs(h);
  double err = std::abs((k - g) * h);
  if (resasc != 0.0 && err != 0.0) err = resasc * std::min(1.0, std::pow(200.0 * err / resasc, 1.5));
  return {a, b, k * h, err};
}

}  // namespace

QuadratureResult integrate_gk15(const std::function<double(double)>& f, double a, double b,
                                double rel_tol, double abs_tol, int max_depth) {
  // globally adaptive: bisect the panel with the largest error until the summed error
  // meets the tolerance (QUADPACK qag strategy)
  QuadratureResult out;
  std::vector<Panel> heap{gk15(f, a, b)};
  out.evaluations = 15;
  double value = heap[0].value, error = heap[0].error;
  // panels narrower than (b - a) 2^-max_depth are not split further
  const double min_width = std::ldexp(std::abs(b - a), -max_depth);
  while (error > std::max(rel_tol * std::abs(value), abs_tol)) {
    std::pop_heap(heap.begin(), heap.end());
    const Panel worst = heap.back();
    if (std::abs(worst.b - worst.a) < min_width) {
      heap.push_back(worst);  // put it back: nothing more can be gained
      std::push_heap(heap.begin(), heap.end());
      out.converged = false;
      break;
    }
    heap.pop_back();
    const double m = 0.5 * (worst.a + worst.b);
    const Panel left = gk15(f, worst.a, m), right = gk15(f, m, worst.b);
    out.evaluations += 30;
    heap.push_back(left);
    std::push_heap(heap.begin(), heap.end());
    heap.push_back(right);
    std::push_heap(heap.begin(), heap.end());
    // re-sum rather than update, so that round-off does not accumulate over many steps
    value = 0.0;
    error = 0.0;
    for (const Panel& p : heap) {
      value += p.value;
      error += p.error;
    }
  }
  out.value = value;
  out.error_estimate = error;
  return out;
}

}  // namespace mrms
