#include "pair_tunica.h"

#include "fix_tunica_contacts.h"

#include "tunica_laws.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "utils.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace TunicaLaws;

static const char *const model_names[PairTunica::NMODELS] = {"hertz", "neohookean",
                                                             "neohookean/taylor", "pow", "jkr"};
// name of the repulsion parameter of each model, for error messages and docs
static const char *const rep_names[PairTunica::NMODELS] = {"E", "C", "C", "k2", "E"};

PairTunica::PairTunica(LAMMPS *lmp) : Pair(lmp)
{
  writedata = 1;
  single_enable = 1;
  restartinfo = 1;
  model = NEOHOOKEAN;
  wlc_dynamic = 0;
  zcont = 0.95;
  tguard = 0.9;
  coeffs = nullptr;
  maxrad = nullptr;
  xref_index = -1;
  any_aniso = 0;
  contacts = nullptr;
  nbroken = 0.0;
  // thermo access via compute pair: [1] pairs in contact, [2] pairs on a guard or
  // continuation branch (neo-Hookean pole guard, wlc past zcont, pow near x = 0),
  // [3] JKR contacts that separated since the pair style was defined (cumulative)
  nextra = 3;
  pvector = new double[nextra];
  pvector[0] = pvector[1] = pvector[2] = 0.0;
}

PairTunica::~PairTunica()
{
  delete[] pvector;
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
    memory->destroy(coeffs);
    memory->destroy(maxrad);
  }
}

void PairTunica::allocate()
{
  allocated = 1;
  const int n = atom->ntypes + 1;
  memory->create(setflag, n, n, "pair:setflag");
  memory->create(cutsq, n, n, "pair:cutsq");
  memory->create(coeffs, n, n, "pair:coeffs");
  memory->create(maxrad, n, "pair:maxrad");
  for (int i = 0; i < n; i++) {
    maxrad[i] = 0.0;
    for (int j = 0; j < n; j++) {
      setflag[i][j] = 0;
      memset(&coeffs[i][j], 0, sizeof(Coeff));
    }
  }
}

/* ---------------------------------------------------------------------- */

template <int MODEL, bool WLC, bool ENERGY>
inline void PairTunica::pair_force(const Coeff &c, double r, double radi, double radj,
                                   double wcirc, bool contact, double &fmag, double &energy,
                                   int &ncontact, int &nbeyond) const
{
  const double radsum = radi + radj;
  fmag = 0.0;
  energy = 0.0;
  if (MODEL == POW) {
    const double xc = c.cut_ratio * radsum;
    if (r < xc) {
      const ForceEnergy fe = power_law<ENERGY>(r, xc, interpolate(c.rep_c, c.rep_x, wcirc));
      fmag = fe.f;
      energy = fe.u;
      ++ncontact;
      if (fe.beyond) ++nbeyond;
    }
  } else if (MODEL == JKR) {
    if (contact) {
      const double rt = radi * radj / radsum;
      const ForceEnergy fe = jkr<ENERGY>(radsum - r, rt, interpolate(c.rep_c, c.rep_x, wcirc),
                                         interpolate(c.gam_c, c.gam_x, wcirc));
      fmag = fe.f;
      energy = fe.u;
      ++ncontact;
    }
  } else {
    const double d = radsum - r;
    if (d > 0.0) {
      const double rt = radi * radj / radsum;
      const double p = interpolate(c.rep_c, c.rep_x, wcirc);
      ForceEnergy fe;
      if (MODEL == HERTZ) fe = hertz<ENERGY>(d, rt, p);
      if (MODEL == NEOHOOKEAN) fe = neohookean<ENERGY>(d, rt, p, tguard);
      if (MODEL == TAYLOR) fe = neohookean_taylor<ENERGY>(d, rt, p);
      fmag = fe.f;
      energy = fe.u;
      ++ncontact;
      if (fe.beyond) ++nbeyond;
    }
  }
  if (WLC) {
    const double lmax = interpolate(c.lmax_c, c.lmax_x, wcirc) * radsum;
    if (r < lmax) {
      const double kbt = interpolate(c.kbt_c, c.kbt_x, wcirc);
      const WLCForce fe = wlc<ENERGY>(r, lmax, kbt, zcont);
      fmag += fe.f;
      // shift so the energy is continuous (zero) at the range lmax
      if (ENERGY) energy += fe.u - wlc<true>(lmax, lmax, kbt, zcont).u;
      if (fe.beyond) ++nbeyond;
    }
  }
}

