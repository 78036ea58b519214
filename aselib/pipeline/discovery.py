"""Discovering the notebooks and reading their `parameters` cells, without starting a kernel.

A notebook is `notebooks/NN_slug.py` in jupytext percent format. Its cell tagged ``parameters`` may hold only plain
literal assignments (``name = 1.5  # comment``), so that the runner can check an override's name and type before any
kernel starts (CONTRIBUTING.md, "Notebooks").
"""
from __future__ import annotations

import ast
import json
import re
from dataclasses import dataclass
from pathlib import Path

NOTEBOOK_FILE = re.compile(r"^(\d\d)_[a-z0-9_]+\.py$")


class NotebookError(ValueError):
    """A notebook source is malformed, or a selection or parameter override does not fit it."""


@dataclass(frozen=True)
class Notebook:
    """One notebook source and the defaults of its parameters cell.

    Attributes
    ----------
    path : pathlib.Path
        The jupytext percent file ``notebooks/NN_slug.py``.
    parameters : dict
        Name -> default value of its ``parameters`` cell (empty when it has none).
    slug : str
        The file's stem, ``NN_slug`` (property).
    number : str
        Its two-digit number ``NN`` (property).
    """

    path: Path
    parameters: dict

    @property
    def slug(self) -> str:
        return self.path.stem

    @property
    def number(self) -> str:
        return self.slug[:2]


_CELL_MARKER = re.compile(r"^# %%(?P<header>.*)$")
_TAGS = re.compile(r"tags=(\[[^\]]*\])")


def parameters_cell_sources(text: str) -> list[str]:
    """The sources of the cells tagged ``parameters`` in a jupytext percent file, read without jupytext.

    A percent cell starts at a line ``# %%`` (optionally ``[markdown]`` and metadata such as
    ``tags=["parameters"]``) and runs to the next one; jupytext drops the blank lines that end a cell, as here.
    Reading the one cell the runner needs this way keeps the runner's start-up free of jupytext and nbformat (a
    test checks the result against jupytext's on every project notebook).

    Parameters
    ----------
    text : str
        The whole text of a jupytext percent file.

    Returns
    -------
    list of str
        The source of each cell tagged ``parameters`` (code cells only), in file order, without its marker line.
    """
    found, current = [], None
    for line in text.splitlines():
        match = _CELL_MARKER.match(line)
        if match:
            if current is not None:
                found.append(current)
            tags = _TAGS.search(match.group("header"))
            try:
                is_parameters = bool(tags) and "parameters" in json.loads(tags.group(1))
            except ValueError:
                is_parameters = False
            current = [] if is_parameters and "[markdown]" not in match.group("header") else None
        elif current is not None:
            current.append(line)
    if current is not None:
        found.append(current)
    return ["\n".join(lines).strip("\n") for lines in found]


def read_parameters(path: Path) -> dict:
    """The defaults of the cell tagged `parameters` in a jupytext notebook, as a dict name -> value.

    Parameters
    ----------
    path : pathlib.Path
        The jupytext percent file.

    Returns
    -------
    dict
        Parameter name -> its literal default; empty for a notebook without a ``parameters`` cell.

    Raises
    ------
    NotebookError
        If more than one cell is tagged ``parameters``, the cell does not parse, or a statement in it is not a
        ``name = literal`` assignment.
    """
    cells = parameters_cell_sources(Path(path).read_text(encoding="utf-8"))
    if len(cells) > 1:
        raise NotebookError(f"{path.name}: more than one cell is tagged 'parameters'")
    if not cells:
        return {}
    try:
        tree = ast.parse(cells[0])
    except SyntaxError as exc:
        raise NotebookError(f"{path.name}: parameters cell does not parse: {exc}") from None
    parameters = {}
    for node in tree.body:
        if not (isinstance(node, ast.Assign) and len(node.targets) == 1 and isinstance(node.targets[0], ast.Name)):
            raise NotebookError(f"{path.name}: parameters cell line {node.lineno}: only 'name = literal' assignments "
                                "are allowed there")
        try:
            parameters[node.targets[0].id] = ast.literal_eval(node.value)
        except ValueError:
            raise NotebookError(f"{path.name}: parameters cell line {node.lineno}: the value of "
                                f"{node.targets[0].id!r} is not a literal") from None
    return parameters


