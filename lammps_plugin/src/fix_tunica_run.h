/* What keeps a scene's results safe for the length of a run.

   - A lock (`tunica output PREFIX`, before the box exists): PREFIX.lock names the process that
     writes PREFIX.* (pid and host); a second run with the same prefix stops with an ERROR
     naming it. A lock left by a process that no longer exists is taken over with a warning.
     The lock goes with the fix below (end of the deck, `clear`, closing the LAMMPS instance),
     at exit, or when the Python runner releases it (tunica_release_guards()).
   - A status line: if PREFIX.dat exists and does not end with a line "# status ...", one is
     appended when the process exits after an ERROR, or the fix goes after one:
     "# status error: MESSAGE".
   - Stopping: internal fix TUNICA_RUN (style TUNICA/RUN, made by `tunica watch` once the box
     exists). A stop request (SIGINT or SIGTERM to the lmp executable, or tunica_request_stop()
     from Python) makes the current run or minimize end at its next step on every rank
     (timer->force_timeout()); `tunica interrupted VAR` tells the deck. The timeout stays in
     force, so later run and minimize commands do nothing: a deck ends after an interrupt. */

#ifndef LMP_FIX_TUNICA_RUN_H
#define LMP_FIX_TUNICA_RUN_H

#include "fix.h"

#include <string>

namespace LAMMPS_NS {

class FixTunicaRun : public Fix {
 public:
  FixTunicaRun(class LAMMPS *, int, char **);
  ~FixTunicaRun() override;
  int setmask() override;
  void post_force(int) override;
  void min_post_force(int) override;

  // 1 if a stop was requested on any rank (collective); makes the run end (force_timeout)
  int check_stop();
  int interrupted;
};

}    // namespace LAMMPS_NS

namespace Tunica {
// a stop request of this process (signal handler or Python), not yet reduced over ranks
bool stop_requested();
// the same, reduced over the ranks of `lmp`
int stop_requested_anywhere(LAMMPS_NS::LAMMPS *lmp);
// SIGINT and SIGTERM request a stop (one more, 2 s later, ends the process); not inside Python
void install_signal_handlers();
// lock PREFIX for the run of `lmp` (rank 0; stops with an ERROR when another process holds it)
void acquire_output(LAMMPS_NS::LAMMPS *lmp, const std::string &prefix);
// fix TUNICA_RUN of `lmp` exists: it will end the output guard when the instance goes
void watch_output(LAMMPS_NS::LAMMPS *lmp);
// end the run of `lmp`: append "# status error: <error>" to PREFIX.dat if `error` is not empty
// and the table has no status line, and release the lock
void finish_output(LAMMPS_NS::LAMMPS *lmp, const std::string &error);
}    // namespace Tunica

#endif
