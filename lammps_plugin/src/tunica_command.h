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
           string       any text
           file         the name of an existing, readable file
         DOC is a short description, shown in the error message. The Python package reads the
         same lines (tunica.decks), so names, defaults and ranges have one source.

     tunica check CONDITION "MESSAGE"
         Stop with ERROR: MESSAGE unless the condition (an `if`-style Boolean expression, after
         variable substitution) holds.

     tunica output PREFIX
         Announce the output prefix of a scene: make the folder of PREFIX (with its parents),
         and print "@output PREFIX" (the Python runner reads it).

   The plugin also defines, when it is loaded, the index variable `tunica_inputs`: the folder
   of decks and include files that the decks use (see tunica_plugin.cpp). */

#ifndef LMP_TUNICA_COMMAND_H
#define LMP_TUNICA_COMMAND_H

#include "command.h"

#include <string>

namespace LAMMPS_NS {

class TunicaCommand : public Command {
 public:
  TunicaCommand(class LAMMPS *lmp) : Command(lmp) {}
  void command(int, char **) override;

 private:
  void param(int, char **);
  void check(int, char **);
  void output(int, char **);
  std::string substituted(const char *);
};

}    // namespace LAMMPS_NS

#endif
