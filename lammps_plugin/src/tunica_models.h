/* Contact models of pair_style tunica, each one self-describing unit, and the registry that
   lists them. The force laws themselves are in tunica_laws.h; a model says what its
   coefficients are called, when a pair interacts (its contact rule), how far it can reach (for
   the cutoff) and which law it applies.

   To add a contact model: write a struct with the members of `Hertz` below and add it to
   `Models` at the end of this file. pair_style tunica, its error messages, write_data,
   restart files, single(), the plugin's info string and the C test interface (tunica_capi.cpp)
   all take the model from the registry by name.

   Anisotropy (MODEL.md section 3) is the same for every model: each parameter is given as a
   circumferential and an axial value, p = p_x + (p_c - p_x) |cos alpha|; the model sees the
   interpolated values only. */

#ifndef TUNICA_MODELS_H
#define TUNICA_MODELS_H

#include "tunica_laws.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <tuple>
#include <utility>

namespace Tunica {

constexpr int MAXPARAM = 4;    // anisotropic parameters of one pair: contact model + attraction

// settings of pair_style tunica that the laws need
struct Settings {
  double zcont = 0.95;    // wlc continuation threshold
  double tguard = 0.9;    // neo-Hookean pole guard
};

// coefficients of one pair of atom types, in pair_coeff order: the model's parameters, then
// those of the attraction (wlc yes); index k is given as c[k] x[k]
struct Coeff {
  double c[MAXPARAM] = {0.0, 0.0, 0.0, 0.0};    // circumferential values
  double x[MAXPARAM] = {0.0, 0.0, 0.0, 0.0};    // axial (and radial) values
  double cut = 1.0;    // interaction range / (Ri + Rj) of a model with a cut keyword
  int aniso = 0;       // 1 if any parameter differs between c and x
};

// one pair of cells: centre distance r, Ri + Rj, effective radius Rt, indentation d
struct PairGeometry {
  double r, radsum, rt, d;
  PairGeometry(double r_, double ri, double rj) :
      r(r_), radsum(ri + rj), rt(ri * rj / (ri + rj)), d(ri + rj - r_)
  {
  }
};

// interpolated parameters of one pair (p[k] for the model's k-th parameter) and its cut
struct Params {
  double p[MAXPARAM];
  double cut;
};

using TunicaLaws::ForceEnergy;

/* ---------------------------------------------------------------- the models
   Members of a model:
     name         pair_style tunica <name>
     info         one line for docs and error messages
     nparam, params   its anisotropic parameters (given as NAME_c NAME_x in pair_coeff)
     cut_keyword  accepts "cut RATIO" after the coefficients (range = RATIO x (Ri + Rj))
     history      keeps a contact state per pair (hysteresis): the contact rule gets the
                  pair's state before the evaluation, and pairs beyond the range must still
                  be visited (to notice a separation)
     range(c, ri, rj)   the largest centre distance at which a pair of cells of radii ri, rj
                  can interact, over both directions (for init_one's cutoff)
     starts_in_contact(g)   history models: contact state of a pair at the first evaluation
     in_contact(g, q, was)  the contact rule: does the pair interact now
     force<ENERGY>(g, q, s) force (> 0 repulsive) and energy of a pair in contact
   A model that acts while the cells overlap and keeps no state takes the last five from
   OverlapContact.
------------------------------------------------------------------------------------------- */

// What a contact model that acts while the cells overlap (d > 0) and keeps no state shares.
struct OverlapContact {
  static constexpr bool cut_keyword = false;
  static constexpr bool history = false;
  static double range(const Coeff &, double ri, double rj) { return ri + rj; }
  static bool starts_in_contact(const PairGeometry &) { return false; }
  static bool in_contact(const PairGeometry &g, const Params &, bool) { return g.d > 0.0; }
};

// Linear elastic Hertz contact (MODEL.md section 2), E in pressure units.
struct Hertz : OverlapContact {
  static constexpr const char *name = "hertz";
  static constexpr const char *info = "linear elastic Hertz contact, F = (4/3) E Rt^1/2 d^3/2";
  static constexpr int nparam = 1;
  static constexpr const char *params[] = {"E"};
  template <bool ENERGY>
  static ForceEnergy force(const PairGeometry &g, const Params &q, const Settings &)
  {
    return TunicaLaws::hertz<ENERGY>(g.d, g.rt, q.p[0]);
  }
};

// Neo-Hookean Hertz contact, exact (paper eq. 2.1), with its closed-form energy.
struct NeoHookean : OverlapContact {
  static constexpr const char *name = "neohookean";
  static constexpr const char *info = "neo-Hookean Hertz contact, exact (paper eq. 2.1)";
  static constexpr int nparam = 1;
  static constexpr const char *params[] = {"C"};
  template <bool ENERGY>
  static ForceEnergy force(const PairGeometry &g, const Params &q, const Settings &s)
  {
    return TunicaLaws::neohookean<ENERGY>(g.d, g.rt, q.p[0], s.tguard);
  }
};

// Neo-Hookean Hertz contact, Taylor form (paper eq. 2.3).
struct NeoHookeanTaylor : OverlapContact {
  static constexpr const char *name = "neohookean/taylor";
  static constexpr const char *info = "neo-Hookean Hertz contact, Taylor form (paper eq. 2.3)";
  static constexpr int nparam = 1;
  static constexpr const char *params[] = {"C"};
  template <bool ENERGY>
  static ForceEnergy force(const PairGeometry &g, const Params &q, const Settings &)
  {
    return TunicaLaws::neohookean_taylor<ENERGY>(g.d, g.rt, q.p[0]);
  }
};

// Power-law repulsion F = k2 / x^2 (paper eq. 2.4) within x < cut (Ri + Rj), default cut 1.
struct PowerLaw {
  static constexpr const char *name = "pow";
  static constexpr const char *info = "power-law repulsion F = k2 / x^2 (paper eq. 2.4)";
  static constexpr int nparam = 1;
  static constexpr const char *params[] = {"k2"};
  static constexpr bool cut_keyword = true;
  static constexpr bool history = false;
  static double range(const Coeff &c, double ri, double rj) { return c.cut * (ri + rj); }
  static bool starts_in_contact(const PairGeometry &) { return false; }
  static bool in_contact(const PairGeometry &g, const Params &q, bool)
  {
    return g.r < q.cut * g.radsum;
  }
  template <bool ENERGY>
  static ForceEnergy force(const PairGeometry &g, const Params &q, const Settings &)
  {
    return TunicaLaws::power_law<ENERGY>(g.r, q.cut * g.radsum, q.p[0]);
  }
};

// JKR adhesive contact, polynomial form of paper eq. 2.8, with hysteresis: a pair out of
// contact comes into contact at d >= 0, a pair in contact separates at d < d_cr (< 0).
struct JKR {
  static constexpr const char *name = "jkr";
  static constexpr const char *info = "JKR adhesive contact with hysteresis (paper eq. 2.8)";
  static constexpr int nparam = 2;
  static constexpr const char *params[] = {"E", "gamma"};
  static constexpr bool cut_keyword = false;
  static constexpr bool history = true;
  // the widest gap |d_cr| a contact can sustain: smallest E, largest gamma of both directions
  static double range(const Coeff &c, double ri, double rj)
  {
    const double rt = ri * rj / (ri + rj);
    return ri + rj -
        TunicaLaws::jkr_dcr(rt, std::min(c.c[0], c.x[0]), std::max(c.c[1], c.x[1]));
  }
  // the pairs touching in the initial configuration; the tolerance absorbs the rounding of
  // lattice positions
  static bool starts_in_contact(const PairGeometry &g) { return g.d >= -1e-9 * g.radsum; }
  static bool in_contact(const PairGeometry &g, const Params &q, bool was)
  {
    return was ? g.d >= TunicaLaws::jkr_dcr(g.rt, q.p[0], q.p[1]) : g.d >= 0.0;
  }
  template <bool ENERGY>
  static ForceEnergy force(const PairGeometry &g, const Params &q, const Settings &)
  {
    return TunicaLaws::jkr<ENERGY>(g.d, g.rt, q.p[0], q.p[1]);
  }
};

// Hookean contact F = k d, U = k d^2 / 2: not one of the paper's models. It is the smallest
// complete model, the worked example of "how to add a contact model" (README: this struct and
// its line in Models are all it took) and a linear case for the tests.
struct Hooke : OverlapContact {
  static constexpr const char *name = "hooke";
  static constexpr const char *info = "linear spring contact F = k d (example and test model)";
  static constexpr int nparam = 1;
  static constexpr const char *params[] = {"k"};
  template <bool ENERGY>
  static ForceEnergy force(const PairGeometry &g, const Params &q, const Settings &)
  {
    ForceEnergy r;    // F = k d, U = k d^2 / 2 while d > 0 (in_contact)
    r.f = q.p[0] * g.d;
    if (ENERGY) r.u = 0.5 * q.p[0] * g.d * g.d;
    return r;
  }
};

/* ---------------------------------------------------------------- attraction
   Wormlike-chain attraction between the current neighbours (pair_style tunica ... wlc yes, the
   paper's "plastic" variant); its parameters follow the contact model's in pair_coeff. */
struct WlcAttraction {
  static constexpr const char *name = "wlc";
  static constexpr int nparam = 2;
  static constexpr const char *params[] = {"kBT", "lmax"};
  // lmax is a ratio to Ri + Rj: the pair attracts while x < lmax
  static double range(const Coeff &c, int first, double ri, double rj)
  {
    return std::max(c.c[first + 1], c.x[first + 1]) * (ri + rj);
  }
  template <bool ENERGY>
  static TunicaLaws::WLCForce force(const PairGeometry &g, const double *p, const Settings &s,
                                    bool &acts)
  {
    const double lmax = p[1] * g.radsum;
    acts = g.r < lmax;
    if (!acts) return TunicaLaws::WLCForce();
    TunicaLaws::WLCForce fe = TunicaLaws::wlc<ENERGY>(g.r, lmax, p[0], s.zcont);
    // shift so the energy is continuous (zero) at the range lmax
    if (ENERGY) fe.u -= TunicaLaws::wlc<true>(lmax, lmax, p[0], s.zcont).u;
    return fe;
  }
};

/* ---------------------------------------------------------------- the registry */

// every contact model, in the order of the info string; add new models here
using Models = std::tuple<Hertz, NeoHookean, NeoHookeanTaylor, PowerLaw, JKR, Hooke>;
constexpr int NMODELS = std::tuple_size<Models>::value;

// what the styles need to know of a model at run time, outside the force loop
struct ModelInfo {
  const char *name;
  const char *info;
  int nparam;
  const char *const *params;
  bool cut_keyword;
  bool history;
  double (*range)(const Coeff &, double, double);
};

template <class M> constexpr ModelInfo info_of()
{
  return {M::name, M::info, M::nparam, M::params, M::cut_keyword, M::history, &M::range};
}

template <std::size_t... I> constexpr auto make_registry(std::index_sequence<I...>)
{
  return std::array<ModelInfo, sizeof...(I)>{info_of<std::tuple_element_t<I, Models>>()...};
}

inline const std::array<ModelInfo, NMODELS> &registry()
{
  static constexpr auto table = make_registry(std::make_index_sequence<NMODELS>{});
  return table;
}

// index of a model by name, -1 if unknown
inline int find_model(const std::string &name)
{
  for (int m = 0; m < NMODELS; ++m)
    if (name == registry()[m].name) return m;
  return -1;
}

// "hertz, neohookean, ... or hooke", for error messages and docs
inline std::string model_names(const char *last_sep = " or ")
{
  std::string s;
  for (int m = 0; m < NMODELS; ++m) {
    if (m) s += (m == NMODELS - 1) ? last_sep : ", ";
    s += registry()[m].name;
  }
  return s;
}

// call f(M()) with the model type of index m (a run-time index to a compile-time type)
template <class F, std::size_t I = 0> inline void with_model(int m, F &&f)
{
  if constexpr (I < NMODELS) {
    if (m == int(I))
      f(std::tuple_element_t<I, Models>());
    else
      with_model<F, I + 1>(m, std::forward<F>(f));
  }
}

// the interpolated parameters of a pair with circumferential weight w
inline void interpolate(const Coeff &c, int n, double w, Params &q)
{
  for (int k = 0; k < n; ++k) q.p[k] = TunicaLaws::interpolate(c.c[k], c.x[k], w);
  q.cut = c.cut;
}

}    // namespace Tunica

#endif
