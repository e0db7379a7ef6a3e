/* compute ID group tunica/stiffness [delta h]: a Gershgorin bound on the largest eigenvalue of
   the stiffness matrix (the Hessian of the potential energy, 3N x 3N) of the current
   configuration, from every pair of the pair style and every bond of the bond style.

   Each interaction i-j with force F(r) along the centre line (> 0 repulsive) contributes the
   3 x 3 block K = k e e^T + g (I - e e^T), k = -dF/dr (radial stiffness), g = -F/r (geometric
   term), e = (x_i - x_j) / r, to the diagonal blocks of i and j and -K to the off-diagonal ones.
   The bound of row (i, a) is sum_b |H_ii,ab| + sum_{j != i} sum_b |H_ij,ab| (Gershgorin, each
   interaction's block counted on its own: a bond and a contact between the same two cells are
   two blocks, which only loosens the bound); dF/dr is a central difference of the styles'
   single() at r (1 +- delta), delta = 1e-6 by default.

   Output: global scalar = the largest row bound over the atoms of the group [force/distance]
   (lambda_max <= scalar), per-atom vector = each atom's largest row bound (0 outside the group).
   Over-damped explicit Euler (fix brownian, b dX/dt = F) is stable for dt < 2 b / lambda_max,
   so dt < 2 b / scalar is a safe step (inputs/protocols/dynamics). */

#ifndef LMP_COMPUTE_TUNICA_STIFFNESS_H
#define LMP_COMPUTE_TUNICA_STIFFNESS_H

#include "compute.h"

namespace LAMMPS_NS {

class ComputeTunicaStiffness : public Compute {
 public:
  ComputeTunicaStiffness(class LAMMPS *, int, char **);
  ~ComputeTunicaStiffness() override;
  void init() override;
  void init_list(int, class NeighList *) override;
  double compute_scalar() override;
  void compute_peratom() override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;
  double memory_usage() override;
  // 2 / sqrt(max_i lambda_G,i / m_i): a time step below the stability limit of explicit
  // (Verlet / symplectic Euler) integration for every mode, on the current configuration
  double stable_timestep();

 private:
  double delta;           // relative step of the central difference
  int nmax;
  double **acc;           // per atom: 6 components of the diagonal block, 3 off-diagonal row sums
  double *rowbound;       // per atom: largest row bound
  class NeighList *list;

  void accumulate();
  void add_block(int i, int j, const double *del, double r, double f, double dfdr, bool to_j);
};

}    // namespace LAMMPS_NS

#endif
