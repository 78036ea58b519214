"""The readers' edition: the executed notebooks, the reproduction report and the API reference as a static site.

    python -m aselib.pipeline.book              # build/book/ from build/executed/ and figures/ (./ase.sh book)
    python -m aselib.pipeline.book --figures DIR --out SITE

Nothing is executed here: the pages are the notebooks as the runner last executed them (``build/executed/``, with
their figures inline), each marked with the state of that run: *current* (it succeeded and every input its outputs
recorded, aselib.pipeline.freshness, is unchanged since), *stale* (one of them changed), *failed* or *missing*. The
report pages are REPRODUCTION.md's sections (built by
:func:`aselib.pipeline.report.build_report` from the same folder), each row linked to its row in the notebook's
comparison table. The site is built offline: Sphinx with myst-nb (renders the executed notebooks) and
sphinx-book-theme, the API reference by autodoc/autosummary from aselib's docstrings (numpydoc, through napoleon),
and math by MathJax 2 from Debian's ``libjs-mathjax`` copied into the site (no content delivery network).
"""
from __future__ import annotations

import argparse
import copy
import hashlib
import html
import json
import re
import shutil
import sys
import time
import warnings
from dataclasses import dataclass
from datetime import datetime, timezone
from pathlib import Path

import nbformat

from aselib.datafile import REPO_ROOT
from aselib.pipeline.discovery import Notebook, discover
from aselib.pipeline.report import SECTION_TITLES, build_report
from aselib.pipeline.freshness import Digests, stale_reason
from aselib.pipeline.reproduce import run_record_path

EXECUTED_DIR = REPO_ROOT / "build" / "executed"
BOOK_DIR = REPO_ROOT / "build" / "book"
MATHJAX_DIR = Path("/usr/share/javascript/mathjax")
MATHJAX_CONFIG = "TeX-AMS_SVG-full"        # SVG output: no web fonts to load
SITE_FILES = Path(__file__).resolve().parent / "book_site"
COMPARISON_CLASS = "aselib-comparison"
LEDGER_CLASS = "aselib-ledger"             # the other tables of ids: claims, requirements
SPHINX_JOBS = 2                            # parallel reading and writing (the project's machines have 2 cores)
TITLE = "Active control of very flexible aircraft: a reproducible replication"


class BookError(RuntimeError):
    """The site cannot be built (a missing tool or input), with what to do about it."""


@dataclass(frozen=True)
class Source:
    """A source document, cited bibliographically.

    Attributes
    ----------
    key : str
        The ``seed`` word of data/paper entries: ``"talk"`` or ``"thesis"``.
    citation : str
        The bibliographic citation, Markdown.
    covers : str
        Which notebooks (and slides) reproduce it.
    """

    key: str           # the `seed` word of data/paper entries: talk | thesis
    citation: str      # Markdown
    covers: str


SOURCES = (
    Source("talk", "Liu, Hugh H. T., *Active Control for Very Flexible Aircraft: An Aeroservoelastic Modeling and "
                   "Control Study*, invited talk (slides, 100 pages), University of Toronto Institute for Aerospace "
                   "Studies (UTIAS), Flight Systems and Control Laboratory, Toronto, 5 August 2014.",
           "notebooks 01-08 (slides 12-98)"),
    Source("thesis", "Chiego, Peter Anthony, *Vibration Control and Gust Alleviation of Highly Flexible "
                     "Blended-Wing-Body Aircraft*, M.S. thesis, University of Alabama, Tuscaloosa (committee chair "
                     "Weihua Su); the year is not printed in the copy used.",
           "notebook 09"),
)


@dataclass(frozen=True)
class PageState:
    """The state of one notebook's last execution, as its page shows it.

    Attributes
    ----------
    slug : str
        The notebook's slug.
    state : str
        ``"current"``, ``"stale"``, ``"failed"`` or ``"missing"``.
    message : str
        The banner's text: when it ran and, if not current, why.
    executed : pathlib.Path or None
        The executed notebook, None when there is none.
    finished : str
        When the run ended (UTC), from the run record; empty when unknown.
    current : bool
        Whether `state` is ``"current"`` (property).
    """

    slug: str
    state: str          # current | stale | failed | missing
    message: str
    executed: Path | None
    finished: str = ""

    @property
    def current(self) -> bool:
        return self.state == "current"


