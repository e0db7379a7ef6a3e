/* Registration of the tunica styles with the LAMMPS plugin loader. The wheel of LAMMPS ships no
   lammpsplugin.h, so the registration record is declared here with the layout the loader
   expects (see the LAMMPS manual, "Writing plugins"). */

#include "bond_tunica_wlc.h"
#include "compute_tunica_wlc.h"
#include "fix_tunica_contacts.h"
#include "pair_tunica.h"

#include "lammps.h"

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
static Compute *compute_tunica_wlc_creator(LAMMPS *lmp, int narg, char **arg)
{
  return new ComputeTunicaWLC(lmp, narg, arg);
}

extern "C" void lammpsplugin_init(void *lmp, void *handle, void *regfunc)
{
  auto register_plugin = (lammpsplugin_regfunc) regfunc;
  lammpsplugin_t plugin;
  // built against the headers of the running LAMMPS wheel: report its version
  plugin.version = static_cast<LAMMPS *>(lmp)->version;
  plugin.author = "tunica project";
  plugin.handle = handle;

  plugin.style = "pair";
  plugin.name = "tunica";
  plugin.info = "tunica media cell-cell contact (hertz, neohookean, pow, jkr), anisotropic";
  plugin.creator.v1 = (lammpsplugin_factory1 *) &pair_tunica_creator;
  (*register_plugin)(&plugin, lmp);

  plugin.style = "bond";
  plugin.name = "tunica/wlc";
  plugin.info = "tunica media static wormlike-chain bonds, anisotropic";
  plugin.creator.v1 = (lammpsplugin_factory1 *) &bond_tunica_wlc_creator;
  (*register_plugin)(&plugin, lmp);

  plugin.style = "fix";
  plugin.name = "TUNICA/CONTACTS";
  plugin.info = "internal: JKR contact state of pair tunica jkr";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &fix_tunica_contacts_creator;
  (*register_plugin)(&plugin, lmp);

  plugin.style = "compute";
  plugin.name = "tunica/wlc";
  plugin.info = "statistics of bond tunica/wlc (bonds past zcont, largest z)";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &compute_tunica_wlc_creator;
  (*register_plugin)(&plugin, lmp);
}