/* ---------------------------------------------------------------------- */

void PairTunica::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  switch (model) {
    case HERTZ:
      dispatch_eval<HERTZ>(eflag, vflag);
      break;
    case NEOHOOKEAN:
      dispatch_eval<NEOHOOKEAN>(eflag, vflag);
      break;
    case TAYLOR:
      dispatch_eval<TAYLOR>(eflag, vflag);
      break;
    case POW:
      dispatch_eval<POW>(eflag, vflag);
      break;
    case JKR:
      dispatch_eval<JKR>(eflag, vflag);
      break;
  }
  if (vflag_fdotr) virial_fdotr_compute();
}

template <int MODEL> void PairTunica::dispatch_eval(int eflag, int /*vflag*/)
{
  const int evmode = evflag ? (eflag ? 2 : 1) : 0;
  const int key = (any_aniso ? 1 : 0) * 6 + (wlc_dynamic ? 1 : 0) * 3 + evmode;
  switch (key) {
    case 0: eval<MODEL, false, false, 0>(); break;
    case 1: eval<MODEL, false, false, 1>(); break;
    case 2: eval<MODEL, false, false, 2>(); break;
    case 3: eval<MODEL, false, true, 0>(); break;
    case 4: eval<MODEL, false, true, 1>(); break;
    case 5: eval<MODEL, false, true, 2>(); break;
    case 6: eval<MODEL, true, false, 0>(); break;
    case 7: eval<MODEL, true, false, 1>(); break;
    case 8: eval<MODEL, true, false, 2>(); break;
    case 9: eval<MODEL, true, true, 0>(); break;
    case 10: eval<MODEL, true, true, 1>(); break;
    case 11: eval<MODEL, true, true, 2>(); break;
  }
}

