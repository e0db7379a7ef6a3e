#include "tunica_command.h"

#include "comm.h"
#include "error.h"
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

std::string quoted(const std::string &value)
{
  if (value.find('"') == std::string::npos) return "\"" + value + "\"";
  return "\"\"\"" + value + "\"\"\"";
}

}    // namespace

void TunicaCommand::command(int narg, char **arg)
{
  if (narg < 1) error->all(FLERR, "tunica: expected a sub-command (param, check or output)");
  const std::string sub = arg[0];
  if (sub == "param")
    param(narg - 1, arg + 1);
  else if (sub == "check")
    check(narg - 1, arg + 1);
  else if (sub == "output")
    output(narg - 1, arg + 1);
  else
    error->all(FLERR, "tunica: unknown sub-command '{}' (expected param, check or output)", sub);
}

/* tunica param NAME DEFAULT KIND [SPEC] ["DOC"] */

void TunicaCommand::param(int narg, char **arg)
{
  if (narg < 3)
    error->all(FLERR, "tunica param: expected NAME DEFAULT KIND [SPEC] [\"DOC\"], got {} "
                      "arguments", narg);
  const std::string name = arg[0], kind = arg[2];
  const bool with_spec = kind == "real" || kind == "int" || kind == "choice";
  const bool simple = kind == "yesno" || kind == "string" || kind == "file";
  if (!with_spec && !simple)
    error->all(FLERR, "tunica param {}: unknown kind '{}' (expected real, int, choice, yesno, "
                      "string or file)", name, kind);
  const int nfixed = with_spec ? 4 : 3;
  if (narg < nfixed || narg > nfixed + 1)
    error->all(FLERR, "tunica param {}: kind {} takes {}a description, got {} arguments", name,
               kind, with_spec ? "a range or list and " : "", narg);
  const std::string spec = with_spec ? arg[3] : "";
  const std::string doc = (narg == nfixed + 1) ? arg[nfixed] : "";
  const std::string about = doc.empty() ? "" : " (" + doc + ")";

  Variable *variable = input->variable;
  if (variable->find(name.c_str()) < 0) variable->set(name + " index " + quoted(arg[1]));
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

/* tunica output PREFIX */

void TunicaCommand::output(int narg, char **arg)
{
  if (narg != 1) error->all(FLERR, "tunica output: expected one output prefix, got {}", narg);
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
  utils::logmesg(lmp, "@output {}\n", prefix);
  utils::flush_buffers(lmp);
}
