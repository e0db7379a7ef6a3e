"""Run a deck of this project: in this process through the ``lammps`` module, or as an
``lmp`` (``mpiexec -n N lmp``) subprocess. Both give the same results; every scene, test and
benchmark runs its decks through :func:`run_deck`.

    run = run_deck(inputs_dir() / "stretch_circ.in", {"length": 600, "ftol": 0.5})
    run.output        # the output prefix the deck announced ("@output PREFIX")

A LAMMPS ERROR becomes a :class:`LammpsError` carrying the ERROR line and the log file. Deck
variables are defined before the deck runs (``variable NAME index VALUE``), so they take the
place of the deck's defaults exactly as ``-var NAME VALUE`` does on the command line; the
caller checks them against the deck's declarations first (:mod:`tunica.decks`).

The subprocess runs the LAMMPS binary of the wheel directly (not its Python launcher), with
the environment the launcher would give it, so that a signal sent to it reaches LAMMPS.
"""

from __future__ import annotations

import collections
import os
import shutil
import subprocess
import sys
import tempfile
import threading
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Iterable, Mapping

from . import _plugin, decks, formats

OUTPUT_MARKER = "@output "


class LammpsError(RuntimeError):
    """A deck stopped with a LAMMPS ERROR.

    Attributes
    ----------
    error : str
        The ERROR line (without the source location).
    log : Path or None
        The deck's log file, when it has announced one.
    deck : Path
        The deck that was run.
    """

    def __init__(self, text: str, deck: Path, log: Path | None = None):
        self.error = error_line(text) or (text.strip().splitlines() or ["ERROR"])[-1]
        self.deck, self.log = deck, log
        super().__init__(self.error)

    def __str__(self) -> str:
        where = f"; log {self.log}" if self.log else ""
        return f"{self.error} [{self.deck.name}{where}]"


def error_line(text: str) -> str:
    """The first LAMMPS ERROR line of `text`, without the source location; '' if none."""
    for line in text.splitlines():
        if line.startswith("ERROR"):
            msg = line.split(":", 1)[1].strip() if ":" in line else line
            if msg.endswith(")") and " (src/" in msg:
                msg = msg[: msg.rindex(" (src/")]
            return "ERROR: " + msg
    return ""


@dataclass
class DeckRun:
    """What :func:`run_deck` did.

    Attributes
    ----------
    deck : Path
    variables : dict
        The deck variables that were set.
    output : Path or None
        The output prefix the deck announced with a line ``@output PREFIX`` (relative to the
        working directory of the run, as the deck sees it).
    log : Path or None
        ``<output>.log``, when it exists.
    wall : float
        Wall time [s].
    nprocs : int
    lines : list of str
        The last lines LAMMPS printed.
    """

    deck: Path
    variables: dict[str, str]
    output: Path | None = None
    log: Path | None = None
    wall: float = 0.0
    nprocs: int = 1
    lines: list[str] = field(default_factory=list)


def lmp_binary() -> Path:
    """The LAMMPS executable of the lammps wheel (the ``lmp`` on PATH is a Python launcher
    that starts it as a child process)."""
    import importlib.util

    spec = importlib.util.find_spec("lammps")
    if spec is None or spec.origin is None:
        raise FileNotFoundError("the lammps package is not installed (pip install 'lammps[mpi]')")
    binary = Path(spec.origin).parent / "lmp"
    if not binary.is_file():
        raise FileNotFoundError(f"no LAMMPS executable at {binary}")
    return binary


def lmp_environment() -> dict[str, str]:
    """The environment for :func:`lmp_binary`: MPICH's library on the loader path and this
    plugin on LAMMPS_PLUGIN_PATH (what the wheel's launcher does)."""
    env = dict(os.environ)
    libdir = _plugin.mpi_libdir()
    if libdir:
        env["LD_LIBRARY_PATH"] = ":".join(p for p in [env.get("LD_LIBRARY_PATH", ""), libdir] if p)
    paths = [p for p in env.get("LAMMPS_PLUGIN_PATH", "").split(":") if p]
    if _plugin.plugin_dir() not in paths:
        env["LAMMPS_PLUGIN_PATH"] = ":".join([_plugin.plugin_dir()] + paths)
    return env


