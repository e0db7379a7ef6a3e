#include "pair_tunica.h"

#include "fix_tunica_contacts.h"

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
#include <type_traits>

using namespace LAMMPS_NS;
using namespace Tunica;

PairTunica::PairTunica(LAMMPS *lmp) : Pair(lmp)
{
  writedata = 1;
  single_enable = 1;
  restartinfo = 1;
  model = find_model("neohookean");
  wlc_dynamic = 0;
  coeffs = nullptr;
  maxrad = nullptr;
  xref_index = -1;
  any_aniso = 0;
  check_reference = 0;
  contacts = nullptr;
  wcache = nullptr;
  ncache = nullptr;
  woffset = nullptr;
  wcache_max = 0;
  ncache_max = 0;
  nh_cache = 0;
  woffset_max = 0;
  wcache_calls = -1;
  wcache_inum = -1;
  // one contact state per instance, so that two tunica sub-styles of pair hybrid keep theirs
  contact_id = "TUNICA_CONTACTS_" + std::to_string(instance_me);
  // thermo access via compute pair: [1] pairs in contact, [2] pairs on a guard or
  // continuation branch (neo-Hookean pole guard, wlc past zcont, pow near x = 0),
  // [3] contacts of a history model (JKR) that separated since the style was defined
  nextra = 3;
  pvector = new double[nextra];
  pvector[0] = pvector[1] = pvector[2] = 0.0;
}

PairTunica::~PairTunica()
{
  delete[] pvector;
  memory->destroy(wcache);
  memory->sfree(ncache);
  memory->destroy(woffset);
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
      coeffs[i][j] = Coeff();
    }
  }
}

int PairTunica::nparam() const
{
  return info().nparam + (wlc_dynamic ? WlcAttraction::nparam : 0);
}

/* ---------------------------------------------------------------------- */

// One pair: the magnitude of the force (> 0 repulsive) and the energy. A model with a contact
// state (history) is called for pairs in contact only; for the others the contact rule is
// applied here.
template <class MODEL, bool WLC, bool ENERGY>
inline double PairTunica::pair_force(const PairGeometry &g, const Params &q, double &energy,
                                     int &ncontact, int &nbeyond) const
{
  double fmag = 0.0;
  energy = 0.0;
  if (MODEL::history || MODEL::in_contact(g, q, false)) {
    const ForceEnergy fe = MODEL::template force<ENERGY>(g, q, laws);
    fmag = fe.f;
    energy = fe.u;
    ++ncontact;
    if (fe.beyond) ++nbeyond;
  }
  if constexpr (WLC) {
    bool acts;
    const TunicaLaws::WLCForce fe =
        WlcAttraction::force<ENERGY>(g, q.p + MODEL::nparam, laws, acts);
    if (acts) {
      fmag += fe.f;
      if (ENERGY) energy += fe.u;
      if (fe.beyond) ++nbeyond;
    }
  }
  return fmag;
}

// the largest centre distance at which the pair interacts (contact model and attraction)
template <class MODEL, bool WLC>
inline double PairTunica::pair_range(const Coeff &c, double radi, double radj) const
{
  const double range = MODEL::range(c, radi, radj);
  if constexpr (WLC) return std::max(range, WlcAttraction::range(c, MODEL::nparam, radi, radj));
  return range;
}

// Once per run: no two cells within range may share a reference position (an unset reference
// configuration gives every cell the position 0 and every pair the axial values).
void PairTunica::check_references()
{
  check_reference = 0;
  double **xref = atom->darray[xref_index];
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      const int j = list->firstneigh[i][jj] & NEIGHMASK;
      double dr[3];
      const double radsum = atom->radius[i] + atom->radius[j];
      if (!(frame.ref_delta(xref[i], xref[j], dr) > 1e-18 * radsum * radsum))
        Tunica::coincident_references(lmp, "pair tunica", atom->tag[i], atom->tag[j], xref[i]);
    }
  }
}

