#include "compute_tunica_stiffness.h"

#include "atom.h"
#include "bond.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "pair.h"
#include "update.h"

#include <cmath>
#include <limits>
#include <cstring>

using namespace LAMMPS_NS;

static constexpr int NACC = 9;    // xx yy zz xy xz yz of the diagonal block, then 3 row sums

ComputeTunicaStiffness::ComputeTunicaStiffness(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), delta(1e-6), nmax(0), acc(nullptr), rowbound(nullptr),
    list(nullptr)
{
  int iarg = 3;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "delta") == 0) {
      if (iarg + 1 >= narg) error->all(FLERR, "compute tunica/stiffness: delta needs a value");
      delta = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(delta > 0.0 && delta < 0.1))
        error->all(FLERR, "compute tunica/stiffness: delta = {} must lie in (0,0.1)", arg[iarg + 1]);
      iarg += 2;
    } else {
      error->all(FLERR, "compute tunica/stiffness: unknown keyword '{}' (expected delta)", arg[iarg]);
    }
  }
  scalar_flag = 1;
  extscalar = 0;
  peratom_flag = 1;
  size_peratom_cols = 0;
  comm_reverse = NACC;
}

ComputeTunicaStiffness::~ComputeTunicaStiffness()
{
  memory->destroy(acc);
  memory->destroy(rowbound);
}

void ComputeTunicaStiffness::init()
{
  if (!force->pair && !force->bond)
    error->all(FLERR, "compute tunica/stiffness needs a pair style or a bond style");
  if (force->pair && !force->pair->single_enable)
    error->all(FLERR, "compute tunica/stiffness: pair style {} has no single() to differentiate",
               force->pair_style);
  if (force->pair) neighbor->add_request(this, NeighConst::REQ_OCCASIONAL);
}

void ComputeTunicaStiffness::init_list(int /*id*/, NeighList *ptr) { list = ptr; }

// K = k e e^T + g (I - e e^T) with k = -dF/dr, g = -F/r, e = del / r
void ComputeTunicaStiffness::add_block(int i, int j, const double *del, double r, double f,
                                       double dfdr, bool to_j)
{
  const double k = -dfdr, g = -f / r;
  double e[3] = {del[0] / r, del[1] / r, del[2] / r};
  double K[3][3];
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) K[a][b] = (k - g) * e[a] * e[b] + (a == b ? g : 0.0);
  double rows[3];
  for (int a = 0; a < 3; ++a) rows[a] = std::fabs(K[a][0]) + std::fabs(K[a][1]) + std::fabs(K[a][2]);
  const double d6[6] = {K[0][0], K[1][1], K[2][2], K[0][1], K[0][2], K[1][2]};
  for (int m = 0; m < 6; ++m) acc[i][m] += d6[m];
  for (int a = 0; a < 3; ++a) acc[i][6 + a] += rows[a];
  if (to_j) {
    for (int m = 0; m < 6; ++m) acc[j][m] += d6[m];
    for (int a = 0; a < 3; ++a) acc[j][6 + a] += rows[a];
  }
}

