#include "fix_tunica_contacts.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "memory.h"

#include <cstring>

using namespace LAMMPS_NS;

FixTunicaContacts::FixTunicaContacts(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), npartner(nullptr), partner(nullptr), initialized(0), nmax_grown(0),
    nmax_new(0),
    nnew(nullptr), partner_new(nullptr)
{
  restart_global = 1;
  restart_peratom = 1;
  create_attribute = 1;    // atoms created later (create_atoms, read_data add) start empty
  maxexchange = 1 + MAXCONTACT;
  grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);
}

FixTunicaContacts::~FixTunicaContacts()
{
  atom->delete_callback(id, Atom::GROW);
  atom->delete_callback(id, Atom::RESTART);
  memory->destroy(npartner);
  memory->destroy(partner);
  memory->destroy(nnew);
  memory->destroy(partner_new);
}

int FixTunicaContacts::setmask() { return 0; }

void FixTunicaContacts::grow_arrays(int nmax)
{
  memory->grow(npartner, nmax, "tunica/contacts:npartner");
  memory->grow(partner, nmax, MAXCONTACT, "tunica/contacts:partner");
  // new slots hold no contacts until an atom is put there
  for (int i = nmax_grown; i < nmax; i++) npartner[i] = 0;
  nmax_grown = nmax;
}

void FixTunicaContacts::copy_arrays(int i, int j, int /*delflag*/)
{
  npartner[j] = npartner[i];
  memcpy(partner[j], partner[i], sizeof(tagint) * npartner[i]);
}

void FixTunicaContacts::set_arrays(int i) { npartner[i] = 0; }

int FixTunicaContacts::pack_exchange(int i, double *buf)
{
  buf[0] = npartner[i];
  for (int k = 0; k < npartner[i]; k++) buf[k + 1] = ubuf(partner[i][k]).d;
  return npartner[i] + 1;
}

int FixTunicaContacts::unpack_exchange(int nlocal, double *buf)
{
  npartner[nlocal] = static_cast<int>(buf[0]);
  for (int k = 0; k < npartner[nlocal]; k++) partner[nlocal][k] = (tagint) ubuf(buf[k + 1]).i;
  return npartner[nlocal] + 1;
}

// restart layout per atom: [n values incl. this one] [npartner] [tags ...]
int FixTunicaContacts::pack_restart(int i, double *buf)
{
  buf[0] = npartner[i] + 2;
  buf[1] = npartner[i];
  for (int k = 0; k < npartner[i]; k++) buf[k + 2] = ubuf(partner[i][k]).d;
  return npartner[i] + 2;
}

void FixTunicaContacts::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int k = 0; k < nth; k++) m += static_cast<int>(extra[nlocal][m]);
  m++;
  npartner[nlocal] = static_cast<int>(extra[nlocal][m++]);
  for (int k = 0; k < npartner[nlocal]; k++) partner[nlocal][k] = (tagint) ubuf(extra[nlocal][m++]).i;
}

int FixTunicaContacts::size_restart(int nlocal) { return npartner[nlocal] + 2; }
int FixTunicaContacts::maxsize_restart() { return MAXCONTACT + 2; }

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
  if (nlocal > nmax_new) {
    nmax_new = atom->nmax;
    memory->destroy(nnew);
    memory->destroy(partner_new);
    memory->create(nnew, nmax_new, "tunica/contacts:nnew");
    memory->create(partner_new, nmax_new, MAXCONTACT, "tunica/contacts:partner_new");
  }
  for (int i = 0; i < nlocal; i++) nnew[i] = 0;
}

void FixTunicaContacts::end_update(int nlocal)
{
  for (int i = 0; i < nlocal; i++) {
    npartner[i] = nnew[i];
    memcpy(partner[i], partner_new[i], sizeof(tagint) * nnew[i]);
  }
  initialized = 1;
}

void FixTunicaContacts::overflow(int i)
{
  error->one(FLERR, "pair tunica jkr: atom {} is in contact with more than {} cells",
             atom->tag[i], MAXCONTACT);
}

double FixTunicaContacts::memory_usage()
{
  return (double) atom->nmax * (sizeof(int) + MAXCONTACT * sizeof(tagint)) +
      (double) nmax_new * (sizeof(int) + MAXCONTACT * sizeof(tagint));
}
