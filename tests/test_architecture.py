"""The package's layering rules (README, "Architecture"), read off the import statements of every aselib module.

The rules: the general subpackages (dynamics, structures, aero, control) never import ``aselib.aircraft`` or
``aselib.pipeline``; ``aselib.pipeline`` imports no physics; one aircraft package never imports another (except
through a module named in ``SHARED_AIRCRAFT_MODULES``); nothing imports a notebook; no module imports another
module's private (underscore) names; and the module import graph has no cycle. Each test below fails naming the
offending import.
"""
from __future__ import annotations

import ast
import functools
from pathlib import Path

import pytest

from aselib.datafile import REPO_ROOT

PACKAGE = REPO_ROOT / "aselib"
GENERAL = ("dynamics", "structures", "aero", "control")
#: modules of one aircraft package that other aircraft packages may import (none today)
SHARED_AIRCRAFT_MODULES: frozenset[str] = frozenset()


@functools.cache
def _parsed_text(text: str, filename: str) -> ast.AST:
    return ast.parse(text, filename=filename)


def parse(path: Path) -> ast.AST:
    """The syntax tree of a file, parsed once per session for a given content (the rules below only read it)."""
    return _parsed_text(path.read_text(), str(path))


def module_name(path: Path) -> str:
    parts = path.relative_to(REPO_ROOT).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def imports_of(path: Path) -> list[tuple[str, list[str], int]]:
    """(imported module, imported names, line) for every import in a file, relative imports resolved."""
    tree = parse(path)
    here = module_name(path).split(".")
    package = here if path.name == "__init__.py" else here[:-1]
    found = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            found += [(alias.name, [], node.lineno) for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package[: len(package) - node.level + 1]
                target = ".".join(base + ([node.module] if node.module else []))
            else:
                target = node.module or ""
            found.append((target, [alias.name for alias in node.names], node.lineno))
    return found


MODULES = {module_name(p): p for p in sorted(PACKAGE.rglob("*.py"))}


def _resolve(target: str, names: list[str]) -> list[str]:
    """The aselib modules an import statement loads (``from aselib.x import mod`` counts ``aselib.x.mod``)."""
    if not target.startswith("aselib"):
        return []
    loaded = [target] if target in MODULES else []
    loaded += [f"{target}.{n}" for n in names if f"{target}.{n}" in MODULES]
    return loaded


def _edges():
    for name, path in MODULES.items():
        for target, names, line in imports_of(path):
            for loaded in _resolve(target, names):
                yield name, loaded, names, line


def _subpackage(module: str) -> str:
    parts = module.split(".")
    if len(parts) > 2 and parts[1] == "aircraft":
        return ".".join(parts[:3])
    return ".".join(parts[:2])


def test_the_layout_has_the_documented_subpackages():
    for sub in GENERAL + ("pipeline", "aircraft.hale", "aircraft.bwb", "aircraft.transport", "aircraft.section"):
        assert f"aselib.{sub}" in MODULES, f"aselib.{sub} is missing (README, Architecture)"
    flat = [m for m in MODULES if m.count(".") == 1 and m not in {f"aselib.{s}" for s in GENERAL + ("pipeline", "aircraft")}]
    assert flat == ["aselib.datafile"], f"modules outside the subpackages: {flat}"


@pytest.mark.parametrize("general", GENERAL)
def test_general_subpackages_import_no_aircraft_and_no_pipeline(general):
    bad = [f"{src} line {line} imports {dst}" for src, dst, _, line in _edges()
           if src.startswith(f"aselib.{general}") and dst.startswith(("aselib.aircraft", "aselib.pipeline"))]
    assert not bad, bad


def test_pipeline_imports_no_physics():
    bad = [f"{src} line {line} imports {dst}" for src, dst, _, line in _edges()
           if src.startswith("aselib.pipeline") and not dst.startswith(("aselib.pipeline", "aselib.datafile"))
           and dst != "aselib"]
    assert not bad, bad


def test_aircraft_packages_do_not_import_each_other():
    bad = [f"{src} line {line} imports {dst}" for src, dst, _, line in _edges()
           if src.startswith("aselib.aircraft.") and dst.startswith("aselib.aircraft.")
           and _subpackage(src) != _subpackage(dst) and dst not in SHARED_AIRCRAFT_MODULES]
    assert not bad, bad


def test_nothing_imports_a_notebook():
    notebooks = {p.stem for p in (REPO_ROOT / "notebooks").glob("*.py")}
    bad = [f"{name} line {line} imports {target}" for name, path in MODULES.items()
           for target, _, line in imports_of(path)
           if target.split(".")[0] in notebooks or target.startswith("notebooks")]
    assert not bad, bad


def _private(name: str) -> bool:
    return name.startswith("_") and not (name.startswith("__") and name.endswith("__"))


def _internal_of(dst: str, src: str) -> bool:
    """Whether `dst` is a private (``_underscore``) module of `src`'s own package, whose names `src` may use."""
    package, _, last = dst.rpartition(".")
    return _private(last) and package == src.rpartition(".")[0]


def test_no_private_name_is_imported_from_another_module():
    bad = [f"{src} line {line} imports {n} from {dst}" for src, dst, names, line in _edges()
           for n in names if _private(n) and dst != src and not _internal_of(dst, src)]
    assert not bad, bad


def _defined_private_names(tree: ast.AST) -> tuple[set[str], set[str]]:
    """(private names a module defines at top level, private attributes its classes define or assign).

    Class attributes are the methods and class-level names of the module's classes and every ``self._x = ...``
    (or ``cls._x``) assignment in its code."""
    top, members = set(), set()
    for node in getattr(tree, "body", []):
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)):
            top.add(node.name)
        elif isinstance(node, (ast.Assign, ast.AnnAssign)):
            targets = node.targets if isinstance(node, ast.Assign) else [node.target]
            top |= {t.id for t in targets if isinstance(t, ast.Name)}
    for node in ast.walk(tree):
        if isinstance(node, ast.ClassDef):
            for item in node.body:
                if isinstance(item, (ast.FunctionDef, ast.AsyncFunctionDef)):
                    members.add(item.name)
                elif isinstance(item, (ast.Assign, ast.AnnAssign)):
                    targets = item.targets if isinstance(item, ast.Assign) else [item.target]
                    members |= {t.id for t in targets if isinstance(t, ast.Name)}
        elif isinstance(node, ast.Attribute) and isinstance(node.ctx, ast.Store) and isinstance(
                node.value, ast.Name) and node.value.id in ("self", "cls"):
            members.add(node.attr)
    return {n for n in top if _private(n)}, {n for n in members if _private(n)}