def notebook_state(notebook: Notebook, executed_dir: Path = EXECUTED_DIR, digests: Digests | None = None) -> PageState:
    """What the executed notebook in `executed_dir` is: current, stale, failed or missing.

    Reads the runner's record of the run (written when the notebook finished, removed when a run starts, so an
    interrupted run has none); a run that succeeded is current when the outputs it made (the output folder's
    inputs.json, aselib.pipeline.freshness) still match every input they recorded.

    Parameters
    ----------
    notebook : aselib.pipeline.discovery.Notebook
        The notebook.
    executed_dir : pathlib.Path, optional
        Folder of the executed notebooks and run records. Default build/executed.
    digests : aselib.pipeline.freshness.Digests, optional
        Digests of the current inputs (shared between notebooks); new ones by default.

    Returns
    -------
    PageState
        The state, with the banner's message.

    Raises
    ------
    BookError
        If the run record is malformed.
    """
    executed = Path(executed_dir) / f"{notebook.slug}.ipynb"
    record_path = run_record_path(Path(executed_dir), notebook.slug)
    if not executed.is_file():
        return PageState(notebook.slug, "missing", "not executed yet: run `./ase.sh regenerate`", None)
    if not record_path.is_file():
        return PageState(notebook.slug, "missing", "no record of a finished run (interrupted, or made by an older "
                                                   "runner): run `./ase.sh regenerate`", executed)
    try:
        record = json.loads(record_path.read_text(encoding="utf-8"))
        status, output_dir, finished = record["status"], Path(record["output_dir"]), record["finished"]
    except (json.JSONDecodeError, KeyError, TypeError) as exc:
        raise BookError(f"{record_path}: malformed run record ({exc})") from None
    when = f"executed {finished}"
    if status != "ran":
        return PageState(notebook.slug, "failed", f"the last run failed ({when}): {record.get('message', '')}",
                         executed, finished)
    reason = stale_reason(output_dir / notebook.slug, notebook.path, {}, digests or Digests())
    if reason is not None:
        return PageState(notebook.slug, "stale", f"{when}; since then: {reason}, so these outputs are older than "
                                                 "their inputs", executed, finished)
    return PageState(notebook.slug, "current", f"{when}; every input it read is unchanged since", executed, finished)


# -- Markdown tables (the format of outputs.Table.to_markdown and report.build_report) ----------------------------
_CELL_SPLIT = re.compile(r"(?<!\\)\|")


def parse_markdown_table(lines: list[str]) -> tuple[list[str], list[list[str]]]:
    """(columns, rows) of a pipe table as the project writes them (escaped pipes kept as text).

    Parameters
    ----------
    lines : list of str
        The table's lines, heading first (the separator line is skipped).

    Returns
    -------
    columns : list of str
        The headings.
    rows : list of list of str
        The cells of each row.

    Raises
    ------
    BookError
        For an empty table.
    """
    rows = []
    for line in lines:
        cells = [c.strip().replace("\\|", "|") for c in _CELL_SPLIT.split(line.strip())[1:-1]]
        if cells and all(set(c) <= set("-: ") for c in cells):
            continue
        rows.append(cells)
    if not rows:
        raise BookError("empty Markdown table")
    return rows[0], rows[1:]


def inline_html(text: str) -> str:
    """The inline Markdown the tables use (`code`, **bold**) as HTML; everything else escaped.

    Parameters
    ----------
    text : str
        A table cell.

    Returns
    -------
    str
        HTML.
    """
    escaped = html.escape(text)
    escaped = re.sub(r"`([^`]+)`", r"<code>\1</code>", escaped)
    return re.sub(r"\*\*([^*]+)\*\*", r"<strong>\1</strong>", escaped)


