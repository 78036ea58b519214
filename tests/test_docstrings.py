"""The public API carries numpydoc docstrings, so that an API reference can be generated from them.

CONTRIBUTING.md ("Library conventions"): every public function, class and public method has a docstring with a
one-line summary; a function or method that takes arguments (besides ``self``/``cls``) has a ``Parameters``
section naming every one of them (``*args``/``**kwargs`` too, written with or without their stars); one that
returns a value has a ``Returns`` (or, for a generator, ``Yields``) section. A callable returns nothing when it is
annotated ``-> None``, is ``__init__`` or a property, or has no ``return <value>`` in its own body. A dataclass
lists every field in an ``Attributes`` (or ``Parameters``) section; an ordinary class with an ``__init__`` taking
arguments names them in a ``Parameters`` section of the class or of ``__init__``. A property has a docstring of its
own or is listed in its class's ``Attributes`` section. A callable whose own body raises an exception (a ``raise X``
statement, not a bare re-raise) has a ``Raises`` section; for ``__init__`` and a dataclass's ``__post_init__`` that
section may be the class's. (Exceptions raised by the helpers a function calls cannot be read off its body; they
are documented by hand and not checked here.)

The check reads sections the way numpydoc does: a title line followed by a line of dashes, then entries
``name : type`` (or ``a, b : type``) at the section's indentation. It is parametrized by module, so a failure
names the module and every offending function. Private names (leading underscore) and private modules are not
checked. ``COVERED_PACKAGES`` is the whole library; a module not yet documented to this standard would be
listed in ``PENDING_MODULES`` with its reason (none is).
"""
from __future__ import annotations

import ast
import dataclasses
import importlib
import inspect
import pkgutil
import re
import textwrap

import pytest

#: packages (or single modules) whose every public module is checked: the whole library
COVERED_PACKAGES: tuple[str, ...] = ("aselib",)
#: modules inside a covered package that are not yet documented to this standard, each with the reason
PENDING_MODULES: dict[str, str] = {}

SECTION_TITLES = ("Parameters", "Returns", "Yields", "Raises", "Attributes", "Other Parameters", "Notes",
                  "Examples", "See Also", "References", "Warns", "Methods", "Receives", "Warnings")


def covered_modules() -> list[str]:
    names = []
    for package_name in COVERED_PACKAGES:
        package = importlib.import_module(package_name)
        names.append(package_name)
        if hasattr(package, "__path__"):
            for info in pkgutil.walk_packages(package.__path__, prefix=package_name + "."):
                names.append(info.name)
    public = [n for n in names if not any(part.startswith("_") for part in n.split("."))]
    return sorted(n for n in set(public) if n not in PENDING_MODULES)


def sections(doc: str) -> dict[str, list[str]]:
    """numpydoc sections of a docstring: title -> the lines under its dashes (dedented)."""
    lines = inspect.cleandoc(doc).splitlines()
    found: dict[str, list[str]] = {}
    current = None
    i = 0
    while i < len(lines):
        line = lines[i]
        # as numpydoc reads it: a title after a blank line (the summary runs to the first blank line)
        if (i + 1 < len(lines) and line.strip() in SECTION_TITLES and (i == 0 or not lines[i - 1].strip())
                and re.fullmatch(r"\s*-{3,}\s*", lines[i + 1])):
            current = line.strip()
            found[current] = []
            i += 2
            continue
        if current is not None:
            found[current].append(line)
        i += 1
    return {k: textwrap.dedent("\n".join(v)).splitlines() for k, v in found.items()}


def entry_names(section_lines: list[str]) -> set[str]:
    """Names listed in a Parameters/Attributes section (``a, b : type`` or ``a``), stars stripped."""
    names = set()
    for line in section_lines:
        if not line.strip() or line[0].isspace():
            continue
        head = line.split(" : ")[0].rstrip(":").strip()
        for name in head.split(","):
            names.add(name.strip().lstrip("*"))
    return names


