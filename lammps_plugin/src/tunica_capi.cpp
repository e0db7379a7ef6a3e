/* A C interface to the contact models and the wormlike-chain law, so the tests can call the
   very functions the styles use. Models are found by name in the registry of
   tunica_models.h, so a model added there is available here without any change. */

#include "tunica_models.h"

#include <cstring>

using namespace Tunica;

extern "C" {

int tunica_model_count() { return NMODELS; }

const char *tunica_model_name(int m) { return (m >= 0 && m < NMODELS) ? registry()[m].name : nullptr; }

// number of anisotropic parameters of model m (each given as _c and _x), -1 if unknown
int tunica_model_nparam(int m) { return (m >= 0 && m < NMODELS) ? registry()[m].nparam : -1; }

const char *tunica_model_param(int m, int k)
{
  if (m < 0 || m >= NMODELS || k < 0 || k >= registry()[m].nparam) return nullptr;
  return registry()[m].params[k];
}

// 1 if model m keeps a contact state per pair (hysteresis)
int tunica_model_history(int m) { return (m >= 0 && m < NMODELS) ? registry()[m].history : -1; }

/* One pair of cells of radii ri, rj at centre distance x under contact model `name`, with
   its (already interpolated) parameters p[0..np-1], the cut ratio of models that take one,
   the neo-Hookean guard tguard and, for a history model, the pair's contact state before
   (`was_in_contact`; 2 = the first evaluation's rule). Writes the force (> 0 repulsive) and
   energy; returns a bit set (1: in contact, 2: on a guard branch), or -1 for an unknown model
   or a wrong number of parameters. */
int tunica_contact(const char *name, double x, double ri, double rj, const double *p, int np,
                   double cut, double tguard, int was_in_contact, double *force, double *energy)
{
  const int m = find_model(name);
  if (m < 0 || np != registry()[m].nparam) return -1;
  const PairGeometry g(x, ri, rj);
  Params q;
  for (int k = 0; k < np; ++k) q.p[k] = p[k];
  q.cut = cut;
  Settings s;
  s.tguard = tguard;
  int flags = 0;
  *force = *energy = 0.0;
  with_model(m, [&](auto model) {
    using M = decltype(model);
    const bool was = (was_in_contact == 2) ? M::starts_in_contact(g) : was_in_contact != 0;
    if (!M::in_contact(g, q, was)) return;
    const ForceEnergy fe = M::template force<true>(g, q, s);
    *force = fe.f;
    *energy = fe.u;
    flags = 1 | (fe.beyond ? 2 : 0);
  });
  return flags;
}

// wormlike chain at centre distance x with lmax (a length), kBT and zcont; returns 1 past zcont
int tunica_wlc(double x, double lmax, double kbt, double zcont, double *force, double *energy)
{
  const TunicaLaws::WLCForce fe = TunicaLaws::wlc<true>(x, lmax, kbt, zcont);
  *force = fe.f;
  *energy = fe.u;
  return fe.beyond ? 1 : 0;
}
}
