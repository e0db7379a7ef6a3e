/* Internal fix created by pair tunica jkr: the per-pair JKR contact state, stored per atom as
   the tags of the cells it is in contact with. It travels with its atom between MPI ranks
   and into restart files, so the state survives neighbour-list rebuilds, migration and
   restarts. Not meant to be defined by users. */

#ifndef LMP_FIX_TUNICA_CONTACTS_H
#define LMP_FIX_TUNICA_CONTACTS_H

#include "fix.h"

namespace LAMMPS_NS {

class FixTunicaContacts : public Fix {
 public:
  static constexpr int MAXCONTACT = 32;

  FixTunicaContacts(class LAMMPS *, int, char **);
  ~FixTunicaContacts() override;
  int setmask() override;

  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  void set_arrays(int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  int pack_restart(int, double *) override;
  void unpack_restart(int, int) override;
  int size_restart(int) override;
  int maxsize_restart() override;
  void write_restart(FILE *) override;
  void restart(char *) override;
  double memory_usage() override;

  // state of the pair (i local, partner tag j) before the current force evaluation
  inline bool in_contact(int i, tagint j) const
  {
    const tagint *p = partner[i];
    for (int k = 0; k < npartner[i]; k++)
      if (p[k] == j) return true;
    return false;
  }
  void begin_update(int nlocal);              // start collecting the new state
  inline void mark(int i, tagint j)            // i stays or comes in contact with j
  {
    if (nnew[i] >= MAXCONTACT) overflow(i);
    partner_new[i][nnew[i]++] = j;
  }
  void end_update(int nlocal);                 // the new state replaces the old one

  int *npartner;          // contacts per local atom
  tagint **partner;       // tags of the contacting cells
  int initialized;        // 0 until the first force evaluation has set the state

 private:
  int nmax_grown;    // slots of npartner set so far
  int nmax_new;
  int *nnew;
  tagint **partner_new;
  void overflow(int i);
};

}    // namespace LAMMPS_NS

#endif
