/* bond_style tunica/wlc: static wormlike-chain attraction between the cells that touch in the
   reference configuration, anisotropic by the reference bond orientation. */

#ifndef LMP_BOND_TUNICA_WLC_H
#define LMP_BOND_TUNICA_WLC_H

#include "bond.h"
#include "tunica_frame.h"

namespace LAMMPS_NS {

class BondTunicaWLC : public Bond {
 public:
  BondTunicaWLC(class LAMMPS *);
  ~BondTunicaWLC() override;
  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  double equilibrium_distance(int) override;
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;
  void write_restart_settings(FILE *) override;
  void read_restart_settings(FILE *) override;
  void write_data(FILE *) override;
  double single(int, double, int, int, double &) override;

  // statistics of the last compute() on this rank, reduced by compute tunica/wlc
  double nbeyond_local;    // bonds past the continuation threshold zcont
  double zmax_local;    // largest z = x / lmax

  double zcont, zerror;

 protected:
  double *kbt_c, *kbt_x, *lmax_c, *lmax_x;
  int *aniso;
  int any_aniso;
  int xref_index;
  int check_start;    // check every bond against lmax in the first compute() of a run
  Tunica::Frame frame;

  // what is constant per bond of the bond list: its interpolated lmax (a length), 1 / lmax,
  // kBT and the energy at x = Ri + Rj (the zero of the bond energy); recomputed only when the
  // neighbour build (which rebuilds the bond list) has run again, or after settings, coeff and
  // init_style (wcache_calls = -1)
  struct BondConst {
    double lmax, inv_lmax, kbt, u0;
  };
  BondConst *wcache;
  int wcache_max, wcache_n;
  bigint wcache_calls;

  void allocate();
  void update_cache();
  // EVMODE: 0 none; 1 virial (ev_tally); 2 energy and virial (ev_tally); 3 global energy
  // only, summed in the loop (what minimize asks for at every evaluation)
  template <int EVMODE> void eval();
  inline double weight(int i1, int i2, int type) const;
  void check_length(int i1, int i2, int type, double r, double lmax, double radsum) const;
};

}    // namespace LAMMPS_NS

#endif