template <int MODEL, bool ANISO, bool WLC, int EVMODE> void PairTunica::eval()
{
  double **x = atom->x;
  double **f = atom->f;
  const double *const radius = atom->radius;
  const int *const type = atom->type;
  double **xref = ANISO ? atom->darray[xref_index] : nullptr;
  const int nlocal = atom->nlocal;
  // JKR uses a newton-off list: both ranks of a pair that spans them evaluate it and update
  // the contact state of their own atom identically, with no communication
  const int newton_pair = (MODEL == JKR) ? 0 : force->newton_pair;
  const tagint *const tag = atom->tag;
  FixTunicaContacts *const state = contacts;
  const bool first = (MODEL == JKR) && !state->initialized;
  if (MODEL == JKR) state->begin_update(nlocal);
  double nbroken_now = 0.0;

  const int inum = list->inum;
  const int *const ilist = list->ilist;
  const int *const numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;

  int ncontact_local = 0, nbeyond_local = 0;    // pairs with j owned, or counted once (newton)
  int ncontact_ghost = 0, nbeyond_ghost = 0;    // pairs with a ghost j under newton off

  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    const double xtmp = x[i][0], ytmp = x[i][1], ztmp = x[i][2];
    const double radi = radius[i];
    const Coeff *const ci = coeffs[type[i]];
    const int *const jlist = firstneigh[i];
    const int jnum = numneigh[i];
    double fxtmp = 0.0, fytmp = 0.0, fztmp = 0.0;

    for (int jj = 0; jj < jnum; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const double delx = xtmp - x[j][0];
      const double dely = ytmp - x[j][1];
      const double delz = ztmp - x[j][2];
      const double rsq = delx * delx + dely * dely + delz * delz;
      const Coeff &c = ci[type[j]];
      const double radj = radius[j];
      const double range = c.range_ratio * (radi + radj);
      if (MODEL != JKR && rsq >= range * range) continue;

      const double r = std::sqrt(rsq);
      const double wcirc = (ANISO && c.aniso) ? frame.weight(xref[i], xref[j]) : 0.0;
      const bool once = newton_pair || j < nlocal;
      bool contact = false;
      if (MODEL == JKR) {
        // hysteresis: a pair comes into contact at d >= 0 and separates at d < d_cr
        const double radsum = radi + radj, d = radsum - r;
        const bool was = first ? jkr_starts_in_contact(d, radsum) : state->in_contact(i, tag[j]);
        if (was) {
          const double rt = radi * radj / radsum;
          contact = d >= jkr_dcr(rt, interpolate(c.rep_c, c.rep_x, wcirc),
                                 interpolate(c.gam_c, c.gam_x, wcirc));
          if (!contact) nbroken_now += once ? 1.0 : 0.5;
        } else {
          contact = d >= 0.0;
        }
        if (!contact) continue;
        state->mark(i, tag[j]);
        if (j < nlocal) state->mark(j, tag[i]);
      }
      double fmag, evdwl;
      pair_force<MODEL, WLC, EVMODE == 2>(c, r, radi, radj, wcirc, contact, fmag, evdwl,
                                          once ? ncontact_local : ncontact_ghost,
                                          once ? nbeyond_local : nbeyond_ghost);
      // coincident centres have no direction: no force rather than inf * 0
      const double fpair = (r > 0.0) ? fmag / r : 0.0;

      fxtmp += delx * fpair;
      fytmp += dely * fpair;
      fztmp += delz * fpair;
      if (once) {
        f[j][0] -= delx * fpair;
        f[j][1] -= dely * fpair;
        f[j][2] -= delz * fpair;
      }
      if (EVMODE) ev_tally(i, j, nlocal, newton_pair, evdwl, 0.0, fpair, delx, dely, delz);
    }
    f[i][0] += fxtmp;
    f[i][1] += fytmp;
    f[i][2] += fztmp;
  }
  if (MODEL == JKR) state->end_update(nlocal);
  nbroken += nbroken_now;
  pvector[0] = ncontact_local + 0.5 * ncontact_ghost;
  pvector[1] = nbeyond_local + 0.5 * nbeyond_ghost;
  pvector[2] = nbroken;
}

// At the first evaluation, the pairs touching in the initial configuration are in contact;
// the tolerance absorbs the rounding of lattice positions
bool PairTunica::jkr_starts_in_contact(double d, double radsum) const
{
  return d >= -1e-9 * radsum;
}

// widest gap |d_cr| a contact between types i and j can sustain, for the cutoff
double PairTunica::jkr_max_gap(int i, int j) const
{
  const Coeff &c = coeffs[i][j];
  const double rt = maxrad[i] * maxrad[j] / (maxrad[i] + maxrad[j]);
  return -jkr_dcr(rt, std::min(c.rep_c, c.rep_x), std::max(c.gam_c, c.gam_x));
}

/* ---------------------------------------------------------------------- */

