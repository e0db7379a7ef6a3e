#include "bond_tunica_wlc.h"

#include "tunica_laws.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "neighbor.h"
#include "utils.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace TunicaLaws;

BondTunicaWLC::BondTunicaWLC(LAMMPS *lmp) : Bond(lmp)
{
  writedata = 1;
  zcont = 0.95;
  zerror = 0.0;
  kbt_c = kbt_x = lmax_c = lmax_x = nullptr;
  aniso = nullptr;
  any_aniso = 0;
  xref_index = -1;
  check_start = 1;
  nbeyond_local = 0.0;
  zmax_local = 0.0;
  wcache = nullptr;
  wcache_max = wcache_n = 0;
  wcache_calls = -1;
}

BondTunicaWLC::~BondTunicaWLC()
{
  memory->sfree(wcache);
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(kbt_c);
    memory->destroy(kbt_x);
    memory->destroy(lmax_c);
    memory->destroy(lmax_x);
    memory->destroy(aniso);
  }
}

void BondTunicaWLC::allocate()
{
  allocated = 1;
  const int n = atom->nbondtypes + 1;
  memory->create(kbt_c, n, "bond:kbt_c");
  memory->create(kbt_x, n, "bond:kbt_x");
  memory->create(lmax_c, n, "bond:lmax_c");
  memory->create(lmax_x, n, "bond:lmax_x");
  memory->create(aniso, n, "bond:aniso");
  memory->create(setflag, n, "bond:setflag");
  for (int i = 0; i < n; i++) {
    setflag[i] = 0;
    aniso[i] = 0;
    kbt_c[i] = kbt_x[i] = lmax_c[i] = lmax_x[i] = 0.0;
  }
}

inline double BondTunicaWLC::weight(int i1, int i2, int type) const
{
  if (!aniso[type]) return 0.0;
  double **xref = atom->darray[xref_index];
  return frame.weight(xref[i1], xref[i2]);
}

/* ---------------------------------------------------------------------- */

void BondTunicaWLC::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  // global energy alone (what minimize asks for at every evaluation) is summed in the loop;
  // per-atom energy or any virial go through ev_tally
  int evmode = evflag ? (eflag_either ? 2 : 1) : 0;
  if (evmode == 2 && eflag_global && !eflag_atom && !vflag_either) evmode = 3;
  update_cache();
  if (evmode == 0) eval<0>();
  else if (evmode == 1) eval<1>();
  else if (evmode == 2) eval<2>();
  else eval<3>();
}

void BondTunicaWLC::update_cache()
{
  const int nbondlist = neighbor->nbondlist;
  if (neighbor->ncalls == wcache_calls && nbondlist == wcache_n) return;
  if (nbondlist > wcache_max) {
    wcache_max = nbondlist + nbondlist / 8;
    memory->sfree(wcache);
    wcache = (BondConst *) memory->smalloc(sizeof(BondConst) * wcache_max, "bond:wcache");
  }
  int **bondlist = neighbor->bondlist;
  const double *const radius = atom->radius;
  for (int n = 0; n < nbondlist; n++) {
    const int i1 = bondlist[n][0], i2 = bondlist[n][1], type = bondlist[n][2];
    const double wcirc = weight(i1, i2, type);
    const double radsum = radius[i1] + radius[i2];
    BondConst &b = wcache[n];
    b.lmax = interpolate(lmax_c[type], lmax_x[type], wcirc) * radsum;
    b.inv_lmax = 1.0 / b.lmax;
    b.kbt = interpolate(kbt_c[type], kbt_x[type], wcirc);
    b.u0 = wlc<true>(radsum, b.lmax, b.inv_lmax, b.kbt, zcont).u;
  }
  wcache_n = nbondlist;
  wcache_calls = neighbor->ncalls;
}