// The per-pair constants of the neighbour list's entries (wcache, ncache), recomputed only
// when the list was rebuilt. Between two builds the entries, the indices of their ghost atoms
// and those atoms' radii and reference positions (communicated with the ghosts at the build)
// do not change. The constants are computed with the expressions eval() would use, so that
// forces and energies keep their bits.
void PairTunica::update_cache()
{
  const int inum = list->inum;
  if (neighbor->ncalls == wcache_calls && inum == wcache_inum) return;
  const int *const ilist = list->ilist;
  const int *const numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;
  if (inum + 1 > woffset_max) {
    woffset_max = inum + 1;
    memory->destroy(woffset);
    memory->create(woffset, woffset_max, "pair:woffset");
  }
  bigint total = 0;
  for (int ii = 0; ii < inum; ii++) {
    if (total > MAXSMALLINT)
      error->one(FLERR, "pair tunica: too many neighbour-list entries on one rank for the "
                        "per-pair cache ({})", total);
    woffset[ii] = (int) total;
    total += numneigh[ilist[ii]];
  }
  woffset[inum] = (int) total;
  if (any_aniso && total > wcache_max) {
    wcache_max = total + total / 8;
    memory->destroy(wcache);
    memory->create(wcache, wcache_max, "pair:wcache");
  }
  if (nh_cache && total > ncache_max) {
    ncache_max = total + total / 8;
    memory->sfree(ncache);
    ncache = (TunicaLaws::NeohookeanConst *) memory->smalloc(
        sizeof(TunicaLaws::NeohookeanConst) * ncache_max, "pair:ncache");
  }
  double **xref = any_aniso ? atom->darray[xref_index] : nullptr;
  const int *const type = atom->type;
  const double *const radius = atom->radius;
  const int np = nparam();
  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    const int *const jlist = firstneigh[i];
    const int jnum = numneigh[i];
    double *const w = any_aniso ? wcache + woffset[ii] : nullptr;
    TunicaLaws::NeohookeanConst *const n = nh_cache ? ncache + woffset[ii] : nullptr;
    const Coeff *const ci = coeffs[type[i]];
    for (int jj = 0; jj < jnum; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const Coeff &c = ci[type[j]];
      const double wcirc = (any_aniso && c.aniso) ? frame.weight(xref[i], xref[j]) : 0.0;
      if (any_aniso) w[jj] = wcirc;
      if (nh_cache) {
        Params q;
        interpolate(c, np, wcirc, q);
        const PairGeometry g(0.0, radius[i], radius[j]);
        n[jj] = TunicaLaws::neohookean_const(g.rt, q.p[0]);
      }
    }
  }
  wcache_calls = neighbor->ncalls;
  wcache_inum = inum;
}

void PairTunica::DeferredEnergy::clear()
{
  pref.clear();
  t.clear();
  halves.clear();
  for (auto &c : by_class) c.clear();
}

inline void PairTunica::DeferredEnergy::push(double p, double tt, int h)
{
  if (tt >= 0.0) by_class[TunicaLaws::neohookean_g_class(tt)].push_back((int) pref.size());
  pref.push_back(p);
  t.push_back(tt);
  halves.push_back((unsigned char) h);
}

namespace {
typedef double v4d __attribute__((vector_size(32)));
// g of the pairs idx[0..n) whose t all need NT terms; compiled twice, for the baseline x86-64
// instruction set and for AVX (chosen at run time): IEEE multiplications and additions in the
// same order either way (no fused multiply-add), so the same bits
template <int NT> inline void series_batch_body(const std::vector<int> &idx, const double *t,
                                                double *g)
{
  const int n = (int) idx.size();
  int k = 0;
  for (; k + 4 <= n; k += 4) {
    const v4d tv = {t[idx[k]], t[idx[k + 1]], t[idx[k + 2]], t[idx[k + 3]]};
    const v4d gv = TunicaLaws::neohookean_g_series<NT>(tv);
    for (int l = 0; l < 4; l++) g[idx[k + l]] = gv[l];
  }
  for (; k < n; k++) g[idx[k]] = TunicaLaws::neohookean_g_series<NT>(t[idx[k]]);
}
template <int NT> void series_batch_base(const std::vector<int> &idx, const double *t, double *g)
{
  series_batch_body<NT>(idx, t, g);
}
#if defined(__GNUC__) && defined(__x86_64__)
template <int NT>
__attribute__((target("avx"))) void series_batch_avx(const std::vector<int> &idx,
                                                       const double *t, double *g)
{
  series_batch_body<NT>(idx, t, g);
}
const bool HAVE_AVX = __builtin_cpu_supports("avx");
#endif
template <int NT> void series_batch(const std::vector<int> &idx, const double *t, double *g)
{
#if defined(__GNUC__) && defined(__x86_64__)
  if (HAVE_AVX) return series_batch_avx<NT>(idx, t, g);
#endif
  series_batch_base<NT>(idx, t, g);
}
}    // namespace