def lmp_command(nprocs: int = 1) -> list[str]:
    """The command line that starts LAMMPS on `nprocs` MPI ranks."""
    if nprocs < 1:
        raise ValueError(f"nprocs = {nprocs} must be at least 1")
    binary = str(lmp_binary())
    if nprocs == 1:
        return [binary]
    mpiexec = shutil.which("mpiexec")
    if mpiexec is None:
        raise FileNotFoundError("mpiexec is not on PATH (it comes with the mpich wheel)")
    return [mpiexec, "-n", str(nprocs), binary]


def variable_command(name: str, value: str) -> str:
    """``variable NAME index VALUE``, quoted so that any text survives."""
    quote = '"""' if '"' in value else '"'
    return f"variable {name} index {quote}{value}{quote}"


#: deck variables naming a command a deck shells out to -> (console script, module to run
#: with this Python when the script is not on PATH, as in a source tree)
TOOL_COMMANDS = {"lattice_cmd": ("tunica-lattice", "tunica.cli_lattice"),
                 "stent_cmd": ("tunica-stent", "tunica.scenes.stent.cli")}


def tool_commands(values: Mapping[str, str], declared: Iterable[str]) -> dict[str, str]:
    """`values` with the tool commands of :data:`TOOL_COMMANDS` that the deck declares
    (`declared`: its variable names) and `values` does not set, filled in with
    ``python -m module`` when the console script is not on PATH (tests from a source tree)."""
    out = dict(values)
    for name, (script, module) in TOOL_COMMANDS.items():
        if name in declared and name not in out and shutil.which(script) is None:
            out[name] = f"{sys.executable} -m {module}"
    return out


def run_scene(deck: Path, deck_variables: Mapping[str, Any], *,
              progress_prefixes: tuple[str, ...] = (), nprocs: int = 1,
              progress: bool | Callable[[str], None] = True, in_process: bool | None = None,
              lmp: Any = None, cwd: str | os.PathLike | None = None,
              timeout: float | None = None) -> DeckRun:
    """Run a scene's deck the way every scene package does: check `deck_variables` against
    the deck's declarations (ValueError naming a bad one), fill in the tool commands it
    declares (:data:`TOOL_COMMANDS`), show progress, run (:func:`run_deck`), and return the
    run with its output prefix resolved against `cwd`.

    progress : True prints the lines starting with one of `progress_prefixes`; a callable gets
    every line; False is silent. timeout: see :func:`run_deck`.
    """
    params = decks.deck_params(deck, model=deck_variables.get("model"))
    values = tool_commands(decks.check_variables(params, dict(deck_variables), deck.name),
                           params)

    def show(line: str) -> None:
        if line.startswith(progress_prefixes):
            print("  " + line, flush=True)

    on_line = progress if callable(progress) else (show if progress else None)
    done = run_deck(deck, values, nprocs=nprocs, in_process=in_process, lmp=lmp,
                    on_line=on_line, cwd=cwd, timeout=timeout)
    if done.output is None:
        raise RuntimeError(f"{deck.name} did not announce its output prefix")
    if cwd is not None and not done.output.is_absolute():
        done.output = Path(cwd) / done.output
    return done


