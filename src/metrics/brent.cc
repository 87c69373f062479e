#include "src/metrics/brent.h"

#include <cmath>
#include <limits>

#include "src/common/errors.h"

namespace mrms {
namespace {
constexpr double kEps = std::numeric_limits<double>::epsilon();
}  // namespace

BrentMinimum brent_minimise(const std::function<double(double)>& f, double a, double b, double x0, double abs_tol,
                            int max_evaluations, double rel, double f_x0) {
  MRMS_CHECK(a < b && x0 > a && x0 < b && abs_tol > 0.0 && rel >= 0.0,
             "brent_minimise: expected a < x0 < b, abs_tol > 0 and rel_tol >= 0");
  const double golden = 0.5 * (3.0 - std::sqrt(5.0));
  BrentMinimum r;
  double x = x0, w = x0, v = x0;
  double fx = std::isnan(f_x0) ? f(x) : f_x0;
  r.evaluations = std::isnan(f_x0) ? 1 : 0;
  double fw = fx, fv = fx, d = 0.0, e = 0.0;
  while (r.evaluations < max_evaluations) {
    const double m = 0.5 * (a + b);
    const double tol = rel * std::abs(x) + abs_tol, t2 = 2.0 * tol;
    if (std::abs(x - m) <= t2 - 0.5 * (b - a)) break;
    double p = 0.0, q = 0.0, s = 0.0;
    if (std::abs(e) > tol) {  // parabola through x, w, v
      s = (x - w) * (fx - fv);
      q = (x - v) * (fx - fw);
      p = (x - v) * q - (x - w) * s;
      q = 2.0 * (q - s);
      if (q > 0.0) p = -p; else q = -q;
      s = e;
      e = d;
    }
    if (std::abs(p) < std::abs(0.5 * q * s) && p > q * (a - x) && p < q * (b - x)) {
      d = p / q;  // parabolic step
      const double u = x + d;
      if (u - a < t2 || b - u < t2) d = x < m ? tol : -tol;
    } else {
      e = x < m ? b - x : a - x;  // golden-section step into the larger part
      d = golden * e;
    }
    const double u = x + (std::abs(d) >= tol ? d : (d > 0.0 ? tol : -tol));
    const double fu = f(u);
    ++r.evaluations;
    if (fu <= fx) {
      (u < x ? b : a) = x;
      v = w, fv = fw, w = x, fw = fx, x = u, fx = fu;
    } else {
      (u < x ? a : b) = u;
      if (fu <= fw || w == x) {
        v = w, fv = fw, w = u, fw = fu;
      } else if (fu <= fv || v == x || v == w) {
        v = u, fv = fu;
      }
    }
  }
  r.x = x;
  r.f = fx;
  return r;
}

BrentRoot brent_root(const std::function<double(double)>& f, double a, double b, double fa, double fb, double abs_tol,
                     int max_evaluations) {
  MRMS_CHECK(abs_tol > 0.0 && !(fa > 0.0 && fb > 0.0) && !(fa < 0.0 && fb < 0.0), "brent_root: expected a sign change");
  BrentRoot r;
  // keep the original orientation: track which iterate lies on a's side
  const bool a_negative = fa < 0.0 || (fa == 0.0 && fb > 0.0);
  double c = a, fc = fa, d = b - a, e = d;
  while (true) {
    if ((fb > 0.0 && fc > 0.0) || (fb < 0.0 && fc < 0.0)) {
      c = a, fc = fa, d = b - a, e = d;
    }
    if (std::abs(fc) < std::abs(fb)) {
      a = b, b = c, c = a;
      fa = fb, fb = fc, fc = fa;
    }
    const double tol = 2.0 * kEps * std::abs(b) + abs_tol, m = 0.5 * (c - b);
    if (std::abs(m) <= tol || fb == 0.0 || r.evaluations >= max_evaluations) break;
    if (std::abs(e) < tol || std::abs(fa) <= std::abs(fb)) {
      d = e = m;  // bisection
    } else {
      double s = fb / fa, p, q;
      if (a == c) {  // secant
        p = 2.0 * m * s;
        q = 1.0 - s;
      } else {  // inverse quadratic interpolation
        const double qq = fa / fc, rr = fb / fc;
        p = s * (2.0 * m * qq * (qq - rr) - (b - a) * (rr - 1.0));
        q = (qq - 1.0) * (rr - 1.0) * (s - 1.0);
      }
      if (p > 0.0) q = -q; else p = -p;
      s = e;
      e = d;
      if (2.0 * p < 3.0 * m * q - std::abs(tol * q) && p < std::abs(0.5 * s * q)) {
        d = p / q;
      } else {
        d = e = m;
      }
    }
    a = b, fa = fb;
    b += std::abs(d) > tol ? d : (m > 0.0 ? tol : -tol);
    fb = f(b);
    ++r.evaluations;
  }
  // b and c bracket the sign change (or fb == 0)
  const bool b_negative = fb < 0.0;
  double xn = b_negative ? b : c, fn = b_negative ? fb : fc;  // the non-positive side
  double xp = b_negative ? c : b, fp = b_negative ? fc : fb;  // the non-negative side
  if (fb == 0.0) xn = xp = b, fn = fp = 0.0;
  if (a_negative) {
    r.x_a = xn, r.f_a = fn, r.x_b = xp, r.f_b = fp;
  } else {
    r.x_a = xp, r.f_a = fp, r.x_b = xn, r.f_b = fn;
  }
  return r;
}

}  // namespace mrms
