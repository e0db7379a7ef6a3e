#include "tunica_command.h"

#include "comm.h"
#include "compute_tunica_stiffness.h"
#include "error.h"
#include "fix_tunica_run.h"
#include "domain.h"
#include "modify.h"
#include "update.h"
#include "input.h"
#include "memory.h"
#include "platform.h"
#include "utils.h"
#include "variable.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <algorithm>
#include <fstream>
#include <map>
#include <sstream>
#include <limits>
#include <vector>

using namespace LAMMPS_NS;

namespace {

// a number in full, with nothing after it; false for text, nan and inf
bool parse_number(const std::string &text, double &value)
{
  if (text.empty()) return false;
  char *end = nullptr;
  errno = 0;
  value = std::strtod(text.c_str(), &end);
  return end && *end == '\0' && errno != ERANGE && std::isfinite(value);
}

// an interval such as (0,inf) or [1,2]
struct Interval {
  double lo, hi;
  bool lo_closed, hi_closed;
  bool contains(double v) const
  {
    return (lo_closed ? v >= lo : v > lo) && (hi_closed ? v <= hi : v < hi);
  }
};

bool parse_bound(const std::string &text, double &value)
{
  if (text == "inf" || text == "+inf") {
    value = std::numeric_limits<double>::infinity();
    return true;
  }
  if (text == "-inf") {
    value = -std::numeric_limits<double>::infinity();
    return true;
  }
  return parse_number(text, value);
}

bool parse_interval(const std::string &spec, Interval &iv)
{
  const std::size_t comma = spec.find(',');
  if (spec.size() < 5 || comma == std::string::npos) return false;
  const char open = spec.front(), close = spec.back();
  if ((open != '(' && open != '[') || (close != ')' && close != ']')) return false;
  iv.lo_closed = open == '[';
  iv.hi_closed = close == ']';
  return parse_bound(spec.substr(1, comma - 1), iv.lo) &&
      parse_bound(spec.substr(comma + 1, spec.size() - comma - 2), iv.hi) && iv.lo <= iv.hi;
}

// the words of a choice list such as affine|secant
std::vector<std::string> choices(const std::string &spec)
{
  std::vector<std::string> words;
  std::size_t start = 0;
  while (start <= spec.size()) {
    const std::size_t bar = std::min(spec.find('|', start), spec.size());
    words.push_back(spec.substr(start, bar - start));
    start = bar + 1;
  }
  return words;
}

// write a text file through a temporary name and a rename (rank 0 only)
bool write_atomic(const std::string &path, const std::string &text)
{
  const std::string tmp = path + ".part";
  FILE *fp = fopen(tmp.c_str(), "w");
  if (!fp) return false;
  const bool ok = fputs(text.c_str(), fp) >= 0;
  if (fclose(fp) != 0 || !ok) return false;
  return rename(tmp.c_str(), path.c_str()) == 0;
}

constexpr const char *DECLARED = "tunica_declared";

std::string quoted(const std::string &value)
{
  if (value.find('"') == std::string::npos) return "\"" + value + "\"";
  return "\"\"\"" + value + "\"\"\"";
}

}    // namespace

void TunicaCommand::command(int narg, char **arg)
{
  if (narg < 1)
    error->all(FLERR, "tunica: expected a sub-command (param, check, same, output, watch, "
                      "interrupted, save, resume_table or stable_dt)");
  const std::string sub = arg[0];
  if (sub == "param")
    param(narg - 1, arg + 1);
  else if (sub == "check")
    check(narg - 1, arg + 1);
  else if (sub == "same")
    same(narg - 1, arg + 1);
  else if (sub == "output")
    output(narg - 1, arg + 1);
  else if (sub == "interrupted")
    interrupted(narg - 1, arg + 1);
  else if (sub == "watch")
    watch(narg - 1, arg + 1);
  else if (sub == "save")
    save(narg - 1, arg + 1);
  else if (sub == "resume_table")
    resume_table(narg - 1, arg + 1);
  else if (sub == "stable_dt")
    stable_dt(narg - 1, arg + 1);
  else
    error->all(FLERR, "tunica: unknown sub-command '{}' (expected param, check, same, output, "
                      "watch, interrupted, save, resume_table or stable_dt)", sub);
}