def discover(directory: Path) -> list[Notebook]:
    """All `NN_slug.py` notebooks in `directory`, in order of their numbers.

    Parameters
    ----------
    directory : pathlib.Path
        The notebooks folder.

    Returns
    -------
    list of Notebook
        Each notebook with its parameter defaults, sorted by file name (so by number).

    Raises
    ------
    NotebookError
        If `directory` is not a folder, two notebooks share a number, or a parameters cell is malformed.
    """
    directory = Path(directory)
    if not directory.is_dir():
        raise NotebookError(f"no notebooks folder at {directory}")
    found = sorted(p for p in directory.iterdir() if NOTEBOOK_FILE.match(p.name))
    numbers = [p.name[:2] for p in found]
    duplicates = sorted({n for n in numbers if numbers.count(n) > 1})
    if duplicates:
        raise NotebookError(f"two notebooks share the number(s) {', '.join(duplicates)} in {directory}")
    return [Notebook(p, read_parameters(p)) for p in found]


def select(notebooks: list[Notebook], names: list[str]) -> list[Notebook]:
    """The notebooks named by number ('06') or slug ('06_b747_tail_loss'); all when `names` is empty.

    Parameters
    ----------
    notebooks : list of Notebook
        The discovered notebooks.
    names : list of str
        Numbers or slugs as given on the command line.

    Returns
    -------
    list of Notebook
        The chosen notebooks in the order named, each once.

    Raises
    ------
    NotebookError
        If a name matches no notebook (the message lists the known slugs).
    """
    if not names:
        return list(notebooks)
    chosen = []
    for name in names:
        matches = [nb for nb in notebooks if name in (nb.number, nb.slug)]
        if not matches:
            known = ", ".join(nb.slug for nb in notebooks) or "none"
            raise NotebookError(f"no notebook {name!r} (known: {known})")
        if matches[0] not in chosen:
            chosen.append(matches[0])
    return chosen


def parse_override(text: str):
    """A command-line parameter value: a Python literal when it is one, else the text itself.

    Parameters
    ----------
    text : str
        The value as typed after ``-p NAME``.

    Returns
    -------
    object
        The literal's value (int, float, str, list, ...) or `text` unchanged.
    """
    try:
        return ast.literal_eval(text)
    except (ValueError, SyntaxError):
        return text


def _compatible(default, value) -> bool:
    if isinstance(default, bool):
        return isinstance(value, bool)
    if isinstance(default, int):
        return isinstance(value, int) and not isinstance(value, bool)
    if isinstance(default, float):
        return isinstance(value, (int, float)) and not isinstance(value, bool)
    if isinstance(default, (list, tuple)):
        return isinstance(value, (list, tuple))
    if default is None:
        return True
    return isinstance(value, type(default))


def bind_overrides(notebooks: list[Notebook], overrides: list[tuple[str, str]]) -> dict[str, dict]:
    """Per-notebook parameter overrides, checked against each parameters cell.

    A name applies to every selected notebook that has it; a name that none of them has, or a value whose type
    differs from the default's (an int where a float is expected is fine), is a :class:`NotebookError`.

    Parameters
    ----------
    notebooks : list of Notebook
        The selected notebooks.
    overrides : list of tuple of str
        ``(name, value text)`` pairs from the command line.

    Returns
    -------
    dict of str to dict
        Notebook slug -> {parameter name: parsed value} (an empty dict for a notebook no override applies to; an int
        given for a float default is converted to float).

    Raises
    ------
    NotebookError
        For a name in no selected notebook's parameters cell, or a value of another type than the default's.
    """
    bound: dict[str, dict] = {nb.slug: {} for nb in notebooks}
    for name, text in overrides:
        value = parse_override(text)
        owners = [nb for nb in notebooks if name in nb.parameters]
        if not owners:
            raise NotebookError(f"parameter {name!r} is not in the parameters cell of "
                                f"{', '.join(nb.slug for nb in notebooks)}")
        for nb in owners:
            default = nb.parameters[name]
            if not _compatible(default, value):
                raise NotebookError(f"parameter {name!r} of {nb.slug} expects {type(default).__name__} "
                                    f"(default {default!r}), got {type(value).__name__} {value!r}")
            if isinstance(default, float) and isinstance(value, int):
                value = float(value)
            bound[nb.slug][name] = value
    return bound