double PairTunica::DeferredEnergy::add_to(double esum)
{
  const int n = (int) pref.size();
  g.resize(n);
  using TunicaLaws::NEOHOOKEAN_NTERMS;
  series_batch<NEOHOOKEAN_NTERMS[0]>(by_class[0], t.data(), g.data());
  series_batch<NEOHOOKEAN_NTERMS[1]>(by_class[1], t.data(), g.data());
  series_batch<NEOHOOKEAN_NTERMS[2]>(by_class[2], t.data(), g.data());
  for (const int k : by_class[3]) g[k] = TunicaLaws::neohookean_g_closed(t[k]);
  // as neohookean<true>() puts the parts together, and as the loop of eval() would add them
  for (int k = 0; k < n; k++) {
    const double u = (t[k] >= 0.0) ? pref[k] * g[k] : pref[k];
    if (halves[k] == 0) {
      esum += u;
    } else {
      esum += 0.5 * u;
      if (halves[k] == 2) esum += 0.5 * u;
    }
  }
  return esum;
}

void PairTunica::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  if (check_reference) check_references();
  if (any_aniso || nh_cache) update_cache();
  with_model(model, [this](auto m) { dispatch_eval<decltype(m)>(); });
  if (vflag_fdotr) virial_fdotr_compute();
}

template <class MODEL> void PairTunica::dispatch_eval()
{
  // global energy alone (minimize, thermo pe) is summed in the loop; per-atom energy or any
  // virial but the F.r one (vflag_fdotr, after the loop) go through ev_tally
  int evmode = evflag ? (eflag_either ? 2 : 1) : 0;
  if (evmode == 2 && eflag_global && !eflag_atom && !vflag_either) evmode = 3;
  // a model with a contact state takes no dynamic wlc (init_style refuses it)
  const bool wlc = !MODEL::history && wlc_dynamic;
  auto run = [&](auto aniso, auto w) {
    constexpr bool A = decltype(aniso)::value, W = decltype(w)::value;
    if (evmode == 0) eval<MODEL, A, W, 0>();
    else if (evmode == 1) eval<MODEL, A, W, 1>();
    else if (evmode == 2) eval<MODEL, A, W, 2>();
    else eval<MODEL, A, W, 3>();
  };
  using T = std::true_type;
  using F = std::false_type;
  if constexpr (MODEL::history) {
    any_aniso ? run(T(), F()) : run(F(), F());
  } else {
    if (any_aniso) wlc ? run(T(), T()) : run(T(), F());
    else wlc ? run(F(), T()) : run(F(), F());
  }
}

