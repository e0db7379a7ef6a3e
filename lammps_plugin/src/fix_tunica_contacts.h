/* Internal fix created by pair tunica for a contact model with a contact state (JKR): the
   per-pair state, stored per atom as the tags of the cells it is in contact with. It travels
   with its atom between MPI ranks and into restart files, so the state survives neighbour-list
   rebuilds, migration and restarts. A cell can be in contact with any number of cells.

   The state changes only on accepted configurations. A force evaluation applies the contact
   rule to the committed state and collects the state it implies (pending); that pending state
   is committed when the configuration is known to be accepted: when the next evaluation
   belongs to a new step (each time step of a run, each iteration of a minimizer: the last
   evaluation of a minimizer's line search is at the configuration it accepts) and at the end
   of a run or minimize. Trial points of a line search thus all see the same contacts and cannot
   break a contact that the accepted path keeps; dynamics is unchanged (one evaluation per step).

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
  void pre_exchange() override;
  void min_pre_exchange() override;
  void post_run() override;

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

  // committed state of the pair (i local, partner tag j)
  inline bool in_contact(int i, tagint j) const
  {
    for (const tagint t : partner[i])
      if (t == j) return true;
    return false;
  }
  // at a force evaluation: commit the pending state if its step is over, then collect anew
  void begin_update(int nlocal);
  inline void mark(int i, tagint j) { pending[i].push_back(j); }    // i is in contact with j
  // the collected state waits for its configuration to be accepted; `separated`: committed
  // contacts it ends (0.5 per atom side of a pair)
  void end_update(double separated);

  int initialized;    // 0 until a first state has been committed (geometric rule before)
  double nbroken;     // contacts separated on this rank by committed states, cumulative
  double pending_broken;

 private:
  std::vector<std::vector<tagint>> partner;    // per local atom: tags of its contacts
  std::vector<std::vector<tagint>> pending;    // the state of the last evaluation
  int maxlocal;                                // most contacts of one local atom
  int pending_valid;                           // pending holds a state not yet committed
  bigint pending_step;                         // the time step of that evaluation
  int pending_nlocal;
  void commit();
  void commit_if_step_over();
};

}    // namespace LAMMPS_NS

#endif
