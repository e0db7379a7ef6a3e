"""The deck variables a LAMMPS deck declares, read from the deck and its include files.

Every variable a deck of this project reads is declared once, by a line of the plugin's
``tunica param`` command in the layer that uses it::

    tunica param NAME DEFAULT KIND [SPEC] ["DOC"]

(KIND real/int with an interval SPEC such as ``(0,inf)``, choice with ``a|b``, yesno, string or
file; see ``lammps_plugin/src/tunica_command.h``). LAMMPS checks the value at run time; this
module reads the same lines, so that Python knows the names, defaults and ranges without a
copy of them, and checks values before a run starts::

    params = deck_params(inputs_dir() / "stretch_circ.in")
    params["dlambda"].default, params["dlambda"].spec        # '0.02', '(0,1]'
    check_variables(params, {"dlambda": 0.5})                 # {'dlambda': '0.5'}

The include tree is followed through ``include ${inputs}/...`` lines (also those inside
``if`` commands); the model file comes from the variable ``model`` (as models/select.in picks
it). A ``variable NAME index VALUE`` line met before the declaration (a model file setting a
protocol default) becomes the default.
"""

from __future__ import annotations

import difflib
import math
import os
import re
import shlex
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any, Mapping

KINDS = ("real", "int", "choice", "yesno", "word", "string", "file")
_INCLUDE = re.compile(r"(?:^|[\s\"'])include\s+([^\s\"']+)")
_INDEX = re.compile(r"^variable\s+(\S+)\s+index\s+(.+)$")


@dataclass(frozen=True)
class Param:
    """One declared deck variable.

    Attributes
    ----------
    name, default : str
        Its name and default value as written in the deck (a default such as
        ``$(4*v_radius)`` is evaluated by LAMMPS).
    kind : str
        One of ``KINDS``.
    spec : str
        The interval (real, int) or the ``|``-separated choices (choice); '' otherwise.
    doc : str
        Short description, with units.
    file : str
        The deck file that declares it (relative to the inputs folder).
    """

    name: str
    default: str
    kind: str
    spec: str = ""
    doc: str = ""
    file: str = ""

    @property
    def choices(self) -> tuple[str, ...]:
        """The allowed words of a choice (or yes, no)."""
        if self.kind == "yesno":
            return ("yes", "no")
        return tuple(self.spec.split("|")) if self.kind == "choice" else ()

    def interval(self) -> tuple[float, float, bool, bool]:
        """(lo, hi, lo_closed, hi_closed) of a real or int variable."""
        spec = self.spec
        lo, hi = spec[1:-1].split(",")
        return float(lo), float(hi), spec[0] == "[", spec[-1] == "]"

    def check(self, value: Any) -> str:
        """The value as the deck gets it (a string), or ValueError naming the variable."""
        about = f" ({self.doc})" if self.doc else ""
        if self.kind == "yesno" and isinstance(value, bool):
            return "yes" if value else "no"
        if self.kind in ("real", "int"):
            if isinstance(value, bool):
                raise ValueError(f"{self.name} = {value!r} must be a number{about}")
            try:
                number = float(value)
            except (TypeError, ValueError):
                raise ValueError(f"{self.name} = {value!r} is not a number{about}") from None
            if not math.isfinite(number):
                raise ValueError(f"{self.name} = {value!r} is not a finite number{about}")
            if self.kind == "int" and number != math.floor(number):
                raise ValueError(f"{self.name} = {value!r} is not an integer{about}")
            lo, hi, lo_closed, hi_closed = self.interval()
            inside = (number >= lo if lo_closed else number > lo) and \
                (number <= hi if hi_closed else number < hi)
            if not inside:
                raise ValueError(f"{self.name} = {value!r} must lie in {self.spec}{about}")
            return format_value(int(number) if self.kind == "int" else number)
        text = format_value(value)
        if self.kind in ("choice", "yesno") and text not in self.choices:
            raise ValueError(f"{self.name} = {value!r} must be one of "
                             f"{', '.join(self.choices)}{about}")
        if self.kind == "file" and not os.path.isfile(text):
            raise ValueError(f"{self.name} = {value!r} is not a file{about}")
        if self.kind in ("string", "word") and not text.strip():
            raise ValueError(f"{self.name} = {value!r} must not be empty{about}")
        if self.kind == "word" and len(text.split()) != 1:
            raise ValueError(f"{self.name} = {value!r} must be one word (a name or path without "
                             f"spaces){about}")
        return text


def format_value(value: Any) -> str:
    """A value as a deck variable: floats with repr precision (integral ones as integers, so
    that generated data file names match those of a deck run with -var length 600), paths and
    the rest with str()."""
    if isinstance(value, bool):
        return "yes" if value else "no"
    if isinstance(value, float):
        value = float(value)  # numpy floats are floats, but repr() them as np.float64(...)
        return str(int(value)) if value.is_integer() and abs(value) < 1e15 else repr(value)
    return str(value)


def _logical_lines(path: Path) -> list[str]:
    """The commands of a LAMMPS input file: comments removed, '&' continuations joined."""
    out, pending = [], ""
    for raw in path.read_text().splitlines():
        line = _strip_comment(raw).rstrip()
        if line.endswith("&"):
            pending += line[:-1] + " "
            continue
        line = (pending + line).strip()
        pending = ""
        if line:
            out.append(line)
    if pending.strip():
        out.append(pending.strip())
    return out