template <class MODEL, bool ANISO, bool WLC, int EVMODE> void PairTunica::eval()
{
  constexpr bool HISTORY = MODEL::history;
  double **x = atom->x;
  double **f = atom->f;
  const double *const radius = atom->radius;
  const int *const type = atom->type;
  const int nlocal = atom->nlocal;
  const int np = nparam();
  // a history model uses a newton-off list: both ranks of a pair that spans them evaluate it
  // and update the contact state of their own atom identically, with no communication
  const int newton_pair = HISTORY ? 0 : force->newton_pair;
  const tagint *const tag = atom->tag;
  FixTunicaContacts *const state = contacts;
  if (HISTORY) state->begin_update(nlocal);
  const bool first = HISTORY && !state->initialized;
  double nbroken_now = 0.0;

  const int inum = list->inum;
  const int *const ilist = list->ilist;
  const int *const numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;

  int ncontact_local = 0, nbeyond_local = 0;    // pairs with j owned, or counted once (newton)
  int ncontact_ghost = 0, nbeyond_ghost = 0;    // pairs with a ghost j under newton off
  constexpr bool ENERGY = EVMODE >= 2;
  // EVMODE 3: the energy, added in the order and with the halves ev_tally would add it (so the
  // sum is the same to the last bit); for the exact neo-Hookean model after the loop (deferred)
  double esum = eng_vdwl;
  // the exact neo-Hookean model without wlc takes its per-pair constants from ncache
  constexpr bool NHC = !WLC && std::is_same<MODEL, NeoHookean>::value;
  constexpr bool DEFER = NHC && EVMODE == 3;
  if (DEFER) deferred.clear();

  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    const double xtmp = x[i][0], ytmp = x[i][1], ztmp = x[i][2];
    const double radi = radius[i];
    const Coeff *const ci = coeffs[type[i]];
    const int *const jlist = firstneigh[i];
    const int jnum = numneigh[i];
    double fxtmp = 0.0, fytmp = 0.0, fztmp = 0.0;
    const double *const wi = (ANISO && !NHC) ? wcache + woffset[ii] : nullptr;
    const TunicaLaws::NeohookeanConst *const ni = NHC ? ncache + woffset[ii] : nullptr;

    for (int jj = 0; jj < jnum; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const double delx = xtmp - x[j][0];
      const double dely = ytmp - x[j][1];
      const double delz = ztmp - x[j][2];
      const double rsq = delx * delx + dely * dely + delz * delz;
      const int jtype = type[j];
      const double radj = radius[j];
      const Coeff &c = ci[jtype];
      // a history model must see every listed pair, to notice separations
      if (!HISTORY) {
        const double range = pair_range<MODEL, WLC>(c, radi, radj);
        if (rsq >= range * range) continue;
      }
      const double r = std::sqrt(rsq);
      const bool once = newton_pair || j < nlocal;
      double evdwl = 0.0, fmag = 0.0;
      if constexpr (NHC) {
        // pair_force() of this model, with the constants of the pair from the cache; in
        // EVMODE 3 the energy is left for DeferredEnergy::add_to()
        const double d = (radi + radj) - r;    // as PairGeometry
        if (d > 0.0) {                         // NeoHookean::in_contact
          const TunicaLaws::NeohookeanSplit fe =
              TunicaLaws::neohookean_split<ENERGY>(d, ni[jj], laws.tguard);
          fmag = fe.f;
          ++(once ? ncontact_local : ncontact_ghost);
          if (fe.beyond) ++(once ? nbeyond_local : nbeyond_ghost);
          if constexpr (DEFER)
            deferred.push(fe.pref, fe.t, newton_pair ? 0 : (j < nlocal) ? 2 : 1);
          else if constexpr (ENERGY)    // as TunicaLaws::neohookean()
            evdwl = (fe.t >= 0.0) ? fe.pref * TunicaLaws::neohookean_g(fe.t) : fe.pref;
        }
      } else {
        const double wcirc = ANISO ? wi[jj] : 0.0;
        const PairGeometry g(r, radi, radj);
        Params q;
        interpolate(c, np, wcirc, q);
        if constexpr (HISTORY) {
          const bool was = first ? MODEL::starts_in_contact(g) : state->in_contact(i, tag[j]);
          const bool contact = MODEL::in_contact(g, q, was);
          if (was && !contact) nbroken_now += once ? 1.0 : 0.5;
          if (!contact) continue;
          state->mark(i, tag[j]);
          if (j < nlocal) state->mark(j, tag[i]);
        }
        fmag = pair_force<MODEL, WLC, ENERGY>(g, q, evdwl, once ? ncontact_local : ncontact_ghost,
                                              once ? nbeyond_local : nbeyond_ghost);
      }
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
      if constexpr (DEFER) {
        // added after the loop
      } else if constexpr (EVMODE == 3) {
        if (newton_pair) {
          esum += evdwl;
        } else {
          esum += 0.5 * evdwl;    // i is local
          if (j < nlocal) esum += 0.5 * evdwl;
        }
      } else if constexpr (EVMODE != 0) {
        ev_tally(i, j, nlocal, newton_pair, evdwl, 0.0, fpair, delx, dely, delz);
      }
    }
    f[i][0] += fxtmp;
    f[i][1] += fytmp;
    f[i][2] += fztmp;
  }
  if (DEFER) esum = deferred.add_to(esum);
  if (EVMODE == 3) eng_vdwl = esum;
  if (HISTORY) state->end_update(nbroken_now);
  pvector[0] = ncontact_local + 0.5 * ncontact_ghost;
  pvector[1] = nbeyond_local + 0.5 * nbeyond_ghost;
  // separations if this configuration is accepted (committed ones + this evaluation's)
  pvector[2] = HISTORY ? state->nbroken + nbroken_now : 0.0;
}

