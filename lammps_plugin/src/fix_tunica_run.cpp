#include "fix_tunica_run.h"

#include "comm.h"
#include "error.h"
#include "lammps.h"
#include "modify.h"
#include "platform.h"
#include "timer.h"
#include "utils.h"

#include <dlfcn.h>
#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fstream>
#include <map>
#include <mutex>
#include <string>
#include <vector>

using namespace LAMMPS_NS;

namespace {

std::atomic<int> stop_flag{0};

// the output lock of each LAMMPS instance of this process
struct Guard {
  std::string prefix;
  bool own_lock = false;
  // fix TUNICA_RUN exists (tunica watch): its destructor ends the guard with the instance, so a
  // guard still here at exit belongs to a live instance; without it the instance may be gone
  bool watched = false;
};
std::mutex guards_mutex;
std::map<LAMMPS *, Guard> guards;

std::string hostname()
{
  char buf[256] = {0};
  gethostname(buf, sizeof(buf) - 1);
  return buf;
}

// "pid host": the owner of a lock file, or false if the file cannot be read
bool read_lock(const std::string &path, long &pid, std::string &host)
{
  std::ifstream in(path);
  if (!in) return false;
  in >> pid >> host;
  return bool(in);
}

bool process_alive(long pid)
{
  return pid > 0 && (kill((pid_t) pid, 0) == 0 || errno == EPERM);
}

// the last non-empty line of a text file ("" if none or unreadable)
std::string last_line(const std::string &path)
{
  std::ifstream in(path);
  std::string line, last;
  while (std::getline(in, line))
    if (line.find_first_not_of(" \t\r") != std::string::npos) last = line;
  return last;
}

void append_error_status(const std::string &table, const std::string &error)
{
  if (error.empty() || !platform::file_is_readable(table)) return;
  if (last_line(table).rfind("# status ", 0) == 0) return;
  std::string text = error.substr(0, error.find('\n'));
  if (text.rfind("ERROR: ", 0) == 0) text = text.substr(7);
  if (FILE *fp = fopen(table.c_str(), "a")) {
    fmt::print(fp, "# status error: {}\n", text);
    fclose(fp);
  }
}

void release(Guard &g)
{
  if (g.own_lock) unlink((g.prefix + ".lock").c_str());
  g.own_lock = false;
}

// the last ERROR line of a log file ("" if none)
std::string last_error_in(const std::string &log)
{
  std::ifstream in(log);
  std::string line, found;
  while (std::getline(in, line))
    if (line.rfind("ERROR", 0) == 0) found = line.substr(line.find(':') + 1);
  const std::size_t src = found.rfind(" (src/");
  if (src != std::string::npos) found = found.substr(0, src);
  return found.substr(found.find_first_not_of(' ') == std::string::npos ? 0
                                                                        : found.find_first_not_of(' '));
}

// at exit, with a lock still held: lmp ends with exit(1) after an ERROR without deleting its
// LAMMPS instance (a deck that ends normally has deleted it, and with it fix TUNICA_RUN). The
// executable does not keep the message where get_last_error() finds it: the scene's log has it.
void finish_all_at_exit()
{
  std::lock_guard<std::mutex> lock(guards_mutex);
  for (auto &kv : guards) {
    if (!kv.second.own_lock) continue;
    std::string msg = kv.second.watched ? kv.first->error->get_last_error() : std::string();
    if (msg.empty()) msg = last_error_in(kv.second.prefix + ".log");
    if (msg.empty()) msg = "the run stopped with an ERROR (see its output)";
    append_error_status(kv.second.prefix + ".dat", msg);
    release(kv.second);
  }
}

// the first SIGINT or SIGTERM asks for a stop; the same signal again more than 2 s later ends
// the process (a terminal's Ctrl-C reaches both the lmp launcher, which passes it on, and this
// process: the copies arrive together and must not kill it)
std::atomic<long> first_signal_s{0};

void on_signal(int sig)
{
  struct timespec now;
  clock_gettime(CLOCK_MONOTONIC, &now);
  const long first = first_signal_s.load();
  if (first == 0) {
    first_signal_s = (long) now.tv_sec + 1;    // +1: never 0
    stop_flag = 1;
  } else if ((long) now.tv_sec + 1 - first > 2) {
    signal(sig, SIG_DFL);
    raise(sig);
  }
}

}    // namespace

