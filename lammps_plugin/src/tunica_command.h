/* The input-script command `tunica`: services for the decks of this project.

     tunica param NAME DEFAULT KIND [SPEC] ["DOC"]
         Declare a deck variable: define it as an index variable with value DEFAULT unless it
         exists already (from -var NAME VALUE, or an earlier definition), then check its value
         against KIND and stop with an ERROR naming the variable and the value if it does not
         fit. KIND is one of
           real SPEC    a finite number in the interval SPEC, e.g. (0,inf) or [0,1)
           int SPEC     an integer in SPEC
           choice SPEC  one of the words of SPEC, e.g. affine|secant
           yesno        yes or no
           word         one word: a name or a path without spaces
           string       any text that is not empty
           file         the name of an existing, readable file
         DOC is a short description, shown in the error message. The Python package reads the
         same lines (tunica.decks), so names, defaults and ranges have one source.

     tunica check CONDITION "MESSAGE"
         Stop with ERROR: MESSAGE unless the condition (an `if`-style Boolean expression, after
         variable substitution) holds.

     tunica output PREFIX [keep]
         Announce the output prefix of a scene: make the folder of PREFIX (with its parents),
         lock it for this run (fix_tunica_run.h: a second run on the same prefix stops with an
         ERROR naming this one; an ERROR of this run ends PREFIX.dat with a status line), move the results of an earlier run (PREFIX.dat, PREFIX.log) aside to
         PREFIX.prev.dat and PREFIX.prev.log unless `keep` is given (a resumed run appends to
         them), and print "@output PREFIX" (the Python runner reads it).

     tunica save FILE [VAR ...]
         Write a LAMMPS input FILE (through a temporary name) that defines every variable
         declared so far with tunica param as an index variable with its current value, each
         VAR (if defined) as an equal-style variable with its current value, and resume_step,
         the current time step: what `-var resume yes` reads back to continue a run.

     tunica resume_table FILE K
         Keep the comment lines of the result table FILE and its rows whose first value is at
         most K; drop its status line (a resumed run goes on writing it).

     tunica watch
         Once the box exists: make the internal fix TUNICA_RUN, which ends a run or minimize
         at its next step when a stop is requested (fix_tunica_run.h), and holds the output
         lock of the deck until it ends.

     tunica interrupted VAR
         Set the equal-style variable VAR to 1 if a stop was requested (SIGINT or SIGTERM to
         lmp, or the Python runner's Ctrl-C), else 0, on every rank alike.

     tunica stable_dt VAR COMPUTE
         Set the equal-style variable VAR to 2 / sqrt(max_i lambda_G,i / m_i) [time units]:
         the stability limit of explicit (Verlet, symplectic Euler) integration on the current
         configuration, every mode included, from the Gershgorin row bounds lambda_G,i of
         COMPUTE (a compute tunica/stiffness defined before the last run or minimize) and the
         masses; 1e300 when nothing is stiff. Between runs, where a compute referenced by a
         variable would have to be current (the retries of protocols/minimize use it for
         the time step of FIRE).

   The plugin also defines, when it is loaded, the index variable `tunica_inputs`: the folder
   of decks and include files that the decks use (see tunica_plugin.cpp). */

#ifndef LMP_TUNICA_COMMAND_H
#define LMP_TUNICA_COMMAND_H

#include "command.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

class TunicaCommand : public Command {
 public:
  TunicaCommand(class LAMMPS *lmp) : Command(lmp) {}
  void command(int, char **) override;

 private:
  void param(int, char **);
  void check(int, char **);
  void same(int, char **);
  void output(int, char **);
  void watch(int, char **);
  void interrupted(int, char **);
  void stable_dt(int, char **);
  void save(int, char **);
  void resume_table(int, char **);
  std::string substituted(const char *);
  std::vector<std::string> declared_names();
  void remember_declared(const std::string &name);
};

}    // namespace LAMMPS_NS

#endif
