/* A C interface to the force laws, so the tests can call the very functions the styles use. */

#include "tunica_laws.h"

using namespace TunicaLaws;

extern "C" {

// model: 0 hertz, 1 neohookean, 2 neohookean/taylor, 3 pow (x, xc = extra), 4 jkr
// (extra = gamma), 5 wlc (x, lmax = extra, zcont = extra2); returns 1 on a guard branch.
int tunica_law(int model, double x, double ri, double rj, double p, double extra, double extra2,
               double *force, double *energy)
{
  const double radsum = ri + rj;
  const double d = radsum - x;
  const double rt = ri * rj / radsum;
  ForceEnergy fe;
  switch (model) {
    case 0: fe = hertz<true>(d, rt, p); break;
    case 1: fe = neohookean<true>(d, rt, p, extra); break;
    case 2: fe = neohookean_taylor<true>(d, rt, p); break;
    case 3: fe = power_law<true>(x, extra, p); break;
    case 4: fe = jkr<true>(d, rt, p, extra); break;
    case 5: fe = wlc<true>(x, extra, p, extra2); break;
    default: return -1;
  }
  *force = fe.f;
  *energy = fe.u;
  return fe.beyond ? 1 : 0;
}

}
