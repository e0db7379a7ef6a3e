/* Force laws of the tunica media cell model (Melnikova et al. 2017), one small stateless
   function each, shared by the pair style, the bond style, single() and the C test API.

   Convention (MODEL.md): F > 0 is repulsive, F = -dU/dx = dU/dd, with x the centre distance,
   d = Ri + Rj - x the indentation, Rt = Ri Rj / (Ri + Rj), a = sqrt(Rt d).
   Every function returns the force and, when ENERGY is true, the energy; units are whatever the
   caller uses consistently (the decks use LAMMPS units micro). */

#ifndef TUNICA_LAWS_H
#define TUNICA_LAWS_H

#include <cmath>

namespace TunicaLaws {

constexpr double PI = 3.14159265358979323846;

struct ForceEnergy {
  double f = 0.0;       // force along the centre line, > 0 repulsive
  double u = 0.0;       // energy
  bool beyond = false;  // true when a guard or continuation branch was used
};

// ---------------------------------------------------------------- repulsion, d > 0 only

// Linear elastic Hertz: F = (4/3) E sqrt(Rt) d^(3/2) = (4/3) E a d.
template <bool ENERGY> inline ForceEnergy hertz(double d, double rt, double e)
{
  ForceEnergy r;
  if (d <= 0.0) return r;
  const double a = std::sqrt(rt * d);
  r.f = (4.0 / 3.0) * e * a * d;
  if (ENERGY) r.u = (8.0 / 15.0) * e * a * d * d;
  return r;
}

// Neo-Hookean Hertz, Taylor form (paper 2.3), t = a / (pi Rt).
template <bool ENERGY> inline ForceEnergy neohookean_taylor(double d, double rt, double c)
{
  ForceEnergy r;
  if (d <= 0.0) return r;
  const double a = std::sqrt(rt * d);
  const double t = a / (PI * rt);
  const double a3 = a * a * a;
  r.f = 8.0 * a3 * c / rt * (1.0 + t * (4.0 / 3.0 + t * (64.0 / 27.0 + t * (320.0 / 81.0))));
  if (ENERGY)
    r.u = 16.0 * c / (rt * rt) * a3 * a * a *
        (1.0 / 5.0 + t * (2.0 / 9.0 + t * (64.0 / 189.0 + t * (40.0 / 81.0))));
  return r;
}

// g(t) = int_0^t s^4 [1 + 1/(1-s) + 1/(1-s)^2] ds, the dimensionless exact neo-Hookean energy.
// Closed form g = t/(1-t) + 2t + t^2/2 - t^4/4 + t^5/5 + 3 log(1-t); its terms cancel to
// O(t^5) at small t, so below t = 0.3 the power series g = t^5 sum_n c_n t^n, c_0 = 3/5,
// c_n = (n+2)/(n+5), is summed instead (Horner, as many terms as t needs for 1e-16). The
// closed form's relative error at t = 0.3 is below 1e-12.
struct NeohookeanSeries {
  static constexpr int N = 32;    // 0.3^32 < 2e-17
  double c[N];
  constexpr NeohookeanSeries() : c()
  {
    c[0] = 0.6;
    for (int n = 1; n < N; ++n) c[n] = double(n + 2) / double(n + 5);
  }
};
// The series' terms for t in [0, 0.1), [0.1, 0.2), [0.2, 0.3): 20, 24, 32; class 3 is the
// closed form (t >= 0.3, and NaN). Without branches: t is not predictable from pair to pair.
inline int neohookean_g_class(double t)
{
  return (t != t) ? 3 : int(t >= 0.1) + int(t >= 0.2) + int(t >= 0.3);
}
constexpr int NEOHOOKEAN_NTERMS[3] = {20, 24, NeohookeanSeries::N};
// The power series with NT terms, for a double or a GCC vector of doubles (the pair style
// sums a batch of pairs at once with the same operations in the same order, so to the same
// bits): four interleaved Horner chains in t^4, whose independent multiply-adds pipeline better.
template <int NT, class T> inline T neohookean_g_series(T t)
{
  static constexpr NeohookeanSeries series;
  static_assert(NT % 4 == 0 && NT <= NeohookeanSeries::N, "terms in groups of four");
  const T t2 = t * t, t4 = t2 * t2;
  T s0 = t2 * 0.0, s1 = s0, s2 = s0, s3 = s0;
  for (int n = NT - 4; n >= 0; n -= 4) {
    s0 = s0 * t4 + series.c[n];
    s1 = s1 * t4 + series.c[n + 1];
    s2 = s2 * t4 + series.c[n + 2];
    s3 = s3 * t4 + series.c[n + 3];
  }
  return t4 * t * ((s0 + t * s1) + t2 * (s2 + t * s3));
}
inline double neohookean_g_closed(double t)
{
  const double t2 = t * t;
  return t / (1.0 - t) + 2.0 * t + 0.5 * t2 - 0.25 * t2 * t2 + 0.2 * t2 * t2 * t +
      3.0 * std::log1p(-t);
}
inline double neohookean_g(double t)
{
  switch (neohookean_g_class(t)) {
    case 0: return neohookean_g_series<NEOHOOKEAN_NTERMS[0]>(t);
    case 1: return neohookean_g_series<NEOHOOKEAN_NTERMS[1]>(t);
    case 2: return neohookean_g_series<NEOHOOKEAN_NTERMS[2]>(t);
    default: return neohookean_g_closed(t);
  }
}

// The force of the exact neo-Hookean Hertz contact and its energy split as u = pref g(t)
// (t >= 0), or u = pref (t < 0: no contact, or the guard's continuation), so that a caller can
// evaluate g for many pairs at once; neohookean() below puts them together.
struct NeohookeanSplit {
  double f = 0.0, pref = 0.0, t = -1.0;
  bool beyond = false;
};
// What the neo-Hookean law needs of a pair besides its indentation: Rt, b = 3 pi Rt / 4,
// k = 8 C / (3 Rt) and the energy's prefactor 16 C b^5 / (3 Rt^2), constant per pair (the pair
// style keeps them between neighbour builds).
struct NeohookeanConst {
  double rt, b, k, pref;
};
inline NeohookeanConst neohookean_const(double rt, double c)
{
  NeohookeanConst n;
  n.rt = rt;
  n.b = 0.75 * PI * rt;
  n.k = 8.0 * c / (3.0 * rt);
  n.pref = 16.0 * c * n.b * n.b * n.b * n.b * n.b / (3.0 * rt * rt);
  return n;
}
template <bool ENERGY>
inline NeohookeanSplit neohookean_split(double d, const NeohookeanConst &n, double tguard)
{
  NeohookeanSplit r;
  if (d <= 0.0) return r;
  // keep the rounding of force and energy (the minimiser's path, and so the baseline curves,
  // depend on the last bits)
  const double rt = n.rt, b = n.b, k = n.k;
  const double t = std::sqrt(rt * d) / b;
  if (t <= tguard) {
    const double w = 1.0 - t;
    const double h = 1.0 + 1.0 / w + 1.0 / (w * w);
    const double a = t * b;
    r.f = k * a * a * a * h;
    if (ENERGY) {
      r.pref = n.pref;
      r.t = t;
    }
    return r;
  }
  const double tt = tguard;
  const double w = 1.0 - tt;
  const double h = 1.0 + 1.0 / w + 1.0 / (w * w);
  const double ag = tt * b;
  const double fa = k * ag * ag * ag * h;
  // slope dF/dd at the guard: dF/da * da/dd, da/dd = Rt / (2a)
  const double dh = 1.0 / (w * w) + 2.0 / (w * w * w);
  const double dfda = k * (3.0 * ag * ag * h + ag * ag * ag * dh / b);
  const double slope = dfda * rt / (2.0 * ag);
  const double dd = d - ag * ag / rt;
  r.f = fa + slope * dd;
  if (ENERGY) {
    const double ua = n.pref * neohookean_g(tt);
    r.pref = ua + fa * dd + 0.5 * slope * dd * dd;
  }
  r.beyond = true;
  return r;
}

// Neo-Hookean Hertz, exact (paper 2.1). With b = 3 pi Rt / 4 and t = a / b the force is
// F = (8 C a^3 / (3 Rt)) [1 + 1/(1-t) + 1/(1-t)^2], which has a pole at t = 1; the energy is
// U = (16 C b^5 / (3 Rt^2)) g(t). Beyond t = tguard (reachable only for strongly unequal radii)
// the force continues linearly in d with the slope it has at tguard (C1), and the energy
// follows.
template <bool ENERGY>
inline ForceEnergy neohookean(double d, double rt, double c, double tguard)
{
  if (d <= 0.0) return ForceEnergy();
  const NeohookeanSplit s = neohookean_split<ENERGY>(d, neohookean_const(rt, c), tguard);
  ForceEnergy r;
  r.f = s.f;
  r.beyond = s.beyond;
  if (ENERGY) r.u = (s.t >= 0.0) ? s.pref * neohookean_g(s.t) : s.pref;
  return r;
}

// Power-law repulsion (paper 2.4), F = k2 / x^2 inside the cutoff xc, energy shifted to zero
// there (the force steps from k2 / xc^2 to 0 at xc). Below x = POW_GUARD xc, where cells
// nearly coincide, the force continues linearly (C1) so that it stays finite at x = 0.
constexpr double POW_GUARD = 0.05;
template <bool ENERGY> inline ForceEnergy power_law(double x, double xc, double k2)
{
  ForceEnergy r;
  if (x >= xc) return r;
  const double xg = POW_GUARD * xc;
  const double xx = (x >= xg) ? x : xg;
  r.f = k2 / (xx * xx);
  if (ENERGY) r.u = k2 / xx - k2 / xc;
  if (x >= xg) return r;
  const double slope = -2.0 * k2 / (xx * xx * xx);    // dF/dx
  const double dx = x - xx;
  if (ENERGY) r.u -= r.f * dx + 0.5 * slope * dx * dx;
  r.f += slope * dx;
  r.beyond = true;
  return r;
}

// ---------------------------------------------------------------- attraction

// Wormlike chain (paper 2.5), z = x / lmax:
// F = -(kBT / lmax) [6z + (3z^2 - 2z^3) / (1-z)^2] (attractive), U = kBT (3z^2 - 2z^3)/(1-z)
// (non-negative and increasing).
// Past z = zcont the force continues linearly in x with its slope at zcont (C1), so a trial
// step beyond lmax gives a large but finite restoring force and a growing energy.
// `f_over_x` is F / x, which the styles need for the force vector; below zcont it comes
// without a division and stays finite as x -> 0.
struct WLCForce : ForceEnergy {
  double f_over_x = 0.0;
};

// the same with 1 / lmax given (the bond style keeps it per bond)
template <bool ENERGY>
inline WLCForce wlc(double x, double lmax, double inv_lmax, double kbt, double zcont)
{
  WLCForce r;
  const double z = x * inv_lmax;
  const double zz = (z <= zcont) ? z : zcont;
  const double iw = 1.0 / (1.0 - zz);
  const double core = zz * (3.0 - 2.0 * zz) * iw * iw;    // (3z - 2z^2) / (1-z)^2
  const double k = kbt * inv_lmax;
  const double fz = -k * zz * (6.0 + core);
  if (z <= zcont) {
    r.f = fz;
    r.f_over_x = -k * inv_lmax * (6.0 + core);
    if (ENERGY) r.u = kbt * zz * zz * (3.0 - 2.0 * zz) * iw;
    return r;
  }
  const double slope = -k * inv_lmax * (6.0 + zz * (6.0 - 6.0 * zz + 2.0 * zz * zz) * iw * iw * iw);
  const double dx = x - zz * lmax;
  r.f = fz + slope * dx;
  r.f_over_x = r.f / x;
  if (ENERGY) r.u = kbt * zz * zz * (3.0 - 2.0 * zz) * iw - (fz * dx + 0.5 * slope * dx * dx);
  r.beyond = true;
  return r;
}

template <bool ENERGY>
inline WLCForce wlc(double x, double lmax, double kbt, double zcont)
{
  return wlc<ENERGY>(x, lmax, 1.0 / lmax, kbt, zcont);
}

// ---------------------------------------------------------------- adhesive contact

// JKR critical indentation (negative) and pull-off force of the polynomial JKR form.
inline double jkr_dcr(double rt, double e, double gamma)
{
  return -std::cbrt(3.0 * gamma * gamma * PI * PI * rt / (64.0 * e * e));
}
inline double jkr_fcr(double rt, double gamma) { return 3.0 * gamma * PI * rt; }

// JKR, polynomial form of paper (2.8), valid while the pair is in contact (d >= d_cr):
// F = -F_cr [1 - 0.12 (1 - d/d_cr)^(5/3)], U = -F_cr [d - d_cr + 0.045 d_cr (1 - d/d_cr)^(8/3)]
// (U = 0 at separation, d = d_cr).
template <bool ENERGY> inline ForceEnergy jkr(double d, double rt, double e, double gamma)
{
  ForceEnergy r;
  const double dcr = jkr_dcr(rt, e, gamma);
  const double fcr = jkr_fcr(rt, gamma);
  const double s = 1.0 - d / dcr;    // >= 0 in contact
  if (s < 0.0) return r;
  const double s53 = std::cbrt(s * s * s * s * s);
  r.f = -fcr * (1.0 - 0.12 * s53);
  if (ENERGY) r.u = -fcr * (d - dcr + 0.045 * dcr * s53 * s);
  return r;
}

// ---------------------------------------------------------------- anisotropy

// p = p_x + (p_c - p_x) |cos alpha|
inline double interpolate(double pc, double px, double wcirc) { return px + (pc - px) * wcirc; }

}    // namespace TunicaLaws

#endif