void PairTunica::settings(int narg, char **arg)
{
  if (narg < 1)
    error->all(FLERR, "Illegal pair_style tunica command: expected a model "
                      "(hertz, neohookean, neohookean/taylor, pow, jkr)");
  int newmodel = -1;
  for (int m = 0; m < NMODELS; m++)
    if (strcmp(arg[0], model_names[m]) == 0) newmodel = m;
  if (newmodel < 0)
    error->all(FLERR, "pair_style tunica: unknown model '{}' (expected hertz, neohookean, "
                      "neohookean/taylor, pow or jkr)", arg[0]);
  int newwlc = 0;
  zcont = 0.95;
  tguard = 0.9;
  // a new frame, but the reference box stays the one recorded at the first run: redefining
  // the style after the box deformed must not change reference orientations
  frame = Tunica::Frame().with_reference_box_of(frame);
  int iarg = 1;
  while (iarg < narg) {
    const std::string key = arg[iarg];
    if (key == "frame") {
      iarg += Tunica::parse_frame(lmp, "pair_style tunica", frame, narg, arg, iarg);
    } else if (key == "wlc") {
      if (iarg + 1 >= narg) error->all(FLERR, "pair_style tunica: 'wlc' needs yes or no");
      newwlc = utils::logical(FLERR, arg[iarg + 1], false, lmp);
      iarg += 2;
    } else if (key == "zcont") {
      if (iarg + 1 >= narg) error->all(FLERR, "pair_style tunica: 'zcont' needs a value");
      zcont = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(zcont > 0.0 && zcont < 1.0))
        error->all(FLERR, "pair_style tunica: zcont = {} must lie in (0, 1)", zcont);
      iarg += 2;
    } else if (key == "tguard") {
      if (iarg + 1 >= narg) error->all(FLERR, "pair_style tunica: 'tguard' needs a value");
      tguard = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(tguard > 0.0 && tguard < 1.0))
        error->all(FLERR, "pair_style tunica: tguard = {} must lie in (0, 1)", tguard);
      iarg += 2;
    } else {
      error->all(FLERR, "pair_style tunica: unknown keyword '{}' (expected frame, wlc, zcont, "
                        "tguard)", key);
    }
  }
  // a different coefficient layout invalidates coefficients set before
  if (allocated && (newmodel != model || newwlc != wlc_dynamic)) {
    const int n = atom->ntypes;
    for (int i = 1; i <= n; i++)
      for (int j = i; j <= n; j++) setflag[i][j] = 0;
  }
  model = newmodel;
  wlc_dynamic = newwlc;
  no_virial_fdotr_compute = 0;    // set again by init_style for jkr
  // a redefined jkr style starts from the geometric contact rule again
  if (model == JKR) {
    auto state = dynamic_cast<FixTunicaContacts *>(modify->get_fix_by_id("TUNICA_CONTACTS"));
    if (state) state->initialized = 0;
  }
}

/* ----------------------------------------------------------------------
   pair_coeff I J rep_c rep_x [gamma_c gamma_x] [kBT_c kBT_x lmax_c lmax_x] [cut ratio]
------------------------------------------------------------------------- */

void PairTunica::coeff(int narg, char **arg)
{
  if (!allocated) allocate();
  const int nrep = (model == JKR) ? 4 : 2;
  const int nwlc = wlc_dynamic ? 4 : 0;
  const int nfixed = 2 + nrep + nwlc;
  if (narg != nfixed && narg != nfixed + 2) {
    std::string expect = fmt::format("I J {0}_c {0}_x", rep_names[model]);
    if (model == JKR) expect += " gamma_c gamma_x";
    if (wlc_dynamic) expect += " kBT_c kBT_x lmax_c lmax_x";
    if (model == POW) expect += " [cut ratio]";
    error->all(FLERR, "pair_coeff for pair tunica {}{}: got {} arguments, expected: {}",
               model_names[model], wlc_dynamic ? " wlc yes" : "", narg, expect);
  }
  int ilo, ihi, jlo, jhi;
  utils::bounds(FLERR, arg[0], 1, atom->ntypes, ilo, ihi, error);
  utils::bounds(FLERR, arg[1], 1, atom->ntypes, jlo, jhi, error);

  auto positive = [&](int iarg, const std::string &name) {
    const double v = utils::numeric(FLERR, arg[iarg], false, lmp);
    if (!(v > 0.0) || !std::isfinite(v))
      error->all(FLERR, "pair_coeff {} {}: {} = {} must be positive", arg[0], arg[1], name,
                 arg[iarg]);
    return v;
  };

  Coeff c;
  memset(&c, 0, sizeof(Coeff));
  const std::string rn = rep_names[model];
  c.rep_c = positive(2, rn + "_c");
  c.rep_x = positive(3, rn + "_x");
  int iarg = 4;
  if (model == JKR) {
    c.gam_c = positive(4, "gamma_c");
    c.gam_x = positive(5, "gamma_x");
    iarg = 6;
  }
  if (wlc_dynamic) {
    c.kbt_c = positive(iarg, "kBT_c");
    c.kbt_x = positive(iarg + 1, "kBT_x");
    c.lmax_c = positive(iarg + 2, "lmax_c");
    c.lmax_x = positive(iarg + 3, "lmax_x");
    if (c.lmax_c <= 1.0 || c.lmax_x <= 1.0)
      error->all(FLERR, "pair_coeff {} {}: lmax ratios {} {} must exceed 1 (lmax is given as a "
                        "ratio to Ri + Rj, and touching cells sit at ratio 1)",
                 arg[0], arg[1], c.lmax_c, c.lmax_x);
    iarg += 4;
  }
  c.cut_ratio = 1.0;
  if (iarg < narg) {
    if (strcmp(arg[iarg], "cut") != 0)
      error->all(FLERR, "pair_coeff {} {}: unknown keyword '{}' (expected cut)", arg[0], arg[1],
                 arg[iarg]);
    if (model != POW)
      error->all(FLERR, "pair_coeff {} {}: 'cut' applies to model pow only; contact models act "
                        "while the cells overlap", arg[0], arg[1]);
    c.cut_ratio = positive(iarg + 1, "cut");
  }
  c.range_ratio = c.cut_ratio;
  if (wlc_dynamic) c.range_ratio = std::max(c.range_ratio, std::max(c.lmax_c, c.lmax_x));
  c.aniso = (c.rep_c != c.rep_x) || (c.gam_c != c.gam_x) || (c.kbt_c != c.kbt_x) ||
      (c.lmax_c != c.lmax_x);

  int count = 0;
  for (int i = ilo; i <= ihi; i++)
    for (int j = std::max(jlo, i); j <= jhi; j++) {
      coeffs[i][j] = c;
      setflag[i][j] = 1;
      count++;
    }
  if (count == 0) error->all(FLERR, "pair_coeff {} {}: no atom type pairs selected", arg[0], arg[1]);
}