def anchor(result_id: str) -> str:
    """The HTML id of a result's row in a notebook's comparison table.

    Parameters
    ----------
    result_id : str
        The result's dotted id.

    Returns
    -------
    str
        ``result-<id>`` with characters outside ``[A-Za-z0-9_.-]`` replaced by ``-``.
    """
    return "result-" + re.sub(r"[^A-Za-z0-9_.-]", "-", result_id)


READING_ORDER = ["kind", "id", "status", "source", "ours", "rel. error", "tolerance", "unit", "where", "note"]


def _slug(text: str) -> str:
    return re.sub(r"[^a-z0-9]+", "-", text.lower()).strip("-")


def html_table(columns, rows, *, css_class: str, caption: str = "", row_ids=None, link=None) -> str:
    """An HTML table on one line per row (raw HTML blocks in MyST must hold no blank line).

    Parameters
    ----------
    columns : list of str
        Headings; shown in the site's reading order (id and status first, long text last).
    rows : list of list of str
        Cells (inline Markdown).
    css_class : str
        Class of the ``<table>``.
    caption : str, optional
        Caption (inline Markdown).
    row_ids : list of str, optional
        HTML id of each row (the report links to them).
    link : callable, optional
        ``link(id) -> URL or None``: the ``id`` column's cells become links.

    Returns
    -------
    str
        The HTML.
    """
    parts = [f'<table class="{css_class}">']
    if caption:
        parts.append(f"<caption>{inline_html(caption)}</caption>")
    # The status beside the numbers, the long text (where, note) last: a reader sees each verdict at once.
    order = sorted(range(len(columns)), key=lambda i: READING_ORDER.index(columns[i])
                   if columns[i] in READING_ORDER else len(READING_ORDER) + i)
    parts.append("<thead><tr>" + "".join(f'<th class="col-{_slug(columns[i])}">{inline_html(columns[i])}</th>'
                                         for i in order) + "</tr></thead><tbody>")
    for index, row in enumerate(rows):
        row_id = row_ids[index] if row_ids else None
        cells = []
        for i in order:
            column, cell = columns[i], row[i]
            content = inline_html(cell)
            if link is not None and column == "id":
                target = link(cell)
                content = f'<a href="{html.escape(target)}">{content}</a>' if target else content
            extra = f" status-{_slug(cell.strip('*'))}" if column == "status" else ""
            cells.append(f'<td class="col-{_slug(column)}{extra}">{content}</td>')
        attribute = f' id="{html.escape(row_id)}"' if row_id else ""
        parts.append(f"<tr{attribute}>" + "".join(cells) + "</tr>")
    parts.append("</tbody></table>")
    return "\n".join(parts)


def _comparison_caption(slug: str) -> str:
    return f"**{slug}: source vs reproduced**"


def page_anchors(nb: nbformat.NotebookNode) -> set[str]:
    """The result anchors a prepared notebook page holds.

    Parameters
    ----------
    nb : nbformat.NotebookNode
        The page as :func:`prepare_notebook` made it.

    Returns
    -------
    set of str
        The ids of the result rows in its HTML outputs.
    """
    found = set()
    for cell in nb.cells:
        for output in cell.get("outputs", []):
            found.update(re.findall(r'<tr id="(result-[^"]+)"', output.get("data", {}).get("text/html", "")))
    return found