def run_deck(deck: str | os.PathLike, variables: Mapping[str, Any] | None = None, *,
             nprocs: int = 1, in_process: bool | None = None, cwd: str | os.PathLike | None = None,
             on_line: Callable[[str], None] | None = None, lmp: Any = None,
             timeout: float | None = None) -> DeckRun:
    """Run `deck` with `variables` and return what it did.

    Parameters
    ----------
    deck : path
        The deck file.
    variables : mapping, optional
        Deck variables {name: value} (values are passed as their str()); ``inputs`` (the
        folder of the layers) defaults to :func:`tunica.decks.inputs_for`.
    nprocs : int
        MPI ranks; more than one needs the subprocess.
    in_process : bool, optional
        Run through the lammps module in this process (default when nprocs is 1) or as a
        subprocess.
    cwd : path, optional
        Working directory of a subprocess run (an in-process run uses the current one).
    on_line : callable, optional
        Called with every line LAMMPS prints, as it prints it.
    lmp : lammps.lammps, optional
        A fresh LAMMPS instance (no box yet) with the plugin loaded, for an in-process run;
        default a new one (``tunica.lammps()``), closed at the end.
    timeout : float, optional
        Seconds after which the run is stopped, as a Ctrl-C would stop it (in process: the
        plugin's stop request; a subprocess: SIGTERM): the deck writes its status line and
        keeps what it finished; then LammpsError "ERROR: timeout after <timeout> s".

    Raises
    ------
    LammpsError
        When LAMMPS stops with an ERROR (or the subprocess fails).
    """
    deck = Path(deck).resolve()
    if not deck.is_file():
        raise FileNotFoundError(f"no deck {deck}")
    values = {str(k): str(v) for k, v in (variables or {}).items()}
    values.setdefault("inputs", str(decks.inputs_for(deck)))
    if in_process is None:
        in_process = nprocs == 1
    if in_process and nprocs != 1:
        raise ValueError("an in-process run has one MPI rank; use in_process=False for nprocs > 1")
    result = DeckRun(deck=deck, variables=values, nprocs=nprocs)
    tail: collections.deque[str] = collections.deque(maxlen=200)

    def seen(line: str) -> None:
        tail.append(line)
        if line.startswith(OUTPUT_MARKER):
            result.output = Path(line[len(OUTPUT_MARKER):].strip())
        if on_line is not None:
            on_line(line)

    t0 = time.perf_counter()
    try:
        if in_process:
            _run_in_process(deck, values, lmp, seen, timeout)
        else:
            _run_subprocess(deck, values, nprocs, cwd, seen, timeout)
    except LammpsError as err:
        err.log = _log_of(result.output, cwd)
        # a table the deck could not end (an ERROR): its status line says why
        if result.output is not None:
            table = result.output.with_name(result.output.name + ".dat")
            formats.end_table(table if cwd is None or table.is_absolute() else Path(cwd) / table,
                              "error: " + err.error.removeprefix("ERROR: "))
        raise
    finally:
        result.wall = time.perf_counter() - t0
        result.lines = list(tail)
    result.log = _log_of(result.output, cwd)
    return result


def _log_of(output: Path | None, cwd: str | os.PathLike | None) -> Path | None:
    if output is None:
        return None
    log = output.with_name(output.name + ".log")
    if cwd is not None and not log.is_absolute():
        log = Path(cwd) / log
    return log if log.is_file() else None


class _FileTail(threading.Thread):
    """Background thread: hand each new line of a growing text file to `callback`."""

    def __init__(self, path: Path, callback: Callable[[str], None]):
        super().__init__(daemon=True)
        self.path, self.callback = path, callback
        self.stop = threading.Event()
        self.pos, self.partial = 0, ""

    def poll(self) -> None:
        try:
            with open(self.path, errors="replace") as f:
                f.seek(self.pos)
                text = f.read()
                self.pos = f.tell()
        except OSError:
            return
        lines = (self.partial + text).split("\n")
        self.partial = lines.pop()
        for line in lines:
            self.callback(line)

    def run(self) -> None:
        while not self.stop.wait(0.2):
            self.poll()

    def finish(self) -> None:
        self.stop.set()
        self.join()
        self.poll()
        if self.partial:
            self.callback(self.partial)
            self.partial = ""


