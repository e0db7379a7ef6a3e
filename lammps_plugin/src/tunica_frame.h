/* The circumferential frame and the orientation weight |cos alpha| of a pair, taken in the
   reference (unloaded) configuration. Shared by pair tunica and bond tunica/wlc. */

#ifndef TUNICA_FRAME_H
#define TUNICA_FRAME_H

#include <cmath>
#include <cstdio>

namespace LAMMPS_NS {
class LAMMPS;
class Domain;
class Error;
}    // namespace LAMMPS_NS

namespace Tunica {

struct Frame {
  enum Kind { AXIS = 0, CYLINDER = 1 };
  int kind = AXIS;
  double dir[3] = {0.0, 1.0, 0.0};    // AXIS: circumferential unit vector; CYLINDER: vessel axis
  double origin[3] = {0.0, 0.0, 0.0};    // CYLINDER: a point on the vessel axis
  // reference periodic box lengths (0 = not periodic); set once, from the box at first init
  double lref[3] = {0.0, 0.0, 0.0};
  double reflo[3] = {0.0, 0.0, 0.0};    // lower bounds of that box
  int have_lref = 0;

  Frame with_reference_box_of(const Frame &other) const
  {
    Frame f = *this;
    for (int k = 0; k < 3; ++k) f.lref[k] = other.lref[k];
    for (int k = 0; k < 3; ++k) f.reflo[k] = other.reflo[k];
    f.have_lref = other.have_lref;
    return f;
  }

  // |cos alpha| of the reference pair vector xref_j - xref_i to the local circumferential
  // direction. For a cylinder, e_theta is taken at the reference midpoint; a midpoint on the
  // axis has no e_theta and gets weight 0 (axial values).
  // reference pair vector xref_j - xref_i; returns its squared length. Ghost atoms carry
  // the reference position of their owner, so periodic images are removed with the
  // reference box.
  inline double ref_delta(const double *xri, const double *xrj, double *dr) const
  {
    for (int k = 0; k < 3; ++k) {
      dr[k] = xrj[k] - xri[k];
      if (lref[k] > 0.0) dr[k] -= lref[k] * std::nearbyint(dr[k] / lref[k]);
    }
    return dr[0] * dr[0] + dr[1] * dr[1] + dr[2] * dr[2];
  }

  inline double weight(const double *xri, const double *xrj) const
  {
    double dr[3];
    const double len2 = ref_delta(xri, xrj, dr);
    if (len2 <= 0.0) return 0.0;
    if (kind == AXIS)
      return std::fabs(dr[0] * dir[0] + dr[1] * dir[1] + dr[2] * dir[2]) / std::sqrt(len2);
    double m[3];
    for (int k = 0; k < 3; ++k) m[k] = xri[k] + 0.5 * dr[k] - origin[k];
    // e_theta ~ dir x m
    const double et[3] = {dir[1] * m[2] - dir[2] * m[1], dir[2] * m[0] - dir[0] * m[2],
                          dir[0] * m[1] - dir[1] * m[0]};
    const double et2 = et[0] * et[0] + et[1] * et[1] + et[2] * et[2];
    if (et2 <= 0.0) return 0.0;
    return std::fabs(dr[0] * et[0] + dr[1] * et[1] + dr[2] * et[2]) / std::sqrt(len2 * et2);
  }
};

// Parse "frame axis ex ey ez" or "frame cylinder nx ny nz px py pz" starting at arg[iarg]
// (which is "frame"); returns the number of arguments consumed. Errors name the bad value.
int parse_frame(LAMMPS_NS::LAMMPS *lmp, const char *style, Frame &frame, int narg, char **arg,
                int iarg);

// Record the reference periodic box from the current box, unless already recorded.
void record_reference_box(LAMMPS_NS::LAMMPS *lmp, Frame &frame);

// Stop with an error when a local atom's reference position lies outside the reference box
// along a periodic axis (its periodic images could not be undone).
void check_references_in_box(LAMMPS_NS::LAMMPS *lmp, const Frame &frame, int xref_index,
                             const char *style);

// The error for two cells with the same reference position: a reference configuration that
// was never set (a data file without its Reference section) leaves every position at 0.
[[noreturn]] void coincident_references(LAMMPS_NS::LAMMPS *lmp, const char *style, long tag1,
                                        long tag2, const double *xref);

void write_frame(FILE *fp, const Frame &frame);
void read_frame(LAMMPS_NS::LAMMPS *lmp, FILE *fp, Frame &frame);

// Index of the per-atom reference positions (fix property/atom d2_xref 3 ... ghost yes);
// stops with an error that says how to provide them when missing or malformed.
int find_reference(LAMMPS_NS::LAMMPS *lmp, const char *style);

// Same, but returns -1 instead of stopping when there are no reference positions.
int find_reference_optional(LAMMPS_NS::LAMMPS *lmp);

}    // namespace Tunica

#endif