def prepare_notebook(state: PageState) -> nbformat.NotebookNode:
    """The executed notebook as its page shows it: a banner with the state of the run, and the comparison table
    with an anchor per result (so that the report links to its row).

    Parameters
    ----------
    state : PageState
        The notebook's state (with its executed notebook).

    Returns
    -------
    nbformat.NotebookNode
        A modified copy of the executed notebook.
    """
    nb = nbformat.read(state.executed, as_version=4)
    nb = copy.deepcopy(nb)
    kind = {"current": "note", "stale": "warning", "failed": "error", "missing": "warning"}
    label = {"current": "Current", "stale": "Stale: outputs older than their inputs", "failed": "Last run failed",
             "missing": "State unknown"}[state.state]
    banner = (f":::{{admonition}} {label}\n:class: {kind[state.state]}\n\n{state.message}. These are the outputs "
              "of `./ase.sh regenerate` (the runner, `python -m aselib.pipeline.reproduce`), rendered here without "
              "re-execution.\n:::")
    nb.cells.insert(0, nbformat.v4.new_markdown_cell(banner, metadata={"tags": ["book-state"]}))
    # The ledger's tables (comparison, claims, requirements), captioned "**NN_slug: ...**": one anchor per id.
    comparison = _comparison_caption(state.slug)
    for cell in nb.cells:
        for output in cell.get("outputs", []):
            markdown = output.get("data", {}).get("text/markdown")
            if isinstance(markdown, list):
                markdown = "".join(markdown)
            if not (markdown and markdown.startswith(f"**{state.slug}: ")):
                continue
            caption = markdown.splitlines()[0]
            lines = [line for line in markdown.splitlines() if line.startswith("|")]
            columns, rows = parse_markdown_table(lines)
            if "id" not in columns:
                continue
            ids = [anchor(row[columns.index("id")]) for row in rows]
            css = COMPARISON_CLASS if caption == comparison else LEDGER_CLASS
            output["data"]["text/html"] = html_table(columns, rows, css_class=css, caption=caption.strip("*"),
                                                     row_ids=ids)
    return nb


# -- the pages ----------------------------------------------------------------------------------------------------
def _split_report(text: str) -> tuple[str, dict[str, str]]:
    """REPRODUCTION.md as (its head up to the sections, {section title: body})."""
    chunks = re.split(r"^## ", text, flags=re.MULTILINE)
    head = chunks[0]
    sections = {}
    for chunk in chunks[1:]:
        title, _, body = chunk.partition("\n")
        sections[title.strip()] = body
    return head, sections


def _status_cell(text: str) -> str:
    return text.strip("*")


def write_report_pages(report_text: str, src: Path, states: dict[str, PageState],
                       anchors: dict[str, set[str]]) -> dict[str, dict[str, int]]:
    """report/index.md (the counts) and report/NN_slug.md per section, each id linked to its row on the notebook's
    page (to the page itself when that run's page lacks the row); returns the status counts per notebook.

    Parameters
    ----------
    report_text : str
        The report's Markdown (:func:`aselib.pipeline.report.build_report`).
    src : pathlib.Path
        The site's source folder (``report/`` is created in it).
    states : dict of str to PageState
        Each notebook's state, by slug.
    anchors : dict of str to set of str
        The result anchors each notebook page holds.

    Returns
    -------
    dict of str to dict of str to int
        Notebook slug -> {status: number of rows}.
    """
    head, sections = _split_report(report_text)
    counts_text = sections.pop("Summary", "")
    by_title = {title: slug for slug, title in SECTION_TITLES.items()}
    folder = src / "report"
    folder.mkdir(parents=True)
    per_notebook: dict[str, dict[str, int]] = {}
    pages = []
    for title, body in sections.items():
        slug = by_title.get(title)
        if slug is None:             # e.g. "Our own numbers (not printed in the sources)"
            name = re.sub(r"[^a-z0-9]+", "_", title.lower()).strip("_")
            (folder / f"{name}.md").write_text(f"# {title}\n\n{body}", encoding="utf-8")
            pages.append(name)
            continue
        page = [f"# {title}", ""]
        state = states.get(slug)
        notebook_link = f"../notebooks/{slug}.html"
        linked = state is not None and state.executed is not None
        if linked:
            page += [f"The notebook: [{slug}](../notebooks/{slug}.ipynb) ({state.state}: {state.message}). Each id "
                     "links to its row in the notebook's comparison table, beside the figures and tables that show "
                     "it.", ""]

        def link(result_id, _slug=slug):
            if not linked:
                return ""
            target = anchor(result_id)
            return f"{notebook_link}#{target}" if target in anchors.get(_slug, set()) else notebook_link

        counted: dict[str, int] = {}
        blocks: list[tuple[bool, list[str]]] = []      # (is a table, lines), in the order of the report
        for line in body.splitlines():
            is_table = line.startswith("|")
            if not blocks or blocks[-1][0] != is_table:
                blocks.append((is_table, []))
            blocks[-1][1].append(line)
        for is_table, lines in blocks:
            if not is_table:
                page += ["\n".join(lines).strip(), ""]
                continue
            columns, rows = parse_markdown_table(lines)
            if "status" in columns:
                for row in rows:
                    status = _status_cell(row[columns.index("status")])
                    counted[status] = counted.get(status, 0) + 1
            page += [html_table(columns, rows, css_class="aselib-report",
                                link=link if "id" in columns else None), ""]
        if counted:
            per_notebook[slug] = counted
        (folder / f"{slug}.md").write_text("\n".join(page), encoding="utf-8")
        pages.append(slug)
    intro = head.split("\n", 1)[1].strip() if "\n" in head else ""
    intro = intro.replace("Generated by", "The same tables as REPRODUCTION.md, generated by")
    index = ["# Reproduction report", "", intro, "", "## Summary", "", counts_text.strip(), "",
             "## Sections", "", "```{toctree}", ":maxdepth: 1", "", *pages, "```", ""]
    (folder / "index.md").write_text("\n".join(index), encoding="utf-8")
    return per_notebook


