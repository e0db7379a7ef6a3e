#include "tunica_frame.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "lammps.h"
#include "utils.h"

#include <cstring>

using namespace LAMMPS_NS;

namespace Tunica {

int parse_frame(LAMMPS *lmp, const char *style, Frame &frame, int narg, char **arg, int iarg)
{
  if (iarg + 1 >= narg)
    lmp->error->all(FLERR, "{}: 'frame' needs 'axis ex ey ez' or 'cylinder nx ny nz px py pz'",
                    style);
  const std::string kind = arg[iarg + 1];
  int nvalues;
  if (kind == "axis") {
    frame.kind = Frame::AXIS;
    nvalues = 3;
  } else if (kind == "cylinder") {
    frame.kind = Frame::CYLINDER;
    nvalues = 6;
  } else {
    lmp->error->all(FLERR, "{}: unknown frame kind '{}' (expected axis or cylinder)", style, kind);
    return 0;
  }
  if (iarg + 2 + nvalues > narg)
    lmp->error->all(FLERR, "{}: frame {} needs {} numbers", style, kind, nvalues);
  double v[6];
  for (int k = 0; k < nvalues; ++k)
    v[k] = utils::numeric(FLERR, arg[iarg + 2 + k], false, lmp);
  const double len = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  if (!(len > 0.0) || !std::isfinite(len))
    lmp->error->all(FLERR, "{}: frame {} direction ({} {} {}) has zero length", style, kind, v[0],
                    v[1], v[2]);
  for (int k = 0; k < 3; ++k) frame.dir[k] = v[k] / len;
  for (int k = 0; k < 3; ++k) frame.origin[k] = (nvalues == 6) ? v[3 + k] : 0.0;
  return 2 + nvalues;
}

void record_reference_box(LAMMPS *lmp, Frame &frame)
{
  if (frame.have_lref) return;
  if (lmp->domain->triclinic && (lmp->domain->xperiodic || lmp->domain->yperiodic ||
                                 lmp->domain->zperiodic))
    lmp->error->all(FLERR, "tunica styles: anisotropy with a periodic triclinic box is not supported");
  const int per[3] = {lmp->domain->xperiodic, lmp->domain->yperiodic, lmp->domain->zperiodic};
  for (int k = 0; k < 3; ++k) frame.lref[k] = per[k] ? lmp->domain->prd[k] : 0.0;
  for (int k = 0; k < 3; ++k) frame.reflo[k] = per[k] ? lmp->domain->boxlo[k] : 0.0;
  frame.have_lref = 1;
}

void check_references_in_box(LAMMPS *lmp, const Frame &frame, int xref_index, const char *style)
{
  if (xref_index < 0) return;
  double **xref = lmp->atom->darray[xref_index];
  const int nlocal = lmp->atom->nlocal;
  for (int k = 0; k < 3; ++k) {
    if (frame.lref[k] <= 0.0) continue;
    const double tol = 1e-6 * frame.lref[k];
    const double lo = frame.reflo[k] - tol, hi = frame.reflo[k] + frame.lref[k] + tol;
    for (int i = 0; i < nlocal; ++i)
      if (!(xref[i][k] >= lo && xref[i][k] <= hi))
        lmp->error->one(FLERR, "{}: atom {} has its reference position {} = {} outside the "
                               "periodic reference box [{}, {}]: the reference configuration "
                               "must lie in the box it was made in",
                        style, lmp->atom->tag[i], "xyz"[k], xref[i][k], frame.reflo[k],
                        frame.reflo[k] + frame.lref[k]);
  }
}

void coincident_references(LAMMPS *lmp, const char *style, long tag1, long tag2,
                           const double *xref)
{
  lmp->error->one(FLERR, "{}: atoms {} and {} have the same reference position ({} {} {}): the "
                         "reference configuration is not set (a data file without its "
                         "Reference section? read it with: read_data FILE fix Reference NULL "
                         "Reference)", style, tag1, tag2, xref[0], xref[1], xref[2]);
  throw;    // unreachable: error->one does not return
}

void write_frame(FILE *fp, const Frame &frame)
{
  fwrite(&frame.kind, sizeof(int), 1, fp);
  fwrite(frame.dir, sizeof(double), 3, fp);
  fwrite(frame.origin, sizeof(double), 3, fp);
  fwrite(frame.lref, sizeof(double), 3, fp);
  fwrite(frame.reflo, sizeof(double), 3, fp);
  fwrite(&frame.have_lref, sizeof(int), 1, fp);
}

void read_frame(LAMMPS *lmp, FILE *fp, Frame &frame)
{
  if (lmp->comm->me == 0) {
    utils::sfread(FLERR, &frame.kind, sizeof(int), 1, fp, nullptr, lmp->error);
    utils::sfread(FLERR, frame.dir, sizeof(double), 3, fp, nullptr, lmp->error);
    utils::sfread(FLERR, frame.origin, sizeof(double), 3, fp, nullptr, lmp->error);
    utils::sfread(FLERR, frame.lref, sizeof(double), 3, fp, nullptr, lmp->error);
    utils::sfread(FLERR, frame.reflo, sizeof(double), 3, fp, nullptr, lmp->error);
    utils::sfread(FLERR, &frame.have_lref, sizeof(int), 1, fp, nullptr, lmp->error);
  }
  MPI_Bcast(&frame.kind, 1, MPI_INT, 0, lmp->world);
  MPI_Bcast(frame.dir, 3, MPI_DOUBLE, 0, lmp->world);
  MPI_Bcast(frame.origin, 3, MPI_DOUBLE, 0, lmp->world);
  MPI_Bcast(frame.lref, 3, MPI_DOUBLE, 0, lmp->world);
  MPI_Bcast(frame.reflo, 3, MPI_DOUBLE, 0, lmp->world);
  MPI_Bcast(&frame.have_lref, 1, MPI_INT, 0, lmp->world);
}

int find_reference_optional(LAMMPS *lmp)
{
  int flag, cols;
  const int index = lmp->atom->find_custom("xref", flag, cols);
  return (index >= 0 && flag == 1 && cols == 3) ? index : -1;
}

int find_reference(LAMMPS *lmp, const char *style)
{
  int flag, cols;
  const int index = lmp->atom->find_custom("xref", flag, cols);
  if (index < 0)
    lmp->error->all(FLERR,
                    "{}: anisotropic coefficients need the reference configuration: define "
                    "'fix Reference all property/atom d2_xref 3 i_layer ghost yes' before "
                    "read_data and read its 'Reference' section",
                    style);
  if (flag != 1 || cols != 3)
    lmp->error->all(FLERR, "{}: per-atom property xref must be a double array with 3 columns "
                           "(d2_xref 3)", style);
  // ghost atoms need their owner's reference position for pairs across ranks and boundaries
  int gflag, gcols, ghost;
  lmp->atom->find_custom_ghost("xref", gflag, gcols, ghost);
  if (!ghost)
    lmp->error->all(FLERR, "{}: the reference positions must reach ghost atoms: define them "
                           "with 'fix Reference all property/atom d2_xref 3 i_layer ghost yes'",
                    style);
  return index;
}

}    // namespace Tunica
