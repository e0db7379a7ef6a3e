/* pair_style tunica: cell-cell repulsion (hertz, neohookean, neohookean/taylor, pow, jkr),
   optionally with wormlike-chain attraction between current neighbours, anisotropic by the
   reference orientation of each pair. */

#ifndef LMP_PAIR_TUNICA_H
#define LMP_PAIR_TUNICA_H

#include "pair.h"
#include "tunica_frame.h"

namespace LAMMPS_NS {

class PairTunica : public Pair {
 public:
  enum Model { HERTZ = 0, NEOHOOKEAN, TAYLOR, POW, JKR, NMODELS };

  // coefficients of one type pair; "c" circumferential, "x" axial
  struct Coeff {
    double rep_c, rep_x;      // E (hertz, jkr), C (neohookean), k2 (pow)
    double gam_c, gam_x;      // JKR surface energy gamma
    double kbt_c, kbt_x;      // wlc kBT (dynamic attraction only)
    double lmax_c, lmax_x;    // wlc lmax / (Ri + Rj)
    double cut_ratio;         // pow cutoff / (Ri + Rj)
    double range_ratio;       // interaction range / (Ri + Rj)
    int aniso;                // 1 if any parameter differs between c and x
  };

  PairTunica(class LAMMPS *);
  ~PairTunica() override;
  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  double init_one(int, int) override;
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;
  void write_restart_settings(FILE *) override;
  void read_restart_settings(FILE *) override;
  void write_data(FILE *) override;
  void write_data_all(FILE *) override;
  double single(int, int, int, int, double, double, double, double &) override;
  void *extract(const char *, int &) override;
  double memory_usage() override;

  // one pair: force (> 0 repulsive) and energy; used by compute() and single()
  // `contact` is the JKR contact state of the pair (other models ignore it)
  template <int MODEL, bool WLC, bool ENERGY>
  inline void pair_force(const Coeff &c, double r, double radi, double radj, double wcirc,
                         bool contact, double &fmag, double &energy, int &ncontact,
                         int &nbeyond) const;

 protected:
  int model;
  int wlc_dynamic;     // wlc attraction between current neighbours (plastic variant)
  double zcont;        // wlc continuation threshold
  double tguard;       // neo-Hookean pole guard, t = a / (3 pi Rt / 4)
  Tunica::Frame frame;
  Coeff **coeffs;
  double *maxrad;      // largest radius per atom type, for cutoffs
  int xref_index;      // per-atom reference positions (custom d2_xref), -1 if unused
  int any_aniso;
  class FixTunicaContacts *contacts;    // JKR contact state, nullptr for other models
  double nbroken;                       // JKR contacts separated on this rank, cumulative

  virtual void allocate();
  template <int MODEL, bool ANISO, bool WLC, int EVMODE> void eval();
  template <int MODEL> void dispatch_eval(int eflag, int vflag);
  void coeff_to_line(FILE *, const Coeff &) const;
  bool jkr_starts_in_contact(double d, double radsum) const;
  double jkr_max_gap(int i, int j) const;
};

}    // namespace LAMMPS_NS

#endif