def write_front_page(src: Path, report_text: str, states: dict[str, PageState], notebooks: list[Notebook],
                     per_notebook: dict[str, dict[str, int]]) -> None:
    """Write the site's front page ``index.md``: what is reproduced, per section its status counts and page state,
    the sources and how to run.

    Parameters
    ----------
    src : pathlib.Path
        The site's source folder.
    report_text : str
        The report's Markdown.
    states : dict of str to PageState
        Each notebook's state, by slug.
    notebooks : list of aselib.pipeline.discovery.Notebook
        The notebooks, in order.
    per_notebook : dict of str to dict of str to int
        The status counts of :func:`write_report_pages`.
    """
    _, sections = _split_report(report_text)
    rows = []
    for nb in notebooks:
        state = states[nb.slug]
        counted = per_notebook.get(nb.slug, {})
        summary = ", ".join(f"{n} {s}" for s, n in sorted(counted.items())) or "no source numbers"
        title = SECTION_TITLES.get(nb.slug, nb.slug)
        page = f"[{title}](notebooks/{nb.slug}.ipynb)" if state.executed else title
        rows.append(f"| {page} | {summary} | **{state.state}** |")
    citations = "\n".join(f"* {s.citation} ({s.covers})" for s in SOURCES)
    text = f"""# {TITLE}

This is the readers' edition of a replication of two source documents in aeroservoelasticity:

{citations}

Each section of the sources is one notebook, executed by the project's runner and shown here with its narrative,
code, outputs and figures; each ends with its comparison table, where every number the source prints sits beside
ours with its relative error, tolerance and status. Nothing on these pages is fitted silently: a number matched by
a named calibration is called *calibrated*, a mismatch *differs* with its reason.

## Status counts

{sections.get("Summary", "").strip()}

The status words are those of the project's README ("Status words"); every row is in
[the reproduction report](report/index.md).

## The notebooks

A page is *current* when its notebook's last run succeeded and every input its outputs recorded (the notebook, the
aselib modules and data files it read, environment.lock) is unchanged since; otherwise its page says why it is not.

| notebook | source numbers | page |
| --- | --- | --- |
{chr(10).join(rows)}

## How to run it

```bash
./ase.sh regenerate     # set up .venv from environment.lock, run the notebooks: figures/, REPRODUCTION.md
./ase.sh test           # unit tests, the full regeneration compared with the committed figures/, this site in a browser
./ase.sh book           # this site, into build/book/ (offline; from the last run's executed notebooks)
```

Python 3.11 on Linux x86-64; the set-up step installs Debian's `chromium` and `libjs-mathjax` when run as root.

```{{toctree}}
:hidden:
:caption: Notebooks

{chr(10).join(f"notebooks/{nb.slug}" for nb in notebooks if states[nb.slug].executed)}
```

```{{toctree}}
:hidden:
:caption: Reference

report/index
sources
api/index
```
"""
    (src / "index.md").write_text(text, encoding="utf-8")


