/* Registration of the tunica styles with the LAMMPS plugin loader. The wheel of LAMMPS ships no
   lammpsplugin.h, so the registration record is declared here with the layout the loader
   expects (see the LAMMPS manual, "Writing plugins"). */

#include "bond_tunica_wlc.h"
#include "compute_tunica_stiffness.h"
#include "compute_tunica_wlc.h"
#include "fix_tunica_contacts.h"
#include "fix_tunica_run.h"
#include "pair_tunica.h"
#include "tunica_command.h"

#include "comm.h"
#include "input.h"
#include "lammps.h"
#include "platform.h"
#include "variable.h"

#include <dlfcn.h>
#include <signal.h>
#include <sys/prctl.h>
#include <unistd.h>

#include <climits>
#include <cstdio>
#include <string>
#include <type_traits>

using namespace LAMMPS_NS;

extern "C" {
typedef void *(lammpsplugin_factory1)(void *);
typedef void *(lammpsplugin_factory2)(void *, int, char **);
typedef struct {
  const char *version;
  const char *style;
  const char *name;
  const char *info;
  const char *author;
  union {
    lammpsplugin_factory1 *v1;
    lammpsplugin_factory2 *v2;
  } creator;
  void *handle;
} lammpsplugin_t;
typedef void (*lammpsplugin_regfunc)(lammpsplugin_t *, void *);
__attribute__((visibility("default"))) void lammpsplugin_init(void *lmp, void *handle,
                                                              void *regfunc);
}

static Pair *pair_tunica_creator(LAMMPS *lmp) { return new PairTunica(lmp); }
static Bond *bond_tunica_wlc_creator(LAMMPS *lmp) { return new BondTunicaWLC(lmp); }
static Fix *fix_tunica_contacts_creator(LAMMPS *lmp, int narg, char **arg)
{
  return new FixTunicaContacts(lmp, narg, arg);
}
static Fix *fix_tunica_run_creator(LAMMPS *lmp, int narg, char **arg)
{
  return new FixTunicaRun(lmp, narg, arg);
}
static Command *tunica_command_creator(LAMMPS *lmp) { return new TunicaCommand(lmp); }
static Compute *compute_tunica_stiffness_creator(LAMMPS *lmp, int narg, char **arg)
{
  return new ComputeTunicaStiffness(lmp, narg, arg);
}
static Compute *compute_tunica_wlc_creator(LAMMPS *lmp, int narg, char **arg)
{
  return new ComputeTunicaWLC(lmp, narg, arg);
}

// "tunica media cell-cell contact: hertz, neohookean, ...", from the model registry
static const char *pair_info()
{
  static const std::string text =
      "tunica media cell-cell contact (" + Tunica::model_names(", ") + "), anisotropic";
  return text.c_str();
}

// The folder of the decks and include files: the folder of the input script given with -in
// (or redirected to standard input) when it holds the tunica include tree, else the copy
// installed with the package next to this plugin. Found on rank 0, the only rank that has
// the input script open.
static std::string find_inputs(LAMMPS *lmp)
{
  const std::string marker = "/system/cells.in";
  if (lmp->infile) {
    char path[PATH_MAX];
    const std::string fd = "/proc/self/fd/" + std::to_string(fileno(lmp->infile));
    const ssize_t n = readlink(fd.c_str(), path, sizeof(path) - 1);
    if (n > 0) {
      path[n] = '\0';
      const std::string dir = platform::path_dirname(path);
      if (platform::file_is_readable(dir + marker)) return dir;
    }
  }
  Dl_info dl;
  if (dladdr((void *) &find_inputs, &dl) && dl.dli_fname) {
    return platform::path_join(platform::path_dirname(dl.dli_fname), "inputs");
  }
  return "";
}

// The lmp command of the LAMMPS wheel is a Python launcher that starts the executable as its
// child; a signal to the launcher (timeout, a batch scheduler, kill) would leave the simulation
// running. The launcher names itself in TUNICA_LAUNCHER_PID (tunica._plugin.launcher_plugin_dir,
// the lammps.plugins entry point): its child asks for SIGTERM when it dies, which stops the run
// cleanly.
static void follow_the_launcher()
{
  const char *launcher = getenv("TUNICA_LAUNCHER_PID");
  if (!launcher || atol(launcher) != (long) getppid()) return;
  prctl(PR_SET_PDEATHSIG, SIGTERM);
  if ((long) getppid() != atol(launcher)) raise(SIGTERM);    // the launcher died meanwhile
}

// define the index variable tunica_inputs (unless -var tunica_inputs ... has set it)
static void define_inputs_variable(LAMMPS *lmp)
{
  std::string dir = (lmp->comm->me == 0) ? find_inputs(lmp) : std::string();
  int len = dir.size();
  MPI_Bcast(&len, 1, MPI_INT, 0, lmp->world);
  dir.resize(len);
  if (len) MPI_Bcast(&dir[0], len, MPI_CHAR, 0, lmp->world);
  Variable *variable = lmp->input->variable;
  if (len && variable->find("tunica_inputs") < 0)
    variable->set("tunica_inputs index \"" + dir + "\"");
}

extern "C" void lammpsplugin_init(void *lmp, void *handle, void *regfunc)
{
  auto register_plugin = (lammpsplugin_regfunc) regfunc;
  auto add = [&](const char *style, const char *name, const char *info, auto creator) {
    lammpsplugin_t plugin;
    // built against the headers of the running LAMMPS wheel: report its version
    plugin.version = static_cast<LAMMPS *>(lmp)->version;
    plugin.author = "tunica project";
    plugin.handle = handle;
    plugin.style = style;
    plugin.name = name;
    plugin.info = info;
    if constexpr (std::is_same_v<decltype(creator), lammpsplugin_factory2 *>)
      plugin.creator.v2 = creator;
    else
      plugin.creator.v1 = creator;
    (*register_plugin)(&plugin, lmp);
  };
  add("pair", "tunica", pair_info(), (lammpsplugin_factory1 *) &pair_tunica_creator);
  add("bond", "tunica/wlc", "tunica media static wormlike-chain bonds, anisotropic",
      (lammpsplugin_factory1 *) &bond_tunica_wlc_creator);
  add("fix", "TUNICA/CONTACTS",
      "internal: contact state of pair tunica jkr (one per pair style instance)",
      (lammpsplugin_factory2 *) &fix_tunica_contacts_creator);
  add("fix", "TUNICA/RUN", "internal: output lock, status line and stop requests of a scene",
      (lammpsplugin_factory2 *) &fix_tunica_run_creator);
  add("command", "tunica",
      "deck services: tunica param (declare and check a deck variable), check, output",
      (lammpsplugin_factory1 *) &tunica_command_creator);
  add("compute", "tunica/wlc", "statistics of bond tunica/wlc (bonds past zcont, largest z)",
      (lammpsplugin_factory2 *) &compute_tunica_wlc_creator);
  add("compute", "tunica/stiffness",
      "Gershgorin bound on the largest stiffness eigenvalue (stable time step of dynamics)",
      (lammpsplugin_factory2 *) &compute_tunica_stiffness_creator);
  define_inputs_variable(static_cast<LAMMPS *>(lmp));
  follow_the_launcher();
  Tunica::install_signal_handlers();
}