def _bindings(path: Path) -> dict[str, str]:
    """Names a file binds to aselib modules or objects by import -> the dotted name imported."""
    tree = parse(path)
    here = module_name(path).split(".")
    package = here if path.name == "__init__.py" else here[:-1]
    bound = {}
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for alias in node.names:
                if alias.name.startswith("aselib"):
                    bound[alias.asname or "aselib"] = alias.name if alias.asname else "aselib"
        elif isinstance(node, ast.ImportFrom):
            base = package[: len(package) - node.level + 1] if node.level else []
            target = ".".join(base + ([node.module] if node.module else []))
            if target.startswith("aselib"):
                for alias in node.names:
                    bound[alias.asname or alias.name] = f"{target}.{alias.name}"
    return bound


def private_accesses(path: Path, owners: dict[str, set[str]]) -> list[str]:
    """Attribute accesses ``x._name`` in a file that reach another aselib module's private name.

    Three kinds are found: ``x`` is a name the file imported from aselib (a module or one of its objects), e.g.
    ``frames._vector``; ``x`` is an argument annotated with a class imported from another aselib module, e.g.
    ``beam._Mb`` with ``beam: StrainBeam``; or ``x`` is anything but ``self``/``cls``/``super()`` and ``_name`` is
    defined only in other aselib modules (`owners`: private name -> the modules defining it), e.g.
    ``model._check(...)`` on another module's class. A private module of the file's own package may be used.
    (Without a type the reader cannot tell ``other._x`` from an access to the file's own ``_x`` when both modules
    define that name.)"""
    tree = parse(path)
    here = module_name(path)
    imported = _bindings(path)
    bad = []
    # arguments annotated with a class imported from another aselib module: ``beam: StrainBeam`` -> beam._x
    typed: dict[int, str] = {}
    for func in ast.walk(tree):
        if isinstance(func, (ast.FunctionDef, ast.AsyncFunctionDef)):
            for arg in func.args.posonlyargs + func.args.args + func.args.kwonlyargs:
                note = arg.annotation
                name = (note.id if isinstance(note, ast.Name) else note.value if isinstance(note, ast.Constant)
                        and isinstance(note.value, str) else None)
                if name in imported:
                    origin = imported[name]
                    module = origin if origin in MODULES else origin.rpartition(".")[0]
                    if module != here and not _internal_of(module, here):
                        for use in ast.walk(func):
                            if isinstance(use, ast.Attribute) and isinstance(use.value, ast.Name) \
                                    and use.value.id == arg.arg:
                                typed[id(use)] = origin
    for node in ast.walk(tree):
        if not (isinstance(node, ast.Attribute) and _private(node.attr)):
            continue
        base = node.value
        if id(node) in typed:
            bad.append(f"{here} line {node.lineno}: {ast.unparse(node)} (of a {typed[id(node)]})")
            continue
        if isinstance(base, ast.Name) and base.id in ("self", "cls") or (
                isinstance(base, ast.Call) and isinstance(base.func, ast.Name) and base.func.id == "super"):
            continue
        if isinstance(base, ast.Name) and base.id in imported:
            origin = imported[base.id]
            module = origin if origin in MODULES else origin.rpartition(".")[0]
            if module != here and not _internal_of(module, here):
                bad.append(f"{here} line {node.lineno}: {base.id}.{node.attr} ({origin})")
            continue
        defined_in = owners.get(node.attr, set())
        if defined_in and here not in defined_in and not any(_internal_of(m, here) for m in defined_in):
            bad.append(f"{here} line {node.lineno}: {ast.unparse(node)} (a private name of {', '.join(sorted(defined_in))})")
    return bad