/* ----------------------------------------------------------------------
   pair_style tunica MODEL [frame ...] [wlc yes|no] [zcont z] [tguard t]
------------------------------------------------------------------------- */

void PairTunica::settings(int narg, char **arg)
{
  if (narg < 1)
    error->all(FLERR, "Illegal pair_style tunica command: expected a model ({})",
               model_names(", "));
  const int newmodel = find_model(arg[0]);
  if (newmodel < 0)
    error->all(FLERR, "pair_style tunica: unknown model '{}' (expected {})", arg[0],
               model_names());
  int newwlc = 0;
  laws = Settings();
  // a new frame, but the reference box stays the one recorded at the first run: redefining
  // the style after the box deformed must not change reference orientations
  frame = Tunica::Frame().with_reference_box_of(frame);
  int iarg = 1;
  auto threshold = [&](const char *key, double &value) {
    if (iarg + 1 >= narg) error->all(FLERR, "pair_style tunica: '{}' needs a value", key);
    value = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
    if (!(value > 0.0 && value < 1.0))
      error->all(FLERR, "pair_style tunica: {} = {} must lie in (0, 1)", key, value);
    iarg += 2;
  };
  while (iarg < narg) {
    const std::string key = arg[iarg];
    if (key == "frame") {
      iarg += Tunica::parse_frame(lmp, "pair_style tunica", frame, narg, arg, iarg);
    } else if (key == "wlc") {
      if (iarg + 1 >= narg) error->all(FLERR, "pair_style tunica: 'wlc' needs yes or no");
      newwlc = utils::logical(FLERR, arg[iarg + 1], false, lmp);
      iarg += 2;
    } else if (key == "zcont") {
      threshold("zcont", laws.zcont);
    } else if (key == "tguard") {
      threshold("tguard", laws.tguard);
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
  wcache_calls = -1;    // the frame may have changed
  no_virial_fdotr_compute = 0;    // set again by init_style for a history model
  // a redefined history style starts from the geometric contact rule again
  if (info().history) {
    auto state = dynamic_cast<FixTunicaContacts *>(modify->get_fix_by_id(contact_id));
    if (state) state->initialized = 0;
  }
}

/* ----------------------------------------------------------------------
   pair_coeff I J p1_c p1_x [p2_c p2_x ...] [kBT_c kBT_x lmax_c lmax_x] [cut ratio]
------------------------------------------------------------------------- */

void PairTunica::coeff(int narg, char **arg)
{
  if (!allocated) allocate();
  const ModelInfo &m = info();
  const int np = nparam();
  const int nfixed = 2 + 2 * np;
  if (!m.cut_keyword && narg == nfixed + 2 && strcmp(arg[nfixed], "cut") == 0) {
    std::string with_cut;
    for (const auto &other : registry())
      if (other.cut_keyword) with_cut += std::string(with_cut.empty() ? "" : ", ") + other.name;
    error->all(FLERR, "pair_coeff {} {}: 'cut' applies to model {} only; contact models act "
                      "while the cells overlap", arg[0], arg[1], with_cut);
  }
  if (narg != nfixed && !(m.cut_keyword && narg == nfixed + 2)) {
    std::string expect = "I J";
    for (int k = 0; k < m.nparam; ++k) expect += fmt::format(" {0}_c {0}_x", m.params[k]);
    if (wlc_dynamic)
      for (int k = 0; k < WlcAttraction::nparam; ++k)
        expect += fmt::format(" {0}_c {0}_x", WlcAttraction::params[k]);
    if (m.cut_keyword) expect += " [cut ratio]";
    error->all(FLERR, "pair_coeff for pair tunica {}{}: got {} arguments, expected: {}", m.name,
               wlc_dynamic ? " wlc yes" : "", narg, expect);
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
  for (int k = 0; k < np; ++k) {
    const char *name =
        k < m.nparam ? m.params[k] : WlcAttraction::params[k - m.nparam];
    c.c[k] = positive(2 + 2 * k, std::string(name) + "_c");
    c.x[k] = positive(3 + 2 * k, std::string(name) + "_x");
    if (c.c[k] != c.x[k]) c.aniso = 1;
  }
  if (wlc_dynamic) {
    const int l = m.nparam + 1;    // lmax
    if (c.c[l] <= 1.0 || c.x[l] <= 1.0)
      error->all(FLERR, "pair_coeff {} {}: lmax ratios {} {} must exceed 1 (lmax is given as a "
                        "ratio to Ri + Rj, and touching cells sit at ratio 1)",
                 arg[0], arg[1], c.c[l], c.x[l]);
  }
  if (narg > nfixed) {
    if (strcmp(arg[nfixed], "cut") != 0)
      error->all(FLERR, "pair_coeff {} {}: unknown keyword '{}' (expected cut)", arg[0], arg[1],
                 arg[nfixed]);
    c.cut = positive(nfixed + 1, "cut");
  }

  int count = 0;
  for (int i = ilo; i <= ihi; i++)
    for (int j = std::max(jlo, i); j <= jhi; j++) {
      coeffs[i][j] = c;
      setflag[i][j] = 1;
      count++;
    }
  if (count == 0) error->all(FLERR, "pair_coeff {} {}: no atom type pairs selected", arg[0], arg[1]);
  wcache_calls = -1;    // which type pairs are anisotropic may have changed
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
    Tunica::check_references_in_box(lmp, frame, xref_index, "pair tunica");
  }
  check_reference = any_aniso;
  wcache_calls = -1;    // new run: weights from the list of its setup (the reference may be new)
  nh_cache = (model == find_model("neohookean") && !wlc_dynamic) ? 1 : 0;

  if (info().history) {
    if (!atom->tag_enable)
      error->all(FLERR, "pair tunica {} needs atom IDs (atom_modify id yes) for its contact "
                        "state", info().name);
    if (wlc_dynamic)
      error->all(FLERR, "pair_style tunica {}: 'wlc yes' is not available with the {} model",
                 info().name, utils::uppercase(info().name));
    neighbor->add_request(this, NeighConst::REQ_NEWTON_OFF);
    no_virial_fdotr_compute = 1;    // the list is newton off: virial from ev_tally
    const std::string &id = contact_id;
    auto fix = modify->get_fix_by_id(id);
    if (!fix) fix = modify->add_fix(id + " all TUNICA/CONTACTS");
    contacts = dynamic_cast<FixTunicaContacts *>(fix);
    if (!contacts) error->all(FLERR, "pair tunica {}: fix ID {} is reserved", info().name, id);
  } else {
    contacts = nullptr;
    neighbor->add_request(this);
  }
}

double PairTunica::init_one(int i, int j)
{
  if (setflag[i][j] == 0)
    error->all(FLERR, "pair tunica: coefficients for atom types {} {} are not set (pair tunica "
                      "does not mix coefficients)", i, j);
  coeffs[j][i] = coeffs[i][j];
  const Coeff &c = coeffs[i][j];
  const double ri = maxrad[i], rj = maxrad[j];
  double range = info().range(c, ri, rj);
  if (wlc_dynamic) range = std::max(range, WlcAttraction::range(c, info().nparam, ri, rj));
  return range;
}

/* ----------------------------------------------------------------------
   restart files, field by field: model name, settings, frame, then per type pair its flag
   and, if set, the number of coefficients per direction, the values c0 x0 c1 x1 ... and cut
------------------------------------------------------------------------- */

void PairTunica::write_restart_settings(FILE *fp)
{
  const std::string name = info().name;
  const int len = name.size();
  fwrite(&len, sizeof(int), 1, fp);
  fwrite(name.c_str(), sizeof(char), len, fp);
  fwrite(&wlc_dynamic, sizeof(int), 1, fp);
  fwrite(&laws.zcont, sizeof(double), 1, fp);
  fwrite(&laws.tguard, sizeof(double), 1, fp);
  Tunica::write_frame(fp, frame);
  // the ID of the contact state's fix: its per-atom data in the restart file are filed under
  // it, and a new process may number pair instances differently
  const int idlen = contact_id.size();
  fwrite(&idlen, sizeof(int), 1, fp);
  fwrite(contact_id.c_str(), sizeof(char), idlen, fp);
}

void PairTunica::read_restart_settings(FILE *fp)
{
  int len = 0;
  if (comm->me == 0) utils::sfread(FLERR, &len, sizeof(int), 1, fp, nullptr, error);
  MPI_Bcast(&len, 1, MPI_INT, 0, world);
  if (len <= 0 || len > 64)
    error->all(FLERR, "pair tunica: restart file has no valid model name (written by an "
                      "older version of the plugin?)");
  std::string name(len, ' ');
  if (comm->me == 0) utils::sfread(FLERR, &name[0], sizeof(char), len, fp, nullptr, error);
  MPI_Bcast(&name[0], len, MPI_CHAR, 0, world);
  model = find_model(name);
  if (model < 0)
    error->all(FLERR, "pair tunica: restart file uses model '{}', which this plugin does not "
                      "have (expected {})", name, model_names());
  if (comm->me == 0) {
    utils::sfread(FLERR, &wlc_dynamic, sizeof(int), 1, fp, nullptr, error);
    utils::sfread(FLERR, &laws.zcont, sizeof(double), 1, fp, nullptr, error);
    utils::sfread(FLERR, &laws.tguard, sizeof(double), 1, fp, nullptr, error);
  }
  MPI_Bcast(&wlc_dynamic, 1, MPI_INT, 0, world);
  MPI_Bcast(&laws.zcont, 1, MPI_DOUBLE, 0, world);
  MPI_Bcast(&laws.tguard, 1, MPI_DOUBLE, 0, world);
  Tunica::read_frame(lmp, fp, frame);
  int idlen = 0;
  if (comm->me == 0) utils::sfread(FLERR, &idlen, sizeof(int), 1, fp, nullptr, error);
  MPI_Bcast(&idlen, 1, MPI_INT, 0, world);
  if (idlen <= 0 || idlen > 256) error->all(FLERR, "pair tunica: corrupt restart file");
  contact_id.assign(idlen, ' ');
  if (comm->me == 0) utils::sfread(FLERR, &contact_id[0], sizeof(char), idlen, fp, nullptr, error);
  MPI_Bcast(&contact_id[0], idlen, MPI_CHAR, 0, world);
}

void PairTunica::write_restart(FILE *fp)
{
  write_restart_settings(fp);
  const int np = nparam();
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      fwrite(&setflag[i][j], sizeof(int), 1, fp);
      if (!setflag[i][j]) continue;
      const Coeff &c = coeffs[i][j];
      fwrite(&np, sizeof(int), 1, fp);
      for (int k = 0; k < np; ++k) {
        fwrite(&c.c[k], sizeof(double), 1, fp);
        fwrite(&c.x[k], sizeof(double), 1, fp);
      }
      fwrite(&c.cut, sizeof(double), 1, fp);
    }
}

void PairTunica::read_restart(FILE *fp)
{
  read_restart_settings(fp);
  allocate();
  const int me = comm->me;
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      if (me == 0) utils::sfread(FLERR, &setflag[i][j], sizeof(int), 1, fp, nullptr, error);
      MPI_Bcast(&setflag[i][j], 1, MPI_INT, 0, world);
      if (!setflag[i][j]) continue;
      int np = 0;
      if (me == 0) utils::sfread(FLERR, &np, sizeof(int), 1, fp, nullptr, error);
      MPI_Bcast(&np, 1, MPI_INT, 0, world);
      if (np != nparam())
        error->all(FLERR, "pair tunica: restart file has {} coefficients per direction for "
                          "types {} {}, model {} needs {}", np, i, j, info().name, nparam());
      double v[2 * MAXPARAM + 1];
      if (me == 0) utils::sfread(FLERR, v, sizeof(double), 2 * np + 1, fp, nullptr, error);
      MPI_Bcast(v, 2 * np + 1, MPI_DOUBLE, 0, world);
      Coeff &c = coeffs[i][j];
      for (int k = 0; k < np; ++k) {
        c.c[k] = v[2 * k];
        c.x[k] = v[2 * k + 1];
        if (c.c[k] != c.x[k]) c.aniso = 1;
      }
      c.cut = v[2 * np];
    }
}

