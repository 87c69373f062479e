#include "src/metrics/quadrature.h"

#include <algorithm>
#include <array>
#include <cmath>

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
  double kronrod, gauss;
};

Panel gk15(const std::function<double(double)>& f, double a, double b) {
  const double c = 0.5 * (a + b), h = 0.5 * (b - a);
  const double fc = f(c);
  double k = fc * kWgk[7];
  double g = fc * kWg[3];
  for (int j = 0; j < 7; ++j) {
    const double dx = h * kXgk[j];
    const double f1 = f(c - dx), f2 = f(c + dx);
    k += kWgk[j] * (f1 + f2);
    if (j % 2 == 1) g += kWg[j / 2] * (f1 + f2);
  }
  return {k * h, g * h};
}

void refine(const std::function<double(double)>& f, double a, double b, Panel whole, double tol,
            int depth, int max_depth, QuadratureResult* out) {
  const double err = std::abs(whole.kronrod - whole.gauss);
  if (err <= tol || depth >= max_depth || !(b - a > 0.0)) {
    if (err > tol) out->converged = false;
    out->value += whole.kronrod;
    out->error_estimate += err;
    return;
  }
  const double m = 0.5 * (a + b);
  const Panel left = gk15(f, a, m), right = gk15(f, m, b);
  out->evaluations += 30;
  refine(f, a, m, left, 0.5 * tol, depth + 1, max_depth, out);
  refine(f, m, b, right, 0.5 * tol, depth + 1, max_depth, out);
}

}  // namespace

QuadratureResult integrate_gk15(const std::function<double(double)>& f, double a, double b,
                                double rel_tol, double abs_tol, int max_depth) {
  QuadratureResult out;
  const Panel whole = gk15(f, a, b);
  out.evaluations = 15;
  // the tolerance is fixed from the first estimate; halving it per bisection keeps the
  // summed panel errors below it
  const double tol = std::max(rel_tol * std::abs(whole.kronrod), abs_tol);
  refine(f, a, b, whole, tol, 0, max_depth, &out);
  return out;
}

}  // namespace mrms