def _own_body_nodes(func: ast.AST):
    """The nodes of a function's own body, not of functions or lambdas nested in it."""
    stack = list(ast.iter_child_nodes(func))
    while stack:
        node = stack.pop()
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef, ast.Lambda, ast.ClassDef)):
            continue
        yield node
        stack.extend(ast.iter_child_nodes(node))


def _function_node(func) -> ast.FunctionDef | None:
    try:
        source = textwrap.dedent(inspect.getsource(func))
    except (OSError, TypeError):
        return None
    tree = ast.parse(source)
    for node in ast.walk(tree):
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)) and node.name == func.__name__:
            return node
    return None


def returns_value(func) -> tuple[bool, bool]:
    """(returns a value, is a generator), read off the annotation and the function's own body."""
    node = _function_node(func)
    if node is None:
        return True, False
    if isinstance(node.returns, ast.Constant) and node.returns.value is None:
        return False, False
    if isinstance(node.returns, ast.Constant) and node.returns.value == "None":
        return False, False
    body = list(_own_body_nodes(node))
    if any(isinstance(n, (ast.Yield, ast.YieldFrom)) for n in body):
        return True, True
    for n in body:
        if isinstance(n, ast.Return) and n.value is not None and not (
                isinstance(n.value, ast.Constant) and n.value.value is None):
            return True, False
    return False, False


def raises_directly(func) -> bool:
    """Whether the function's own body holds a ``raise X`` statement (a bare re-raise does not count)."""
    node = _function_node(func)
    return node is not None and any(isinstance(n, ast.Raise) and n.exc is not None for n in _own_body_nodes(node))


def check_callable(qualname: str, func, *, skip_first: bool, is_init: bool = False) -> list[str]:
    problems = []
    doc = inspect.getdoc(func) if func.__doc__ else None
    if not doc or not doc.strip().splitlines()[0].strip():
        return [f"{qualname}: no docstring summary line"]
    found = sections(func.__doc__)
    try:
        params = list(inspect.signature(func).parameters.values())
    except (TypeError, ValueError):
        params = []
    if skip_first and params:
        params = params[1:]
    names = [p.name for p in params]
    if names:
        if "Parameters" not in found and "Other Parameters" not in found:
            problems.append(f"{qualname}: no Parameters section (arguments {names})")
        else:
            listed = entry_names(found.get("Parameters", []) + found.get("Other Parameters", []))
            missing = [n for n in names if n not in listed]
            if missing:
                problems.append(f"{qualname}: Parameters does not name {missing}")
    if not is_init:
        gives, generator = returns_value(func)
        wanted = "Yields" if generator else "Returns"
        if gives and wanted not in found:
            problems.append(f"{qualname}: no {wanted} section")
        if raises_directly(func) and "Raises" not in found:
            problems.append(f"{qualname}: raises but has no Raises section")
    return problems


