/* pair_style tunica: cell-cell contact by one of the contact models of tunica_models.h,
   optionally with wormlike-chain attraction between current neighbours, anisotropic by the
   reference orientation of each pair. */

#ifndef LMP_PAIR_TUNICA_H
#define LMP_PAIR_TUNICA_H

#include "pair.h"
#include "tunica_frame.h"
#include "tunica_models.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

class PairTunica : public Pair {
 public:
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

 protected:
  int model;           // index into Tunica::registry()
  int wlc_dynamic;     // wlc attraction between current neighbours (plastic variant)
  Tunica::Settings laws;
  Tunica::Frame frame;
  Tunica::Coeff **coeffs;
  double *maxrad;          // largest radius per atom type, for cutoffs
  int xref_index;          // per-atom reference positions (custom d2_xref), -1 if unused
  int any_aniso;
  int check_reference;    // the next compute() checks the reference positions first
  class FixTunicaContacts *contacts;    // contact state of a history model, else nullptr
  std::string contact_id;    // its fix ID: TUNICA_CONTACTS_<instance>, or the one in a restart

  // what is constant per pair of the neighbour list between two builds: the reference
  // orientation weights |cos alpha| (anisotropic coefficients), and for the exact neo-Hookean
  // model without wlc (nh_cache) the constants of its law (interpolated C, Rt, b, the force's
  // and the energy's prefactors); computed when the neighbour list has been rebuilt
  // (neighbor->ncalls changed), or after settings/coeff/init_style (wcache_calls = -1); entry
  // jj of local atom ilist[ii] is wcache[woffset[ii] + jj], ncache[woffset[ii] + jj]
  double *wcache;
  TunicaLaws::NeohookeanConst *ncache;
  int *woffset;
  bigint wcache_max, ncache_max;
  int woffset_max;
  bigint wcache_calls;
  int wcache_inum;
  int nh_cache;
  void update_cache();

  // the contact energies of one evaluation of the exact neo-Hookean model in EVMODE 3 (global
  // energy only, what minimize asks for): the force loop stores u = pref g(t) unevaluated,
  // g is then summed four pairs at a time (TunicaLaws::neohookean_g_series on a vector), and the
  // energies are added in the pair order with the halves of ev_tally: the same bits as
  // evaluating each pair's energy in the loop, at a quarter of the cost of g
  struct DeferredEnergy {
    std::vector<double> pref, t, g;
    std::vector<int> halves;              // 0: all of u; 1: u/2 (j a ghost); 2: u/2 twice
    std::vector<int> by_class[4];         // pair indices by TunicaLaws::neohookean_g_class
    void clear();
    void push(double pref, double t, int halves);
    double add_to(double esum);
  };
  DeferredEnergy deferred;

  const Tunica::ModelInfo &info() const { return Tunica::registry()[model]; }
  int nparam() const;    // coefficients per direction: model + attraction

  virtual void allocate();
  void check_references();
  // EVMODE: 0 no energy or virial; 1 virial (ev_tally); 2 energy and virial (ev_tally);
  // 3 global energy only, summed in the loop (what minimize asks for at every evaluation)
  template <class MODEL, bool ANISO, bool WLC, int EVMODE> void eval();
  template <class MODEL> void dispatch_eval();
  template <class MODEL, bool WLC>
  inline double pair_range(const Tunica::Coeff &c, double radi, double radj) const;
  template <class MODEL, bool WLC, bool ENERGY>
  inline double pair_force(const Tunica::PairGeometry &g, const Tunica::Params &q,
                           double &energy, int &ncontact, int &nbeyond) const;
  void coeff_to_line(FILE *, const Tunica::Coeff &) const;
};

}    // namespace LAMMPS_NS

#endif