void ComputeTunicaStiffness::accumulate()
{
  if (atom->nmax > nmax) {
    memory->destroy(acc);
    memory->destroy(rowbound);
    nmax = atom->nmax;
    memory->create(acc, nmax, NACC, "tunica/stiffness:acc");
    memory->create(rowbound, nmax, "tunica/stiffness:rowbound");
    vector_atom = rowbound;
  }
  const int nlocal = atom->nlocal, nall = atom->nlocal + atom->nghost;
  for (int i = 0; i < nall; ++i)
    for (int m = 0; m < NACC; ++m) acc[i][m] = 0.0;
  double **x = atom->x;
  const double lo = 1.0 - delta, hi = 1.0 + delta;

  if (force->pair) {
    Pair *pair = force->pair;
    neighbor->build_one(list);
    const double *special_lj = force->special_lj, *special_coul = force->special_coul;
    const int newton_pair = force->newton_pair;
    int *type = atom->type;
    for (int ii = 0; ii < list->inum; ++ii) {
      const int i = list->ilist[ii];
      const int *jlist = list->firstneigh[i];
      for (int jj = 0; jj < list->numneigh[i]; ++jj) {
        int j = jlist[jj];
        const double flj = special_lj[sbmask(j)], fcoul = special_coul[sbmask(j)];
        j &= NEIGHMASK;
        const double del[3] = {x[i][0] - x[j][0], x[i][1] - x[j][1], x[i][2] - x[j][2]};
        const double rsq = del[0] * del[0] + del[1] * del[1] + del[2] * del[2];
        if (rsq >= pair->cutsq[type[i]][type[j]] || rsq <= 0.0) continue;
        const double r = std::sqrt(rsq);
        double f0, fp, fm;
        pair->single(i, j, type[i], type[j], rsq, fcoul, flj, f0);
        pair->single(i, j, type[i], type[j], rsq * hi * hi, fcoul, flj, fp);
        pair->single(i, j, type[i], type[j], rsq * lo * lo, fcoul, flj, fm);
        // single() gives F / r (force on i = del * fforce)
        const double dfdr = (fp * r * hi - fm * r * lo) / (2.0 * delta * r);
        add_block(i, j, del, r, f0 * r, dfdr, newton_pair || j < nlocal);
      }
    }
  }

  if (force->bond && atom->nbonds > 0) {
    Bond *bond = force->bond;
    const int newton_bond = force->newton_bond;
    int **bondlist = neighbor->bondlist;
    for (int n = 0; n < neighbor->nbondlist; ++n) {
      const int i = bondlist[n][0], j = bondlist[n][1], btype = bondlist[n][2];
      if (btype <= 0) continue;
      const double del[3] = {x[i][0] - x[j][0], x[i][1] - x[j][1], x[i][2] - x[j][2]};
      const double rsq = del[0] * del[0] + del[1] * del[1] + del[2] * del[2];
      if (rsq <= 0.0) continue;
      const double r = std::sqrt(rsq);
      double f0, fp, fm;
      bond->single(btype, rsq, i, j, f0);
      bond->single(btype, rsq * hi * hi, i, j, fp);
      bond->single(btype, rsq * lo * lo, i, j, fm);
      const double dfdr = (fp * r * hi - fm * r * lo) / (2.0 * delta * r);
      const bool own_i = newton_bond || i < nlocal, own_j = newton_bond || j < nlocal;
      if (own_i) add_block(i, j, del, r, f0 * r, dfdr, own_j);
      else if (own_j) add_block(j, i, del, r, f0 * r, dfdr, false);
    }
  }

  if (force->newton) comm->reverse_comm(this);

  int *mask = atom->mask;
  for (int i = 0; i < nlocal; ++i) {
    rowbound[i] = 0.0;
    if (!(mask[i] & groupbit)) continue;
    const double *q = acc[i];
    const double d[3][3] = {{q[0], q[3], q[4]}, {q[3], q[1], q[5]}, {q[4], q[5], q[2]}};
    for (int a = 0; a < 3; ++a) {
      const double row = std::fabs(d[a][0]) + std::fabs(d[a][1]) + std::fabs(d[a][2]) + q[6 + a];
      if (row > rowbound[i]) rowbound[i] = row;
    }
  }
}

double ComputeTunicaStiffness::compute_scalar()
{
  invoked_scalar = update->ntimestep;
  accumulate();
  double local = 0.0;
  for (int i = 0; i < atom->nlocal; ++i)
    if (rowbound[i] > local) local = rowbound[i];
  MPI_Allreduce(&local, &scalar, 1, MPI_DOUBLE, MPI_MAX, world);
  return scalar;
}

double ComputeTunicaStiffness::stable_timestep()
{
  // the occasional neighbour list exists once a run or minimize has initialised this compute
  if (force->pair && !list)
    error->all(FLERR, "compute tunica/stiffness {}: no run since it was defined (define it "
                      "before the run or minimize whose configuration it measures)", id);
  accumulate();
  const double *rmass = atom->rmass, *mass = atom->mass;
  const int *type = atom->type, *mask = atom->mask;
  double local = 0.0;
  for (int i = 0; i < atom->nlocal; ++i) {
    if (!(mask[i] & groupbit)) continue;
    const double m = rmass ? rmass[i] : mass[type[i]];
    if (m > 0.0 && rowbound[i] / m > local) local = rowbound[i] / m;
  }
  double omega2 = 0.0;
  MPI_Allreduce(&local, &omega2, 1, MPI_DOUBLE, MPI_MAX, world);
  return omega2 > 0.0 ? 2.0 / std::sqrt(omega2) : std::numeric_limits<double>::infinity();
}

void ComputeTunicaStiffness::compute_peratom()
{
  invoked_peratom = update->ntimestep;
  accumulate();
}

int ComputeTunicaStiffness::pack_reverse_comm(int n, int first, double *buf)
{
  int m = 0;
  for (int i = first; i < first + n; ++i)
    for (int k = 0; k < NACC; ++k) buf[m++] = acc[i][k];
  return m;
}

void ComputeTunicaStiffness::unpack_reverse_comm(int n, int *list_, double *buf)
{
  int m = 0;
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < NACC; ++k) acc[list_[i]][k] += buf[m++];
}

double ComputeTunicaStiffness::memory_usage() { return (double) nmax * (NACC + 1) * sizeof(double); }