/* ---------------------------------------------------------------------- */

void PairTunica::init_style()
{
  if (!atom->radius_flag)
    error->all(FLERR, "pair tunica needs a per-atom radius: use an atom style with radius, "
                      "e.g. atom_style bpm/sphere");
  if (atom->molecular != Atom::ATOMIC && atom->nbonds > 0) {
    const double *s = force->special_lj;
    if (s[1] != 1.0 || s[2] != 1.0 || s[3] != 1.0)
      error->all(FLERR, "pair tunica: bonded cells must repel too; use special_bonds lj/coul "
                        "1 1 1 (now special lj = {} {} {})", s[1], s[2], s[3]);
  }

  // per-type largest radius, for the cutoffs; radii must be positive
  const int ntypes = atom->ntypes;
  double *local = new double[ntypes + 1];
  for (int t = 0; t <= ntypes; t++) local[t] = 0.0;
  const int nlocal = atom->nlocal;
  for (int i = 0; i < nlocal; i++) {
    const double rad = atom->radius[i];
    if (!(rad > 0.0) || !std::isfinite(rad))
      error->one(FLERR, "pair tunica: atom {} has radius {}; cell radii must be positive",
                 atom->tag[i], rad);
    local[atom->type[i]] = std::max(local[atom->type[i]], rad);
  }
  MPI_Allreduce(local, maxrad, ntypes + 1, MPI_DOUBLE, MPI_MAX, world);
  delete[] local;
  double all = 0.0;
  for (int t = 1; t <= ntypes; t++) all = std::max(all, maxrad[t]);
  for (int t = 1; t <= ntypes; t++)
    if (maxrad[t] == 0.0) maxrad[t] = all;    // no atoms of this type yet

  any_aniso = 0;
  for (int i = 1; i <= ntypes; i++)
    for (int j = i; j <= ntypes; j++)
      if (setflag[i][j] && coeffs[i][j].aniso) any_aniso = 1;
  xref_index = -1;
  if (any_aniso) {
    xref_index = Tunica::find_reference(lmp, "pair tunica");
    Tunica::record_reference_box(lmp, frame);
  }

  if (model == JKR) {
    if (!atom->tag_enable)
      error->all(FLERR, "pair tunica jkr needs atom IDs (atom_modify id yes) for its contact "
                        "state");
    if (wlc_dynamic)
      error->all(FLERR, "pair_style tunica jkr: 'wlc yes' is not available with the JKR model");
    neighbor->add_request(this, NeighConst::REQ_NEWTON_OFF);
    no_virial_fdotr_compute = 1;    // the list is newton off: virial from ev_tally
    auto fix = modify->get_fix_by_id("TUNICA_CONTACTS");
    if (!fix) fix = modify->add_fix("TUNICA_CONTACTS all TUNICA/CONTACTS");
    contacts = dynamic_cast<FixTunicaContacts *>(fix);
    if (!contacts) error->all(FLERR, "pair tunica jkr: fix ID TUNICA_CONTACTS is reserved");
  } else {
    neighbor->add_request(this);
  }
}