namespace Tunica {

bool stop_requested() { return stop_flag.load() != 0; }

int stop_requested_anywhere(LAMMPS *lmp)
{
  int mine = stop_requested() ? 1 : 0, any = mine;
  MPI_Allreduce(&mine, &any, 1, MPI_INT, MPI_MAX, lmp->world);
  return any;
}

void install_signal_handlers()
{
  // inside a Python process Python owns SIGINT (KeyboardInterrupt); the runner asks for the
  // stop through tunica_request_stop() instead
  if (dlsym(RTLD_DEFAULT, "Py_IsInitialized")) return;
  struct sigaction sa;
  memset(&sa, 0, sizeof(sa));
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

void acquire_output(LAMMPS *lmp, const std::string &prefix)
{
  finish_output(lmp, "");    // a second tunica output: the earlier prefix is free again
  const std::string lock = prefix + ".lock";
  std::string message;
  bool own = false;
  if (lmp->comm->me == 0) {
    const std::string mine = fmt::format("{} {} {}\n", (long) getpid(), hostname(),
                                         (long) std::time(nullptr));
    for (int attempt = 0; attempt < 2 && !own && message.empty(); ++attempt) {
      const int fd = open(lock.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0644);
      if (fd >= 0) {
        if (write(fd, mine.c_str(), mine.size()) < 0) message = "cannot write " + lock;
        close(fd);
        own = message.empty();
        continue;
      }
      if (errno != EEXIST) {
        message = fmt::format("cannot create the lock file {}: {}", lock, utils::getsyserror());
        break;
      }
      long pid = 0;
      std::string host;
      const bool readable = read_lock(lock, pid, host);
      if (readable && host == hostname() && !process_alive(pid)) {
        utils::logmesg(lmp, "WARNING: taking over {}, left by process {} that no longer "
                            "runs\n", lock, pid);
        unlink(lock.c_str());
      } else if (readable) {
        message = fmt::format("the output prefix {} is in use by process {} on {} (lock {}): "
                              "two runs would mix their results; give this run another "
                              "-var out, or delete the lock if that process is gone",
                              prefix, pid, host, lock);
      } else {
        message = fmt::format("the output prefix {} is locked by {}, which cannot be read; "
                              "delete it if no run writes there", prefix, lock);
      }
    }
    if (!own && message.empty()) message = "cannot take the lock " + lock;
  }
  int len = message.size();
  MPI_Bcast(&len, 1, MPI_INT, 0, lmp->world);
  if (len) {
    message.resize(len);
    MPI_Bcast(&message[0], len, MPI_CHAR, 0, lmp->world);
    lmp->error->all(FLERR, message);
  }
  std::lock_guard<std::mutex> guard(guards_mutex);
  Guard &g = guards[lmp];
  g.prefix = prefix;
  g.own_lock = own;
  g.watched = lmp->modify->get_fix_by_id("TUNICA_RUN") != nullptr;
  static bool registered = false;
  if (!registered) registered = (std::atexit(finish_all_at_exit) == 0);
}

void watch_output(LAMMPS *lmp)
{
  std::lock_guard<std::mutex> lock(guards_mutex);
  auto it = guards.find(lmp);
  if (it != guards.end()) it->second.watched = true;
}

void finish_output(LAMMPS *lmp, const std::string &error)
{
  std::lock_guard<std::mutex> lock(guards_mutex);
  auto it = guards.find(lmp);
  if (it == guards.end()) return;
  if (it->second.own_lock) append_error_status(it->second.prefix + ".dat", error);
  release(it->second);
  guards.erase(it);
}

}    // namespace Tunica

// for the Python runner: ask a run in this process to stop at its next step, and forget it;
// release the output locks of this process once its LAMMPS instance is closed
extern "C" __attribute__((visibility("default"))) void tunica_request_stop() { stop_flag = 1; }
extern "C" __attribute__((visibility("default"))) void tunica_clear_stop() { stop_flag = 0; }
extern "C" __attribute__((visibility("default"))) void tunica_release_guards()
{
  std::lock_guard<std::mutex> lock(guards_mutex);
  for (auto &kv : guards) release(kv.second);
  guards.clear();
}

/* ----------------------------------------------------------------------
   fix TUNICA_RUN all TUNICA/RUN   (made by tunica watch)
------------------------------------------------------------------------- */

FixTunicaRun::FixTunicaRun(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), interrupted(0)
{
  if (narg != 3) error->all(FLERR, "fix TUNICA/RUN is internal: use tunica watch");
  Tunica::watch_output(lmp);
}

// the deck is over (or cleared): the run's output lock goes, with a status line after an ERROR
FixTunicaRun::~FixTunicaRun() { Tunica::finish_output(lmp, error->get_last_error()); }

int FixTunicaRun::setmask() { return FixConst::POST_FORCE | FixConst::MIN_POST_FORCE; }

void FixTunicaRun::post_force(int) { check_stop(); }
void FixTunicaRun::min_post_force(int) { check_stop(); }

int FixTunicaRun::check_stop()
{
  if (interrupted) return 1;
  if (!Tunica::stop_requested_anywhere(lmp)) return 0;
  interrupted = 1;
  timer->force_timeout();
  utils::logmesg(lmp, "tunica: stop requested (signal or tunica_request_stop): the run ends "
                      "after this step\n");
  return 1;
}