/* tunica param NAME DEFAULT KIND [SPEC] ["DOC"] */

void TunicaCommand::param(int narg, char **arg)
{
  if (narg < 3)
    error->all(FLERR, "tunica param: expected NAME DEFAULT KIND [SPEC] [\"DOC\"], got {} "
                      "arguments", narg);
  const std::string name = arg[0], kind = arg[2];
  const bool with_spec = kind == "real" || kind == "int" || kind == "choice";
  const bool simple = kind == "yesno" || kind == "string" || kind == "word" || kind == "file";
  if (!with_spec && !simple)
    error->all(FLERR, "tunica param {}: unknown kind '{}' (expected real, int, choice, yesno, "
                      "word, string or file)", name, kind);
  const int nfixed = with_spec ? 4 : 3;
  if (narg < nfixed || narg > nfixed + 1)
    error->all(FLERR, "tunica param {}: kind {} takes {}a description, got {} arguments", name,
               kind, with_spec ? "a range or list and " : "", narg);
  const std::string spec = with_spec ? arg[3] : "";
  const std::string doc = (narg == nfixed + 1) ? arg[nfixed] : "";
  const std::string about = doc.empty() ? "" : " (" + doc + ")";

  Variable *variable = input->variable;
  if (variable->find(name.c_str()) < 0) variable->set(name + " index " + quoted(arg[1]));
  remember_declared(name);
  const char *got = variable->retrieve(name.c_str());
  if (!got)
    error->all(FLERR, "deck variable {} cannot be evaluated; it must be a plain value{}", name,
               about);
  const std::string value = got;

  if (kind == "real" || kind == "int") {
    Interval iv;
    if (!parse_interval(spec, iv))
      error->all(FLERR, "tunica param {}: range '{}' is not an interval such as (0,inf) or "
                        "[0,1)", name, spec);
    double v;
    if (!parse_number(value, v))
      error->all(FLERR, "deck variable {} = '{}' is not a finite number{}", name, value, about);
    if (kind == "int" && v != std::floor(v))
      error->all(FLERR, "deck variable {} = {} is not an integer{}", name, value, about);
    if (!iv.contains(v))
      error->all(FLERR, "deck variable {} = {} must lie in {}{}", name, value, spec, about);
  } else if (kind == "choice") {
    const std::vector<std::string> words = choices(spec);
    bool ok = false;
    for (const auto &w : words) ok = ok || (w == value);
    if (!ok)
      error->all(FLERR, "deck variable {} = '{}' must be one of {}{}", name, value,
                 utils::join_words(words, ", "), about);
  } else if (kind == "yesno") {
    if (value != "yes" && value != "no")
      error->all(FLERR, "deck variable {} = '{}' must be yes or no{}", name, value, about);
  } else if (kind == "file") {
    if (!platform::file_is_readable(value))
      error->all(FLERR, "deck variable {} = '{}' is not a readable file{}", name, value, about);
  } else if (value.find_first_not_of(" \t") == std::string::npos) {
    error->all(FLERR, "deck variable {} = '{}' must not be empty{}", name, value, about);
  } else if (kind == "word" && value.find_first_of(" \t") != std::string::npos) {
    error->all(FLERR, "deck variable {} = '{}' must be one word (a name or path without "
                      "spaces){}", name, value, about);
  }
}

/* tunica check CONDITION "MESSAGE" */

// text with its variables substituted, as the if and print commands do with quoted arguments
std::string TunicaCommand::substituted(const char *text)
{
  int maxcopy = strlen(text) + 1, maxwork = maxcopy;
  auto copy = (char *) memory->smalloc(maxcopy, "tunica:copy");
  auto work = (char *) memory->smalloc(maxwork, "tunica:work");
  strcpy(copy, text);
  input->substitute(copy, work, maxcopy, maxwork, 0);
  const std::string out = copy;
  memory->sfree(copy);
  memory->sfree(work);
  return out;
}

