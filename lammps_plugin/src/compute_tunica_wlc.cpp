#include "compute_tunica_wlc.h"

#include "bond_tunica_wlc.h"

#include "error.h"
#include "force.h"
#include "update.h"

using namespace LAMMPS_NS;

ComputeTunicaWLC::ComputeTunicaWLC(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), bond(nullptr)
{
  if (narg != 3) error->all(FLERR, "compute tunica/wlc takes no arguments: compute ID group tunica/wlc");
  vector_flag = 1;
  size_vector = 2;
  extvector = 0;
  vector = new double[size_vector];
  vector[0] = vector[1] = 0.0;
}

ComputeTunicaWLC::~ComputeTunicaWLC() { delete[] vector; }

void ComputeTunicaWLC::init()
{
  bond = dynamic_cast<BondTunicaWLC *>(force->bond_match("tunica/wlc"));
  if (!bond) error->all(FLERR, "compute tunica/wlc needs bond_style tunica/wlc");
}

void ComputeTunicaWLC::compute_vector()
{
  invoked_vector = update->ntimestep;
  MPI_Allreduce(&bond->nbeyond_local, &vector[0], 1, MPI_DOUBLE, MPI_SUM, world);
  MPI_Allreduce(&bond->zmax_local, &vector[1], 1, MPI_DOUBLE, MPI_MAX, world);
}