def write_sources_page(src: Path) -> None:
    """Write ``sources.md``: each source document's citation and the notebooks that reproduce it.

    Parameters
    ----------
    src : pathlib.Path
        The site's source folder.
    """
    lines = ["# Sources", "", "The two documents whose numbers the notebooks reproduce. In the report, the *where* "
             "column names the source by its short name (`talk`, `thesis`) and the slide, page, table or figure.", ""]
    for source in SOURCES:
        lines += [f"## {source.key}", "", source.citation, "", f"Reproduced in {source.covers}.", ""]
    (src / "sources.md").write_text("\n".join(lines), encoding="utf-8")


def write_api_page(src: Path) -> None:
    # reStructuredText: autosummary generates its stub pages only from directives it finds in .rst sources.
    """Write ``api/index.rst``, the API reference generated by autosummary from aselib's docstrings.

    Parameters
    ----------
    src : pathlib.Path
        The site's source folder.
    """
    text = """API reference
=============

Generated from the docstrings of ``aselib`` (numpydoc), module by module.

.. autosummary::
   :toctree: generated
   :recursive:

   aselib
"""
    (src / "api").mkdir()
    (src / "api" / "index.rst").write_text(text, encoding="utf-8")


def sphinx_config() -> dict:
    """Sphinx settings of the site (written to conf.py).

    Returns
    -------
    dict
        Setting name -> value (``repr`` of each is written to conf.py).
    """
    return {
        "project": TITLE,
        "author": "the project's contributors",
        "extensions": ["myst_nb", "sphinx.ext.autodoc", "sphinx.ext.autosummary", "sphinx.ext.napoleon",
                       "sphinx.ext.mathjax"],
        "templates_path": [str(SITE_FILES / "_templates")],
        "html_static_path": [str(SITE_FILES / "_static")],
        "html_css_files": ["book.css"],
        "html_favicon": str(SITE_FILES / "favicon.svg"),
        "html_theme": "sphinx_book_theme",
        "html_title": "Active control of very flexible aircraft",
        "html_theme_options": {"home_page_in_toc": True, "show_toc_level": 2, "use_download_button": True,
                               "use_fullscreen_button": False},
        # pydata-sphinx-theme logs a console error on a first visit without a default mode.
        "html_context": {"default_mode": "light"},
        "html_last_updated_fmt": None,
        "html_copy_source": True,
        "exclude_patterns": ["_build"],
        "nb_execution_mode": "off",
        "nb_merge_streams": True,
        "myst_enable_extensions": ["dollarmath", "colon_fence"],
        "myst_heading_anchors": 3,
        "autosummary_generate": True,
        "autodoc_default_options": {"members": True, "show-inheritance": True},
        "autodoc_member_order": "bysource",
        "napoleon_google_docstring": False,
        "napoleon_numpy_docstring": True,
        # a parameter's type stays text: as Sphinx fields every word of "ndarray, shape (n, m)" became a cross-reference,
        # and a word that names several attributes (n, m, B) linked to an arbitrary one of them
        "napoleon_use_param": False,
        "napoleon_use_rtype": False,
        # Attributes as a list like Parameters: as attribute directives their types were cross-referenced the same way
        "napoleon_custom_sections": [("Attributes", "params_style")],
        "mathjax_path": f"mathjax/MathJax.js?config={MATHJAX_CONFIG}",
        # myst-nb marks notebook text tex2jax_ignore and opts math back in by class (MathJax 2 spelling here).
        "mathjax2_config": {"tex2jax": {"inlineMath": [["\\(", "\\)"]], "displayMath": [["\\[", "\\]"]],
                                        "processClass": "tex2jax_process|mathjax_process|math|output_area",
                                        "processEscapes": True, "processRefs": False,
                                        "processEnvironments": False},
                            "showMathMenu": False, "messageStyle": "none"},
        "suppress_warnings": ["myst.header", "mystnb.unknown_mime_type"],
    }


