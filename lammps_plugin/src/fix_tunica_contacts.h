/* Internal fix created by pair tunica for a contact model with a contact state (JKR): the
   per-pair state, stored per atom as the tags of the cells it is in contact with. It travels
   with its atom between MPI ranks and into restart files, so the state survives neighbour-list
   rebuilds, migration and restarts. A cell can be in contact with any number of cells.

   One fix per pair style instance (ID TUNICA_CONTACTS_<instance>), so that two tunica
   sub-styles of pair_style hybrid keep separate states. Not meant to be defined by users. */

#ifndef LMP_FIX_TUNICA_CONTACTS_H
#define LMP_FIX_TUNICA_CONTACTS_H

#include "fix.h"

#include <vector>

namespace LAMMPS_NS {

class FixTunicaContacts : public Fix {
 public:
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
    for (const tagint t : partner[i])
      if (t == j) return true;
    return false;
  }
  void begin_update(int nlocal);                                     // collect a new state
  inline void mark(int i, tagint j) { pending[i].push_back(j); }    // i is in contact with j
  void end_update(int nlocal);    // the new state replaces the old one

  int initialized;    // 0 until the first force evaluation has set the state

 private:
  std::vector<std::vector<tagint>> partner;    // per local atom: tags of its contacts
  std::vector<std::vector<tagint>> pending;    // the state being collected
  int maxlocal;                                // most contacts of one local atom
};

}    // namespace LAMMPS_NS

#endif