template <int EVMODE> void BondTunicaWLC::eval()
{
  double **x = atom->x;
  double **f = atom->f;
  int **bondlist = neighbor->bondlist;
  const int nbondlist = neighbor->nbondlist;
  const int nlocal = atom->nlocal;
  const int newton_bond = force->newton_bond;
  const double *const radius = atom->radius;
  constexpr bool ENERGY = EVMODE >= 2;

  // EVMODE 3: the energy, added in the order and with the halves ev_tally would add it (so the
  // sum is the same to the last bit)
  double nbeyond = 0.0, zmax = 0.0, esum = energy;
  for (int n = 0; n < nbondlist; n++) {
    const int i1 = bondlist[n][0];
    const int i2 = bondlist[n][1];
    const BondConst &b = wcache[n];

    const double delx = x[i1][0] - x[i2][0];
    const double dely = x[i1][1] - x[i2][1];
    const double delz = x[i1][2] - x[i2][2];
    const double r = std::sqrt(delx * delx + dely * dely + delz * delz);
    const WLCForce fe = wlc<ENERGY>(r, b.lmax, b.inv_lmax, b.kbt, zcont);

    // statistics count each bond once, also when newton off duplicates it across ranks
    const bool both = newton_bond || (i1 < nlocal && i2 < nlocal);
    const double z = r * b.inv_lmax;
    if (z > zmax) zmax = z;
    if (fe.beyond) nbeyond += both ? 1.0 : 0.5;
    if (check_start) check_length(i1, i2, bondlist[n][2], r, b.lmax, radius[i1] + radius[i2]);
    if (zerror > 0.0 && z > zerror)
      error->one(FLERR, "bond tunica/wlc: bond between atoms {} and {} stretched to z = x/lmax "
                        "= {} beyond zerror = {}", atom->tag[i1], atom->tag[i2], z, zerror);

    const double fbond = fe.f_over_x;
    if (newton_bond || i1 < nlocal) {
      f[i1][0] += delx * fbond;
      f[i1][1] += dely * fbond;
      f[i1][2] += delz * fbond;
    }
    if (newton_bond || i2 < nlocal) {
      f[i2][0] -= delx * fbond;
      f[i2][1] -= dely * fbond;
      f[i2][2] -= delz * fbond;
    }
    // zero energy at contact, x = Ri + Rj: keeps the total energy well scaled
    if constexpr (EVMODE == 3) {
      const double ebond = fe.u - b.u0;
      if (newton_bond) {
        esum += ebond;
      } else {
        if (i1 < nlocal) esum += 0.5 * ebond;
        if (i2 < nlocal) esum += 0.5 * ebond;
      }
    } else if constexpr (EVMODE != 0) {
      const double ebond = ENERGY ? fe.u - b.u0 : 0.0;
      ev_tally(i1, i2, nlocal, newton_bond, ebond, fbond, delx, dely, delz);
    }
  }
  if (EVMODE == 3) energy = esum;
  nbeyond_local = nbeyond;
  zmax_local = zmax;
  check_start = 0;
}

// A bond must be shorter than its lmax in the configuration it was made in: the reference
// configuration when there is one, else the positions at the start of the run.
void BondTunicaWLC::check_length(int i1, int i2, int type, double r, double lmax,
                                 double radsum) const
{
  double length = r;
  const char *where = "at the start of the run";
  if (xref_index >= 0) {
    double **xref = atom->darray[xref_index];
    double dr[3];
    length = std::sqrt(frame.ref_delta(xref[i1], xref[i2], dr));
    where = "in the reference configuration";
    if (!(length > 1e-9 * radsum))
      Tunica::coincident_references(lmp, "bond tunica/wlc", atom->tag[i1], atom->tag[i2],
                                    xref[i1]);
  }
  if (length >= lmax)
    error->one(FLERR, "bond tunica/wlc: bond type {} between atoms {} and {} is {} long {}, "
                      "not shorter than its lmax = {} (lmax ratio {} x radii sum {}); increase "
                      "lmax", type, atom->tag[i1], atom->tag[i2], length, where, lmax,
               lmax / radsum, radsum);
}

/* ----------------------------------------------------------------------
   bond_style tunica/wlc [frame ...] [zcont z] [zerror z]
------------------------------------------------------------------------- */