_ABS_BAR = re.compile(r"(?<!\\)\|")
# a power (x**2) or keyword unpacking (f(a, **kwargs)); **bold** at a word start stays bold
# a block placeholder ([[Y, N], [N', *]]): a star before closing punctuation never starts emphasis
_PLACEHOLDER_STAR = re.compile(r"(?<=[\s(\[,])\*(?=[\])},;])")
# a trailing underscore (06_...) is a reStructuredText reference
_REFERENCE_UNDERSCORE = re.compile(r"(?<=\w)_(?=[\s.,;:)\]]|$)")
_LITERAL = re.compile(r"(``.*?``)")
_DOUBLE_STAR = re.compile(r"(?:(?<=[\w)\]])|(?<=\()|(?<=, ))\*\*(?=[\w(-])")


def plain_text_docstring(app, what, name, obj, options, lines: list[str]) -> None:
    """aselib's docstrings are numpydoc in plain text: |x| is an absolute value, x**2 a power and f(**kw) an
    unpacking, not reStructuredText substitutions and bold (which autodoc would turn into broken links). Escaped in
    place; aselib's docstrings hold no reStructuredText tables.

    Parameters
    ----------
    app : sphinx.application.Sphinx
        The application (unused; the event's signature).
    what : str
        Kind of object documented (unused).
    name : str
        Its full name (unused).
    obj : object
        The object (unused).
    options : dict
        The directive's options (unused).
    lines : list of str
        The docstring's lines, modified in place.
    """
    for index, line in enumerate(lines):
        parts = _LITERAL.split(line)              # ``inline literals`` are left as they are
        for k in range(0, len(parts), 2):
            text = _DOUBLE_STAR.sub(r"\\*\\*", _ABS_BAR.sub(r"\\|", parts[k]))
            parts[k] = _REFERENCE_UNDERSCORE.sub(r"\\_", _PLACEHOLDER_STAR.sub(r"\\*", text))
        lines[index] = "".join(parts)


def sphinx_setup(app) -> None:
    """The site's Sphinx extension hooks (conf.py imports this as its `setup`).

    Parameters
    ----------
    app : sphinx.application.Sphinx
        The application.
    """
    # before napoleon (priority 500) turns the numpydoc sections into reStructuredText of its own
    app.connect("autodoc-process-docstring", plain_text_docstring, priority=400)


def copy_mathjax(target: Path, mathjax_dir: Path = MATHJAX_DIR) -> None:
    """The parts of Debian's MathJax 2 that its SVG configuration loads.

    Parameters
    ----------
    target : pathlib.Path
        Folder to create in the built site (``_static/mathjax``).
    mathjax_dir : pathlib.Path, optional
        The installed MathJax 2 (Debian's libjs-mathjax by default).

    Raises
    ------
    BookError
        If MathJax is not installed there.
    """
    if not (mathjax_dir / "MathJax.js").is_file():
        raise BookError(f"MathJax is missing ({mathjax_dir}): install Debian's libjs-mathjax (`./ase.sh setup` does "
                        "it when run as root: apt-get install -y libjs-mathjax)")
    target.mkdir(parents=True)
    shutil.copy2(mathjax_dir / "MathJax.js", target / "MathJax.js")
    (target / "config").mkdir()
    shutil.copy2(mathjax_dir / "config" / f"{MATHJAX_CONFIG}.js", target / "config")
    shutil.copytree(mathjax_dir / "extensions", target / "extensions")
    for part in ("jax/input", "jax/element", "jax/output/SVG"):
        shutil.copytree(mathjax_dir / part, target / part)


@dataclass
class Book:
    """What was built.

    Attributes
    ----------
    site : pathlib.Path
        The built site's folder (open its ``index.html``).
    states : dict of str to PageState
        Each notebook page's state, by slug.
    seconds : float
        Build time, s.
    warnings : int
        Number of Sphinx warnings and errors logged.
    warnings_file : pathlib.Path
        The Sphinx warnings log.
    """

    site: Path
    states: dict[str, PageState]
    seconds: float
    warnings: int
    warnings_file: Path


