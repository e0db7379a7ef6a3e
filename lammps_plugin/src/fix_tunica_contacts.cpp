#include "fix_tunica_contacts.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "update.h"

#include <algorithm>
#include <cstring>

using namespace LAMMPS_NS;

FixTunicaContacts::FixTunicaContacts(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), initialized(0), nbroken(0.0), pending_broken(0.0), maxlocal(0),
    pending_valid(0), pending_step(-1), pending_nlocal(0)
{
  restart_global = 1;
  restart_peratom = 1;
  create_attribute = 1;    // atoms created later (create_atoms, read_data add) start empty
  // the number of contacts per cell is not bounded: Comm asks for maxexchange at every
  // exchange, end_update() keeps it at what the most connected local cell needs
  maxexchange_dynamic = 1;
  maxexchange = 1;
  grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);
}

FixTunicaContacts::~FixTunicaContacts()
{
  atom->delete_callback(id, Atom::GROW);
  atom->delete_callback(id, Atom::RESTART);
}

int FixTunicaContacts::setmask()
{
  return FixConst::PRE_EXCHANGE | FixConst::MIN_PRE_EXCHANGE | FixConst::POST_RUN;
}

// before atoms move between ranks: the pending state is committed if its step is over, else
// (a trial point of the same minimizer step) dropped: the next evaluation collects it anew
void FixTunicaContacts::pre_exchange()
{
  commit_if_step_over();
  pending_valid = 0;
}

void FixTunicaContacts::min_pre_exchange() { pre_exchange(); }

// a run or minimize ends on an accepted configuration (the last evaluation of a minimizer is
// at the configuration it returns)
void FixTunicaContacts::post_run()
{
  if (pending_valid) commit();
}

void FixTunicaContacts::commit_if_step_over()
{
  if (pending_valid && update->ntimestep != pending_step) commit();
}

void FixTunicaContacts::commit()
{
  maxlocal = 0;
  for (int i = 0; i < pending_nlocal; i++) {
    partner[i].swap(pending[i]);
    maxlocal = std::max(maxlocal, (int) partner[i].size());
  }
  maxexchange = maxlocal + 1;
  nbroken += pending_broken;
  pending_broken = 0.0;
  pending_valid = 0;
  initialized = 1;
}

void FixTunicaContacts::grow_arrays(int nmax)
{
  partner.resize(nmax);
  pending.resize(nmax);
}

void FixTunicaContacts::copy_arrays(int i, int j, int /*delflag*/) { partner[j] = partner[i]; }

void FixTunicaContacts::set_arrays(int i) { partner[i].clear(); }

int FixTunicaContacts::pack_exchange(int i, double *buf)
{
  const int n = partner[i].size();
  buf[0] = n;
  for (int k = 0; k < n; k++) buf[k + 1] = ubuf(partner[i][k]).d;
  return n + 1;
}

int FixTunicaContacts::unpack_exchange(int nlocal, double *buf)
{
  const int n = static_cast<int>(buf[0]);
  auto &p = partner[nlocal];
  p.resize(n);
  for (int k = 0; k < n; k++) p[k] = (tagint) ubuf(buf[k + 1]).i;
  maxlocal = std::max(maxlocal, n);
  maxexchange = maxlocal + 1;
  return n + 1;
}

// restart layout per atom: [n values incl. this one] [number of contacts] [tags ...]
int FixTunicaContacts::pack_restart(int i, double *buf)
{
  const int n = partner[i].size();
  buf[0] = n + 2;
  buf[1] = n;
  for (int k = 0; k < n; k++) buf[k + 2] = ubuf(partner[i][k]).d;
  return n + 2;
}

void FixTunicaContacts::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int k = 0; k < nth; k++) m += static_cast<int>(extra[nlocal][m]);
  m++;
  const int n = static_cast<int>(extra[nlocal][m++]);
  auto &p = partner[nlocal];
  p.resize(n);
  for (int k = 0; k < n; k++) p[k] = (tagint) ubuf(extra[nlocal][m++]).i;
  maxlocal = std::max(maxlocal, n);
  maxexchange = maxlocal + 1;
}

int FixTunicaContacts::size_restart(int nlocal) { return partner[nlocal].size() + 2; }

// the largest per-atom record over all ranks: rank 0 writes it for everyone
int FixTunicaContacts::maxsize_restart()
{
  int n = 0, all = 0;
  for (int i = 0; i < atom->nlocal; i++) n = std::max(n, (int) partner[i].size());
  MPI_Allreduce(&n, &all, 1, MPI_INT, MPI_MAX, world);
  return all + 2;
}

void FixTunicaContacts::write_restart(FILE *fp)
{
  if (comm->me == 0) {
    int size = sizeof(int);
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(&initialized, sizeof(int), 1, fp);
  }
}

void FixTunicaContacts::restart(char *buf) { memcpy(&initialized, buf, sizeof(int)); }

void FixTunicaContacts::begin_update(int nlocal)
{
  commit_if_step_over();
  if ((int) pending.size() < nlocal) pending.resize(nlocal);
  for (int i = 0; i < nlocal; i++) pending[i].clear();
  pending_nlocal = nlocal;
}

void FixTunicaContacts::end_update(double separated)
{
  pending_broken = separated;
  pending_valid = 1;
  pending_step = update->ntimestep;
}

double FixTunicaContacts::memory_usage()
{
  double bytes = 2.0 * partner.size() * sizeof(std::vector<tagint>);
  for (const auto &p : partner) bytes += p.capacity() * sizeof(tagint);
  for (const auto &p : pending) bytes += p.capacity() * sizeof(tagint);
  return bytes;
}