void BondTunicaWLC::settings(int narg, char **arg)
{
  wcache_calls = -1;
  zcont = 0.95;
  zerror = 0.0;
  // a new frame, but the reference box stays the one recorded at the first run: redefining
  // the style after the box deformed must not change reference orientations
  frame = Tunica::Frame().with_reference_box_of(frame);
  int iarg = 0;
  while (iarg < narg) {
    const std::string key = arg[iarg];
    if (key == "frame") {
      iarg += Tunica::parse_frame(lmp, "bond_style tunica/wlc", frame, narg, arg, iarg);
    } else if (key == "zcont" || key == "zerror") {
      if (iarg + 1 >= narg) error->all(FLERR, "bond_style tunica/wlc: '{}' needs a value", key);
      const double v = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (key == "zcont") {
        if (!(v > 0.0 && v < 1.0))
          error->all(FLERR, "bond_style tunica/wlc: zcont = {} must lie in (0, 1)", v);
        zcont = v;
      } else {
        if (!(v > 0.0) || !std::isfinite(v))
          error->all(FLERR, "bond_style tunica/wlc: zerror = {} must be positive", v);
        zerror = v;
      }
      iarg += 2;
    } else {
      error->all(FLERR, "bond_style tunica/wlc: unknown keyword '{}' (expected frame, zcont, "
                        "zerror)", key);
    }
  }
}

/* bond_coeff N kBT_c kBT_x lmax_c lmax_x   (lmax as a ratio to Ri + Rj) */

void BondTunicaWLC::coeff(int narg, char **arg)
{
  if (narg != 5)
    error->all(FLERR, "bond_coeff for bond tunica/wlc: got {} arguments, expected: N kBT_c kBT_x "
                      "lmax_c lmax_x", narg);
  if (!allocated) allocate();
  int ilo, ihi;
  utils::bounds(FLERR, arg[0], 1, atom->nbondtypes, ilo, ihi, error);

  static const char *const names[4] = {"kBT_c", "kBT_x", "lmax_c", "lmax_x"};
  double v[4];
  for (int k = 0; k < 4; k++) {
    v[k] = utils::numeric(FLERR, arg[k + 1], false, lmp);
    if (!(v[k] > 0.0) || !std::isfinite(v[k]))
      error->all(FLERR, "bond_coeff {}: {} = {} must be positive", arg[0], names[k], arg[k + 1]);
  }
  for (int k = 2; k < 4; k++)
    if (v[k] <= 1.0)
      error->all(FLERR, "bond_coeff {}: {} = {} must exceed 1 (lmax is a ratio to Ri + Rj and "
                        "bonded cells start touching, at ratio 1)", arg[0], names[k], v[k]);

  check_start = 1;    // new coefficients: check the bonds against lmax at the next run
  wcache_calls = -1;
  int count = 0;
  for (int i = ilo; i <= ihi; i++) {
    kbt_c[i] = v[0];
    kbt_x[i] = v[1];
    lmax_c[i] = v[2];
    lmax_x[i] = v[3];
    aniso[i] = (v[0] != v[1]) || (v[2] != v[3]);
    setflag[i] = 1;
    count++;
  }
  if (count == 0) error->all(FLERR, "bond_coeff {}: no bond types selected", arg[0]);
}

void BondTunicaWLC::init_style()
{
  if (!atom->radius_flag)
    error->all(FLERR, "bond tunica/wlc needs a per-atom radius: use an atom style with radius, "
                      "e.g. atom_style bpm/sphere");
  any_aniso = 0;
  for (int i = 1; i <= atom->nbondtypes; i++)
    if (setflag[i] && aniso[i]) any_aniso = 1;
  xref_index = any_aniso ? Tunica::find_reference(lmp, "bond tunica/wlc")
                         : Tunica::find_reference_optional(lmp);
  if (xref_index >= 0) {
    Tunica::record_reference_box(lmp, frame);
    Tunica::check_references_in_box(lmp, frame, xref_index, "bond tunica/wlc");
  }
  wcache_calls = -1;
}

