/* compute ID group tunica/wlc: global vector of bond tunica/wlc statistics from the last force
   evaluation: [1] bonds beyond the continuation threshold zcont, [2] largest z = x / lmax. */

#ifndef LMP_COMPUTE_TUNICA_WLC_H
#define LMP_COMPUTE_TUNICA_WLC_H

#include "compute.h"

namespace LAMMPS_NS {

class ComputeTunicaWLC : public Compute {
 public:
  ComputeTunicaWLC(class LAMMPS *, int, char **);
  ~ComputeTunicaWLC() override;
  void init() override;
  void compute_vector() override;

 private:
  class BondTunicaWLC *bond;
};

}    // namespace LAMMPS_NS

#endif