def _private_name_owners() -> dict[str, set[str]]:
    """Private names defined in aselib modules (top level or class member) -> the modules defining each."""
    owners: dict[str, set[str]] = {}
    for name, path in MODULES.items():
        top, members = _defined_private_names(parse(path))
        for n in top | members:
            owners.setdefault(n, set()).add(name)
    return owners


def test_no_private_name_of_another_module_is_accessed():
    owners = _private_name_owners()
    bad = [b for path in MODULES.values() for b in private_accesses(path, owners)]
    assert not bad, bad


def test_the_module_import_graph_has_no_cycle():
    graph: dict[str, set[str]] = {m: set() for m in MODULES}
    for src, dst, _, _ in _edges():
        # a package's __init__ is loaded by importing any of its modules; only module-to-module edges form cycles
        if dst != src and not MODULES[dst].name == "__init__.py":
            graph[src].add(dst)
    state: dict[str, int] = {}
    stack: list[str] = []

    def visit(node):
        state[node] = 1
        stack.append(node)
        for nxt in sorted(graph[node]):
            if state.get(nxt) == 1:
                cycle = stack[stack.index(nxt):] + [nxt]
                raise AssertionError("import cycle: " + " -> ".join(cycle))
            if nxt not in state:
                visit(nxt)
        stack.pop()
        state[node] = 2

    for module in sorted(graph):
        if module not in state:
            visit(module)


def test_the_checker_sees_a_broken_rule(tmp_path):
    """The reader of import statements is itself checked: a planted violation is found."""
    planted = tmp_path / "aselib" / "control" / "bad.py"
    planted.parent.mkdir(parents=True)
    planted.write_text("from aselib.aircraft.hale import model\nfrom ..pipeline.outputs import _check_name\n")
    global REPO_ROOT
    saved = REPO_ROOT
    try:
        REPO_ROOT = tmp_path
        found = imports_of(planted)
    finally:
        REPO_ROOT = saved
    assert ("aselib.aircraft.hale", ["model"], 1) in found
    assert ("aselib.pipeline.outputs", ["_check_name"], 2) in found


def test_the_checker_sees_a_private_access(tmp_path):
    """A planted module reaching a sibling's private helper through its module, and another module's private method
    through an object, is reported twice; its own private names and a private module of its package are not."""
    planted = tmp_path / "aselib" / "dynamics" / "bad.py"
    planted.parent.mkdir(parents=True)
    planted.write_text("from aselib.dynamics import frames, _checks\n"
                       "check = frames._vector\n"
                       "ok = _checks.vector\n"
                       "class Own:\n    def _mine(self):\n        return 1\n"
                       "def use(model, own):\n    own._mine()\n    _checks._helper\n    return model._check(1)\n"
                       "from aselib.structures.strain_beam import StrainBeam\n"
                       "def typed(beam: StrainBeam, other: Own):\n    return beam._Mb, other._Mb\n")
    global REPO_ROOT
    saved = REPO_ROOT
    try:
        REPO_ROOT = tmp_path
        found = private_accesses(planted, {"_check": {"aselib.aircraft.transport.six_dof"},
                                           "_mine": {"aselib.dynamics.bad"}})
    finally:
        REPO_ROOT = saved
    assert found == ["aselib.dynamics.bad line 2: frames._vector (aselib.dynamics.frames)",
                     "aselib.dynamics.bad line 10: model._check (a private name of aselib.aircraft.transport.six_dof)",
                     "aselib.dynamics.bad line 13: beam._Mb (of a aselib.structures.strain_beam.StrainBeam)"]