double PairTunica::init_one(int i, int j)
{
  if (setflag[i][j] == 0)
    error->all(FLERR, "pair tunica: coefficients for atom types {} {} are not set (pair tunica "
                      "does not mix coefficients)", i, j);
  coeffs[j][i] = coeffs[i][j];
  if (model == JKR) return maxrad[i] + maxrad[j] + jkr_max_gap(i, j);
  return coeffs[i][j].range_ratio * (maxrad[i] + maxrad[j]);
}

/* ---------------------------------------------------------------------- */

void PairTunica::write_restart_settings(FILE *fp)
{
  fwrite(&model, sizeof(int), 1, fp);
  fwrite(&wlc_dynamic, sizeof(int), 1, fp);
  fwrite(&zcont, sizeof(double), 1, fp);
  fwrite(&tguard, sizeof(double), 1, fp);
  Tunica::write_frame(fp, frame);
}

void PairTunica::read_restart_settings(FILE *fp)
{
  if (comm->me == 0) {
    utils::sfread(FLERR, &model, sizeof(int), 1, fp, nullptr, error);
    utils::sfread(FLERR, &wlc_dynamic, sizeof(int), 1, fp, nullptr, error);
    utils::sfread(FLERR, &zcont, sizeof(double), 1, fp, nullptr, error);
    utils::sfread(FLERR, &tguard, sizeof(double), 1, fp, nullptr, error);
  }
  MPI_Bcast(&model, 1, MPI_INT, 0, world);
  MPI_Bcast(&wlc_dynamic, 1, MPI_INT, 0, world);
  MPI_Bcast(&zcont, 1, MPI_DOUBLE, 0, world);
  MPI_Bcast(&tguard, 1, MPI_DOUBLE, 0, world);
  Tunica::read_frame(lmp, fp, frame);
}

void PairTunica::write_restart(FILE *fp)
{
  write_restart_settings(fp);
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      fwrite(&setflag[i][j], sizeof(int), 1, fp);
      if (setflag[i][j]) fwrite(&coeffs[i][j], sizeof(Coeff), 1, fp);
    }
}

void PairTunica::read_restart(FILE *fp)
{
  read_restart_settings(fp);
  allocate();
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      if (comm->me == 0) utils::sfread(FLERR, &setflag[i][j], sizeof(int), 1, fp, nullptr, error);
      MPI_Bcast(&setflag[i][j], 1, MPI_INT, 0, world);
      if (setflag[i][j]) {
        if (comm->me == 0)
          utils::sfread(FLERR, &coeffs[i][j], sizeof(Coeff), 1, fp, nullptr, error);
        MPI_Bcast(&coeffs[i][j], sizeof(Coeff), MPI_BYTE, 0, world);
      }
    }
}

void PairTunica::coeff_to_line(FILE *fp, const Coeff &c) const
{
  fmt::print(fp, " {:.17g} {:.17g}", c.rep_c, c.rep_x);
  if (model == JKR) fmt::print(fp, " {:.17g} {:.17g}", c.gam_c, c.gam_x);
  if (wlc_dynamic)
    fmt::print(fp, " {:.17g} {:.17g} {:.17g} {:.17g}", c.kbt_c, c.kbt_x, c.lmax_c, c.lmax_x);
  if (model == POW) fmt::print(fp, " cut {:.17g}", c.cut_ratio);
  fputc('\n', fp);
}