void TunicaCommand::check(int narg, char **arg)
{
  if (narg != 2)
    error->all(FLERR, "tunica check: expected a condition and a message, got {} arguments", narg);
  std::string cond = substituted(arg[0]);
  if (input->variable->evaluate_boolean(&cond[0]) != 0.0) return;
  error->all(FLERR, substituted(arg[1]));
}

/* tunica same VAR A B: VAR = 1 if the words A and B are equal, else 0. The if command cannot
   compare words such as file paths: its Boolean parser reads / and . as operators. */

void TunicaCommand::same(int narg, char **arg)
{
  if (narg != 3)
    error->all(FLERR, "tunica same: expected VAR A B (three words), got {} arguments", narg);
  input->variable->set(fmt::format("{} equal {}", arg[0], strcmp(arg[1], arg[2]) == 0 ? 1 : 0));
}

/* tunica stable_dt VAR COMPUTE */

void TunicaCommand::stable_dt(int narg, char **arg)
{
  if (narg != 2) error->all(FLERR, "tunica stable_dt: expected VAR COMPUTE, got {} arguments", narg);
  Compute *compute = modify->get_compute_by_id(arg[1]);
  if (!compute) error->all(FLERR, "tunica stable_dt: no compute with ID {}", arg[1]);
  auto *stiffness = dynamic_cast<ComputeTunicaStiffness *>(compute);
  if (!stiffness)
    error->all(FLERR, "tunica stable_dt: compute {} is {}, not tunica/stiffness", arg[1],
               compute->style);
  const double dt = stiffness->stable_timestep();
  // a formula cannot read "inf": nothing stiff gives a time step no limit will ever reach
  input->variable->set(fmt::format("{} equal {:.17g}", arg[0], std::isfinite(dt) ? dt : 1e300));
}

/* tunica output PREFIX */

void TunicaCommand::output(int narg, char **arg)
{
  if (narg != 1 && !(narg == 2 && strcmp(arg[1], "keep") == 0))
    error->all(FLERR, "tunica output: expected PREFIX [keep], got {} arguments", narg);
  const bool keep = narg == 2;
  const std::string prefix = arg[0];
  if (prefix.empty()) error->all(FLERR, "tunica output: the output prefix is empty");
  const std::string dir = platform::path_dirname(prefix);
  int ok = 1;
  if (comm->me == 0 && !dir.empty() && dir != "." && !platform::path_is_directory(dir))
    ok = platform::mkdir(dir) == 0;
  MPI_Bcast(&ok, 1, MPI_INT, 0, world);
  if (!ok)
    error->all(FLERR, "tunica output: cannot make the folder {} of the output prefix {}: {}", dir,
               prefix, utils::getsyserror());
  // the lock: one run per prefix
  Tunica::acquire_output(lmp, prefix);
  if (!keep && comm->me == 0) {
    for (const char *ext : {".dat", ".log"}) {
      const std::string old = prefix + ext, aside = prefix + ".prev" + ext;
      if (!platform::file_is_readable(old)) continue;
      if (rename(old.c_str(), aside.c_str()) == 0)
        utils::logmesg(lmp, "tunica output: moved {} of an earlier run to {}\n", old, aside);
      else
        error->warning(FLERR, "tunica output: cannot move {} aside: {}", old,
                       utils::getsyserror());
    }
  }
  utils::logmesg(lmp, "@output {}\n", prefix);
  utils::flush_buffers(lmp);
}

/* tunica watch */

void TunicaCommand::watch(int narg, char **)
{
  if (narg != 0) error->all(FLERR, "tunica watch takes no arguments");
  if (!domain->box_exist) error->all(FLERR, "tunica watch: define the box first");
  if (!modify->get_fix_by_id("TUNICA_RUN")) modify->add_fix("TUNICA_RUN all TUNICA/RUN");
}