// the coefficients of one type pair as pair_coeff takes them
void PairTunica::coeff_to_line(FILE *fp, const Coeff &c) const
{
  for (int k = 0; k < nparam(); ++k) fmt::print(fp, " {:.17g} {:.17g}", c.c[k], c.x[k]);
  if (info().cut_keyword) fmt::print(fp, " cut {:.17g}", c.cut);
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
  double wcirc = 0.0;
  if (c.aniso && xref_index >= 0) {
    double **xref = atom->darray[xref_index];
    wcirc = frame.weight(xref[i], xref[j]);
  }
  const double r = std::sqrt(rsq);
  const PairGeometry g(r, atom->radius[i], atom->radius[j]);
  Params q;
  interpolate(c, nparam(), wcirc, q);
  double fmag = 0.0, energy = 0.0;
  int nc = 0, nb = 0;
  with_model(model, [&](auto m) {
    using MODEL = decltype(m);
    if constexpr (MODEL::history) {
      // the contact rule with the stored state of a local atom i, else with "not in contact"
      const bool was = contacts && i < atom->nlocal && contacts->initialized &&
          contacts->in_contact(i, atom->tag[j]);
      if (MODEL::in_contact(g, q, was)) fmag = pair_force<MODEL, false, true>(g, q, energy, nc, nb);
    } else {
      fmag = wlc_dynamic ? pair_force<MODEL, true, true>(g, q, energy, nc, nb)
                         : pair_force<MODEL, false, true>(g, q, energy, nc, nb);
    }
  });
  fforce = (r > 0.0) ? fmag / r : 0.0;
  return energy;
}

void *PairTunica::extract(const char *str, int &dim)
{
  dim = 0;
  if (strcmp(str, "tguard") == 0) return (void *) &laws.tguard;
  if (strcmp(str, "zcont") == 0) return (void *) &laws.zcont;
  return nullptr;
}

double PairTunica::memory_usage()
{
  const double n = atom->ntypes + 1;
  return Pair::memory_usage() + n * n * (sizeof(Coeff) + sizeof(int) + sizeof(double)) +
      (double) wcache_max * sizeof(double) + (double) woffset_max * sizeof(int) +
      (double) ncache_max * sizeof(TunicaLaws::NeohookeanConst) +
      (double) deferred.pref.capacity() * (3 * sizeof(double) + 2 * sizeof(int));
}