double BondTunicaWLC::equilibrium_distance(int /*i*/)
{
  // the rest length depends on the radii of the bonded cells and on the repulsion; there is
  // no single per-type value
  return 0.0;
}

/* ---------------------------------------------------------------------- */

void BondTunicaWLC::write_restart_settings(FILE *fp)
{
  fwrite(&zcont, sizeof(double), 1, fp);
  fwrite(&zerror, sizeof(double), 1, fp);
  Tunica::write_frame(fp, frame);
}

void BondTunicaWLC::read_restart_settings(FILE *fp)
{
  if (comm->me == 0) {
    utils::sfread(FLERR, &zcont, sizeof(double), 1, fp, nullptr, error);
    utils::sfread(FLERR, &zerror, sizeof(double), 1, fp, nullptr, error);
  }
  MPI_Bcast(&zcont, 1, MPI_DOUBLE, 0, world);
  MPI_Bcast(&zerror, 1, MPI_DOUBLE, 0, world);
  Tunica::read_frame(lmp, fp, frame);
}

void BondTunicaWLC::write_restart(FILE *fp)
{
  write_restart_settings(fp);
  const int n = atom->nbondtypes + 1;
  fwrite(&kbt_c[1], sizeof(double), n - 1, fp);
  fwrite(&kbt_x[1], sizeof(double), n - 1, fp);
  fwrite(&lmax_c[1], sizeof(double), n - 1, fp);
  fwrite(&lmax_x[1], sizeof(double), n - 1, fp);
}

void BondTunicaWLC::read_restart(FILE *fp)
{
  read_restart_settings(fp);
  allocate();
  const int n = atom->nbondtypes;
  if (comm->me == 0) {
    utils::sfread(FLERR, &kbt_c[1], sizeof(double), n, fp, nullptr, error);
    utils::sfread(FLERR, &kbt_x[1], sizeof(double), n, fp, nullptr, error);
    utils::sfread(FLERR, &lmax_c[1], sizeof(double), n, fp, nullptr, error);
    utils::sfread(FLERR, &lmax_x[1], sizeof(double), n, fp, nullptr, error);
  }
  MPI_Bcast(&kbt_c[1], n, MPI_DOUBLE, 0, world);
  MPI_Bcast(&kbt_x[1], n, MPI_DOUBLE, 0, world);
  MPI_Bcast(&lmax_c[1], n, MPI_DOUBLE, 0, world);
  MPI_Bcast(&lmax_x[1], n, MPI_DOUBLE, 0, world);
  for (int i = 1; i <= n; i++) {
    setflag[i] = 1;
    aniso[i] = (kbt_c[i] != kbt_x[i]) || (lmax_c[i] != lmax_x[i]);
  }
}

void BondTunicaWLC::write_data(FILE *fp)
{
  for (int i = 1; i <= atom->nbondtypes; i++)
    fmt::print(fp, "{} {:.17g} {:.17g} {:.17g} {:.17g}\n", i, kbt_c[i], kbt_x[i], lmax_c[i],
               lmax_x[i]);
}

double BondTunicaWLC::single(int type, double rsq, int i, int j, double &fforce)
{
  // bond_write calls single(type, rsq, 0, 0, ...) (or with the atom types it is given)
  if (std::max(i, j) >= atom->nlocal + atom->nghost)
    error->one(FLERR, "bond tunica/wlc: single() needs the radii of atoms {} and {}, but only {} "
                      "atoms are present (bond_write uses the first atom)", i, j,
               atom->nlocal + atom->nghost);
  const double r = std::sqrt(rsq);
  const double radsum = atom->radius[i] + atom->radius[j];
  const double wcirc = (xref_index >= 0) ? weight(i, j, type) : 0.0;
  const double lmax = interpolate(lmax_c[type], lmax_x[type], wcirc) * radsum;
  const double kbt = interpolate(kbt_c[type], kbt_x[type], wcirc);
  const WLCForce fe = wlc<true>(r, lmax, kbt, zcont);
  fforce = fe.f_over_x;
  return fe.u - wlc<true>(radsum, lmax, kbt, zcont).u;
}