def build_book(figures_dir: Path = REPO_ROOT / "figures", executed_dir: Path = EXECUTED_DIR,
               out: Path = BOOK_DIR, *, notebooks_dir: Path = REPO_ROOT / "notebooks",
               paper_dir: Path = REPO_ROOT / "data" / "paper") -> Book:
    """Build the site into `out` (replaced) from the executed notebooks and the results in `figures_dir`.

    Parameters
    ----------
    figures_dir : pathlib.Path, optional
        The outputs whose results the report shows. Default figures/.
    executed_dir : pathlib.Path, optional
        The executed notebooks and run records. Default build/executed.
    out : pathlib.Path, optional
        The site folder. Default build/book.
    notebooks_dir : pathlib.Path, optional
        The notebooks folder.
    paper_dir : pathlib.Path, optional
        The ledger folder, data/paper.

    Returns
    -------
    Book
        What was built.

    Raises
    ------
    BookError
        If sphinx-build fails (and from the steps: a malformed run record, MathJax missing).
    """
    from sphinx.cmd.build import build_main

    start = time.perf_counter()
    out = Path(out)
    notebooks = discover(notebooks_dir)
    digests = Digests()
    states = {nb.slug: notebook_state(nb, executed_dir, digests) for nb in notebooks}
    report_text = build_report(figures_dir, paper_dir)
    work = out.parent / f".{out.name}-work"
    if work.exists():
        shutil.rmtree(work)
    src = work / "src"
    (src / "notebooks").mkdir(parents=True)
    anchors: dict[str, set[str]] = {}
    for state in states.values():
        if state.executed is not None:
            page = prepare_notebook(state)
            anchors[state.slug] = page_anchors(page)
            nbformat.write(page, src / "notebooks" / f"{state.slug}.ipynb")
    per_notebook = write_report_pages(report_text, src, states, anchors)
    write_front_page(src, report_text, states, notebooks, per_notebook)
    write_sources_page(src)
    write_api_page(src)
    config = "".join(f"{key} = {value!r}\n" for key, value in sphinx_config().items())
    (src / "conf.py").write_text("# Generated by aselib.pipeline.book\n" + config
                                 + "from aselib.pipeline.book import sphinx_setup as setup\n", encoding="utf-8")
    built = work / "html"
    warnings_file = out.parent / f"{out.name}-warnings.log"
    with warnings.catch_warnings():
        # The theme's and myst's use of Sphinx APIs due for removal: their maintainers' business, not the reader's.
        warnings.simplefilter("ignore", DeprecationWarning)
        warnings.simplefilter("ignore", PendingDeprecationWarning)
        code = build_main(["-b", "html", "-q", "-E", "-j", str(SPHINX_JOBS), "-d", str(work / "doctrees"),
                           "-w", str(warnings_file), str(src), str(built)])
    if code != 0:
        raise BookError(f"sphinx-build failed (exit {code}); see {warnings_file}")
    copy_mathjax(built / "_static" / "mathjax")
    if out.exists():
        shutil.rmtree(out)
    built.rename(out)
    shutil.rmtree(work)
    problems = sum(1 for line in warnings_file.read_text(encoding="utf-8").splitlines()
                   if "WARNING" in line or "ERROR" in line)
    return Book(out, states, time.perf_counter() - start, problems, warnings_file)


def main(argv: list[str] | None = None) -> int:
    """Command line: build the site (``python -m aselib.pipeline.book --help``).

    Parameters
    ----------
    argv : list of str, optional
        The arguments; default ``sys.argv[1:]``.

    Returns
    -------
    int
        Exit status: 0 when built, 1 on a :class:`BookError` (printed).
    """
    parser = argparse.ArgumentParser(prog="python -m aselib.pipeline.book", description=__doc__.split("\n\n")[0])
    parser.add_argument("--figures", type=Path, default=REPO_ROOT / "figures",
                        help="the outputs whose results the report shows (default figures/)")
    parser.add_argument("--executed", type=Path, default=EXECUTED_DIR, help=argparse.SUPPRESS)
    parser.add_argument("--out", type=Path, default=BOOK_DIR, help="the site folder (default build/book/)")
    args = parser.parse_args(argv)
    try:
        book = build_book(args.figures, args.executed, args.out)
    except BookError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 1
    for state in book.states.values():
        print(f"{state.slug:<28} {state.state:<8} {state.message}")
    print(f"site: {book.site}/index.html ({book.seconds:.1f} s; {book.warnings} Sphinx warnings in "
          f"{book.warnings_file})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