def _strip_comment(line: str) -> str:
    """The line up to a '#' that is not inside quotes."""
    quote = None
    for i, ch in enumerate(line):
        if quote:
            if ch == quote:
                quote = None
        elif ch in "\"'":
            quote = ch
        elif ch == "#":
            return line[:i]
    return line


def inputs_for(deck: str | os.PathLike) -> Path:
    """The folder of the layers a deck file uses: the nearest of its folder and that folder's
    parents up to two levels that holds ``system/cells.in`` (a scene deck, or an include file
    of a layer), else :func:`tunica.inputs_dir` (as the plugin's ``tunica_inputs`` decides for
    ``lmp -in``)."""
    folder = Path(deck).resolve().parent
    for candidate in (folder, folder.parent, folder.parent.parent):
        if (candidate / "system" / "cells.in").is_file():
            return candidate
    from . import inputs_dir

    return inputs_dir()


def model_file(model: str, inputs: Path) -> Path:
    """The model file the decks use for ``-var model MODEL`` (models/select.in's rule): the
    path itself if it is a file, else ``inputs/models/MODEL.in``."""
    path = Path(model)
    return path if path.is_file() else inputs / "models" / f"{model}.in"


def deck_params(deck: str | os.PathLike, inputs: str | os.PathLike | None = None,
                model: str | None = None) -> dict[str, Param]:
    """The variables `deck` declares, with those of every file it includes, in order.

    Parameters
    ----------
    deck : path
        A scene deck (e.g. ``inputs/stretch_circ.in``) or any include file.
    inputs : path, optional
        The folder that ``${inputs}`` stands for; default :func:`inputs_for`.
    model : str, optional
        The model (name or file) whose coefficients to add; default that of the deck's own
        ``model`` declaration.
    """
    deck = Path(deck).resolve()
    inputs = Path(inputs if inputs is not None else inputs_for(deck)).resolve()
    params: dict[str, Param] = {}
    preset: dict[str, str] = {}  # index variables defined before their declaration
    seen: set[Path] = set()

    def visit(path: Path) -> None:
        if path in seen or not path.is_file():
            return
        seen.add(path)
        for line in _logical_lines(path):
            words = line.split(None, 2)
            if words[:2] == ["tunica", "param"]:
                p = _parse_param(line, path)
                if p.name not in params:
                    if p.name in preset:
                        p = replace(p, default=preset[p.name])
                    params[p.name] = p
                continue
            m = _INDEX.match(line)
            if m and m.group(1) not in params:
                preset.setdefault(m.group(1), _unquote(m.group(2)))
            for target in _INCLUDE.findall(line):
                if target == "${model_file}":
                    name = model or (params["model"].default if "model" in params else None)
                    if name:
                        visit(model_file(name, inputs))
                elif "${inputs}" in target:
                    visit(Path(target.replace("${inputs}", str(inputs))))

    visit(deck)
    return {k: replace(p, file=_relative(p.file, inputs)) for k, p in params.items()}


def _unquote(text: str) -> str:
    words = shlex.split(text)
    return words[0] if len(words) == 1 else text


def _parse_param(line: str, path: Path) -> Param:
    words = shlex.split(line)[2:]
    if len(words) < 3 or words[2] not in KINDS:
        raise ValueError(f"{path}: malformed declaration: {line}")
    name, default, kind = words[:3]
    with_spec = kind in ("real", "int", "choice")
    spec = words[3] if with_spec and len(words) > 3 else ""
    rest = words[4:] if with_spec else words[3:]
    return Param(name, default, kind, spec, rest[0] if rest else "", str(path))


def _relative(path: str, root: Path) -> str:
    try:
        return str(Path(path).relative_to(root))
    except ValueError:
        return path


def check_variables(params: Mapping[str, Param], values: Mapping[str, Any],
                    deck: str = "the deck", extra: tuple[str, ...] = ()) -> dict[str, str]:
    """Check `values` against the declarations; returns them as the strings the deck gets.

    Raises ValueError for a value outside its declared range, or for a name the deck does not
    declare (with the closest declared names), unless it is in `extra`.
    """
    out = {}
    for name, value in values.items():
        if name in params:
            out[name] = params[name].check(value)
        elif name in extra:
            out[name] = format_value(value)
        else:
            close = difflib.get_close_matches(name, list(params), n=3)
            hint = f" (did you mean {', '.join(close)}?)" if close else ""
            raise ValueError(f"{name} is not a variable of {deck}{hint}")
    return out


def describe(params: Mapping[str, Param]) -> str:
    """A table of the variables: name, default, range, description, declaring file."""
    rows = [(p.name, p.default, f"{p.kind} {p.spec}".strip(), p.doc, p.file)
            for p in params.values()]
    widths = [max(len(r[k]) for r in rows) for k in range(3)] if rows else [0, 0, 0]
    return "\n".join(f"{r[0]:<{widths[0]}}  {r[1]:<{widths[1]}}  {r[2]:<{widths[2]}}  {r[3]}"
                     f"  [{r[4]}]" for r in rows)