/* tunica interrupted VAR */

void TunicaCommand::interrupted(int narg, char **arg)
{
  if (narg != 1) error->all(FLERR, "tunica interrupted: expected a variable name");
  auto fix = dynamic_cast<FixTunicaRun *>(modify->get_fix_by_id("TUNICA_RUN"));
  const int stop = fix ? fix->check_stop() : Tunica::stop_requested_anywhere(lmp);
  input->variable->set(fmt::format("{} equal {}", arg[0], stop));
}

/* The names declared with tunica param, in order, live in the LAMMPS string variable
   tunica_declared of the instance (so they go with it, and a resume file carries them). */

std::vector<std::string> TunicaCommand::declared_names()
{
  const char *list = input->variable->retrieve(DECLARED);
  return list ? utils::split_words(list) : std::vector<std::string>();
}

void TunicaCommand::remember_declared(const std::string &name)
{
  std::vector<std::string> names = declared_names();
  if (std::find(names.begin(), names.end(), name) != names.end()) return;
  names.push_back(name);
  input->variable->set(fmt::format("{} string {}", DECLARED, quoted(utils::join_words(names, " "))));
}

/* tunica save FILE [VAR ...] */

void TunicaCommand::save(int narg, char **arg)
{
  if (narg < 1) error->all(FLERR, "tunica save: expected a file name");
  Variable *variable = input->variable;
  std::string text = fmt::format("# tunica save: the deck variables and state at step {}\n",
                                 update->ntimestep);
  const std::vector<std::string> names = declared_names();
  for (const auto &name : names) {
    const char *value = variable->retrieve(name.c_str());
    if (value) text += fmt::format("variable {} index {}\n", name, quoted(value));
  }
  // a resumed run declares fewer variables (no sample, no model): it keeps the list
  text += fmt::format("variable {} string {}\n", DECLARED, quoted(utils::join_words(names, " ")));
  for (int i = 1; i < narg; i++) {
    if (variable->find(arg[i]) < 0) continue;    // optional state, e.g. of another predictor
    const char *value = variable->retrieve(arg[i]);
    if (!value) continue;
    double v = 0.0;
    if (!parse_number(value, v))
      error->all(FLERR, "tunica save: variable {} = '{}' is not a number", arg[i], value);
    text += fmt::format("variable {} equal {:.17g}\n", arg[i], v);
  }
  text += fmt::format("variable resume_step equal {}\n", update->ntimestep);
  int ok = 1;
  if (comm->me == 0) ok = write_atomic(arg[0], text);
  MPI_Bcast(&ok, 1, MPI_INT, 0, world);
  if (!ok) error->all(FLERR, "tunica save: cannot write {}: {}", arg[0], utils::getsyserror());
}

/* tunica resume_table FILE K */

void TunicaCommand::resume_table(int narg, char **arg)
{
  if (narg != 2) error->all(FLERR, "tunica resume_table: expected FILE K");
  const std::string path = arg[0];
  const double last = utils::numeric(FLERR, arg[1], false, lmp);
  int ok = 1;
  if (comm->me == 0) {
    std::ifstream in(path);
    ok = bool(in);
    std::string line, text;
    while (ok && std::getline(in, line)) {
      if (line.rfind("# status ", 0) == 0) continue;
      const std::size_t first = line.find_first_not_of(" \t");
      if (first == std::string::npos) continue;
      if (line[first] != '#') {
        std::istringstream words(line);
        double k;
        if (!(words >> k) || k > last) continue;
      }
      text += line + "\n";
    }
    if (ok) ok = write_atomic(path, text);
  }
  MPI_Bcast(&ok, 1, MPI_INT, 0, world);
  if (!ok)
    error->all(FLERR, "tunica resume_table: cannot read or rewrite {}: {}", path,
               utils::getsyserror());
}