def check_class(qualname: str, cls) -> list[str]:
    doc = cls.__doc__
    if not doc or not inspect.cleandoc(doc).splitlines()[0].strip():
        return [f"{qualname}: no docstring summary line"]
    problems = []
    found = sections(doc)
    for hook in ("__init__", "__post_init__"):
        method = cls.__dict__.get(hook)
        if inspect.isfunction(method) and raises_directly(method) and "Raises" not in found and not (
                method.__doc__ and "Raises" in sections(method.__doc__)):
            problems.append(f"{qualname}: {hook} raises but neither the class nor {hook} has a Raises section")
    if dataclasses.is_dataclass(cls):
        listed = entry_names(found.get("Attributes", []) + found.get("Parameters", []))
        fields = [f.name for f in dataclasses.fields(cls)]
        missing = [f for f in fields if f not in listed]
        if missing:
            problems.append(f"{qualname}: Attributes/Parameters does not name fields {missing}")
    elif "__init__" in cls.__dict__ and inspect.isfunction(cls.__dict__["__init__"]):
        init = cls.__dict__["__init__"]
        args = list(inspect.signature(init).parameters)[1:]
        if args:
            listed = entry_names(found.get("Parameters", []) + found.get("Other Parameters", []))
            if init.__doc__:
                init_sections = sections(init.__doc__)
                listed |= entry_names(init_sections.get("Parameters", []))
            missing = [a for a in args if a not in listed]
            if missing:
                problems.append(f"{qualname}: Parameters (class or __init__) does not name {missing}")
    attributes = entry_names(found.get("Attributes", []))
    for name, member in cls.__dict__.items():
        if name.startswith("_"):
            continue
        if isinstance(member, property):
            # a property documents itself, or is listed in the class's Attributes section
            if (not member.fget.__doc__ or not member.fget.__doc__.strip()) and name not in attributes:
                problems.append(f"{qualname}.{name}: property without docstring (nor listed in Attributes)")
            continue
        if isinstance(member, staticmethod):
            problems += check_callable(f"{qualname}.{name}", member.__func__, skip_first=False)
        elif isinstance(member, classmethod):
            problems += check_callable(f"{qualname}.{name}", member.__func__, skip_first=True)
        elif inspect.isfunction(member):
            problems += check_callable(f"{qualname}.{name}", member, skip_first=True)
    return problems


def module_problems(module) -> list[str]:
    problems = []
    if not module.__doc__ or not module.__doc__.strip():
        problems.append(f"{module.__name__}: no module docstring")
    for name, obj in vars(module).items():
        if name.startswith("_") or getattr(obj, "__module__", None) != module.__name__:
            continue
        if inspect.isclass(obj):
            problems += check_class(name, obj)
        elif inspect.isfunction(obj):
            problems += check_callable(name, obj, skip_first=False)
    return problems


@pytest.mark.parametrize("module_name", covered_modules())
def test_public_api_has_numpydoc(module_name):
    module = importlib.import_module(module_name)
    problems = module_problems(module)
    assert not problems, f"{module_name}: {len(problems)} docstring problem(s):\n  " + "\n  ".join(problems)


def test_the_check_catches_an_undocumented_function():
    """The checker itself: a bare function, a missing argument and a missing Returns are each reported."""

    def bare(x):
        return x

    def partly(x, y):
        """Add.

        Parameters
        ----------
        x : float
            First.
        """
        return x + y

    def proper(x, *, scale=1.0):
        """Scale.

        Parameters
        ----------
        x : float
            Value.
        scale : float, optional
            Factor.

        Returns
        -------
        float
            ``x * scale``.
        """
        return x * scale

    assert check_callable("bare", bare, skip_first=False) == ["bare: no docstring summary line"]
    assert check_callable("partly", partly, skip_first=False) == [
        "partly: Parameters does not name ['y']", "partly: no Returns section"]
    assert check_callable("proper", proper, skip_first=False) == []

    def refuses(x):
        """Check x.

        Parameters
        ----------
        x : float
            Value.
        """
        if x < 0:
            raise ValueError("negative")

    assert check_callable("refuses", refuses, skip_first=False) == ["refuses: raises but has no Raises section"]

    def run_on(x):
        """Summary line run on into a section title without a blank line, which numpydoc reads as summary.
        Parameters
        ----------
        x : float
            Value.
        """

    assert check_callable("run_on", run_on, skip_first=False) == ["run_on: no Parameters section (arguments ['x'])"]

    @dataclasses.dataclass
    class Result:
        """A result.

        Attributes
        ----------
        a : float
            Documented.
        """
        a: float
        b: float

    assert check_class("Result", Result) == ["Result: Attributes/Parameters does not name fields ['b']"]

    @dataclasses.dataclass
    class Checked:
        """A checked value.

        Attributes
        ----------
        a : float
            Positive.
        """
        a: float

        def __post_init__(self):
            if self.a <= 0:
                raise ValueError("a must be positive")

    assert check_class("Checked", Checked) == [
        "Checked: __post_init__ raises but neither the class nor __post_init__ has a Raises section"]