void PairTunica::write_data(FILE *fp)
{
  for (int i = 1; i <= atom->ntypes; i++) {
    fmt::print(fp, "{}", i);
    coeff_to_line(fp, coeffs[i][i]);
  }
}

void PairTunica::write_data_all(FILE *fp)
{
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      fmt::print(fp, "{} {}", i, j);
      coeff_to_line(fp, coeffs[i][j]);
    }
}

/* ---------------------------------------------------------------------- */

double PairTunica::single(int i, int j, int itype, int jtype, double rsq, double /*factor_coul*/,
                          double /*factor_lj*/, double &fforce)
{
  // pair_write calls single(0, 1, ...): it needs two atoms whose radii it can use
  if (std::max(i, j) >= atom->nlocal + atom->nghost)
    error->one(FLERR, "pair tunica: single() needs the radii of atoms {} and {}, but only {} "
                      "atoms are present (pair_write uses the first two atoms)", i, j,
               atom->nlocal + atom->nghost);
  const Coeff &c = coeffs[itype][jtype];
  const double radi = atom->radius[i], radj = atom->radius[j];
  double wcirc = 0.0;
  if (c.aniso && xref_index >= 0) {
    double **xref = atom->darray[xref_index];
    wcirc = frame.weight(xref[i], xref[j]);
  }
  const double r = std::sqrt(rsq);
  double fmag = 0.0, energy = 0.0;
  int nc = 0, nb = 0;
  const bool w = wlc_dynamic;
  // JKR: the stored state for a local atom i, else the geometric rule
  bool contact = false;
  if (model == JKR) {
    const double radsum = radi + radj, d = radsum - r;
    if (contacts && i < atom->nlocal && contacts->initialized &&
        contacts->in_contact(i, atom->tag[j])) {
      contact = d >= jkr_dcr(radi * radj / radsum, interpolate(c.rep_c, c.rep_x, wcirc),
                             interpolate(c.gam_c, c.gam_x, wcirc));
    } else {
      contact = d >= 0.0;
    }
  }
  switch (model) {
    case HERTZ:
      w ? pair_force<HERTZ, true, true>(c, r, radi, radj, wcirc, contact, fmag, energy, nc, nb)
        : pair_force<HERTZ, false, true>(c, r, radi, radj, wcirc, contact, fmag, energy, nc, nb);
      break;
    case NEOHOOKEAN:
      w ? pair_force<NEOHOOKEAN, true, true>(c, r, radi, radj, wcirc, contact, fmag, energy, nc, nb)
        : pair_force<NEOHOOKEAN, false, true>(c, r, radi, radj, wcirc, contact, fmag, energy, nc, nb);
      break;
    case TAYLOR:
      w ? pair_force<TAYLOR, true, true>(c, r, radi, radj, wcirc, contact, fmag, energy, nc, nb)
        : pair_force<TAYLOR, false, true>(c, r, radi, radj, wcirc, contact, fmag, energy, nc, nb);
      break;
    case POW:
      w ? pair_force<POW, true, true>(c, r, radi, radj, wcirc, contact, fmag, energy, nc, nb)
        : pair_force<POW, false, true>(c, r, radi, radj, wcirc, contact, fmag, energy, nc, nb);
      break;
    case JKR:
      w ? pair_force<JKR, true, true>(c, r, radi, radj, wcirc, contact, fmag, energy, nc, nb)
        : pair_force<JKR, false, true>(c, r, radi, radj, wcirc, contact, fmag, energy, nc, nb);
      break;
  }
  fforce = (r > 0.0) ? fmag / r : 0.0;
  return energy;
}

void *PairTunica::extract(const char *str, int &dim)
{
  dim = 0;
  if (strcmp(str, "tguard") == 0) return (void *) &tguard;
  if (strcmp(str, "zcont") == 0) return (void *) &zcont;
  return nullptr;
}

double PairTunica::memory_usage()
{
  const double n = atom->ntypes + 1;
  return Pair::memory_usage() + n * n * (sizeof(Coeff) + sizeof(int) + sizeof(double));
}