def _run_in_process(deck: Path, values: dict[str, str], lmp: Any,
                    seen: Callable[[str], None], timeout: float | None = None) -> None:
    """Run the deck in a worker thread, so that Ctrl-C reaches this (main) thread while LAMMPS
    runs: it asks the plugin to stop the run at its next step (the deck then writes its status
    line and ends), waits for that, and raises KeyboardInterrupt."""
    outcome: dict[str, BaseException] = {}
    done = threading.Event()
    with tempfile.TemporaryDirectory(prefix="tunica_run_") as tmp:
        screen = Path(tmp) / "screen.txt"

        def work() -> None:
            instance, tail = lmp, None
            try:
                if instance is None:
                    import tunica

                    # -nonbuf: the screen file is read while LAMMPS writes it
                    instance = tunica.lammps(cmdargs=["-nocite", "-log", "none", "-screen",
                                                      str(screen), "-nonbuf"])
                tail = _FileTail(screen, seen)
                tail.start()
                for name, value in values.items():
                    instance.command(variable_command(name, value))
                instance.file(str(deck))
            except Exception as exc:  # the lammps module raises a plain Exception on an ERROR
                outcome["error"] = exc
            finally:
                if tail is not None:
                    tail.finish()
                if lmp is None and instance is not None:
                    instance.close()
                elif instance is not None:
                    instance.flush_buffers()
                _plugin.release_guards()
                done.set()

        _plugin.clear_stop()
        worker = threading.Thread(target=work, name="tunica-lammps", daemon=True)
        worker.start()
        interrupted = timed_out = False
        deadline = None if timeout is None else time.monotonic() + timeout
        # an Event, not Thread.join(): a KeyboardInterrupt inside join() can leave the thread
        # marked as stopped while it still runs (CPython)
        while not done.is_set():
            try:
                done.wait(0.1)
                if deadline is not None and not timed_out and time.monotonic() > deadline:
                    timed_out = True
                    _plugin.request_stop()
            except KeyboardInterrupt:
                if interrupted:
                    raise
                interrupted = True
                _plugin.request_stop()
                print("tunica: stopping the run at its next step (Ctrl-C again to stop "
                      "waiting)", file=sys.stderr, flush=True)
    if interrupted:
        raise KeyboardInterrupt(f"{deck.name} was interrupted; what it finished is kept")
    if timed_out:
        raise LammpsError(f"ERROR: timeout after {timeout} s", deck)
    if "error" in outcome:
        raise LammpsError(str(outcome["error"]), deck) from None


def _run_subprocess(deck: Path, values: dict[str, str], nprocs: int,
                    cwd: str | os.PathLike | None, seen: Callable[[str], None],
                    timeout: float | None) -> None:
    with tempfile.TemporaryDirectory(prefix="tunica_run_") as tmp:
        # the variables as commands in a small deck that includes the real one: -var cannot
        # pass values that start with '-'
        wrapper = Path(tmp) / "run.in"
        wrapper.write_text("".join(variable_command(k, v) + "\n" for k, v in values.items())
                           + f'include "{deck}"\n')
        cmd = lmp_command(nprocs) + ["-in", str(wrapper), "-nocite", "-log", "none", "-nonbuf"]
        proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                                cwd=cwd, env=lmp_environment(), errors="replace")
        lines: list[str] = []
        deadline = None if timeout is None else time.monotonic() + timeout
        interrupted = False
        try:
            assert proc.stdout is not None
            for line in proc.stdout:
                line = line.rstrip("\n")
                lines.append(line)
                del lines[:-400]
                seen(line)
                if deadline is not None and time.monotonic() > deadline:
                    proc.terminate()
                    raise LammpsError(f"ERROR: timeout after {timeout} s", deck)
            rc = proc.wait()
        except KeyboardInterrupt:
            # SIGTERM: LAMMPS stops at its next step and the deck writes its status line
            interrupted = True
            proc.terminate()
            try:
                for line in proc.stdout or []:
                    seen(line.rstrip("\n"))
                proc.wait(timeout=120)
            except (subprocess.TimeoutExpired, KeyboardInterrupt):
                proc.kill()
            raise KeyboardInterrupt(f"{deck.name} was interrupted; what it finished is kept") \
                from None
        except BaseException:
            if proc.poll() is None:
                proc.terminate()
                try:
                    proc.wait(timeout=30)
                except subprocess.TimeoutExpired:
                    proc.kill()
            raise
        if rc != 0:
            text = "\n".join(lines)
            raise LammpsError(error_line(text) or f"ERROR: LAMMPS exited with status {rc}: "
                              + " | ".join(lines[-5:]), deck)
