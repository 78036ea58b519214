"""The readers' edition, checked in a real browser (headless Debian Chromium driven by playwright-python).

The site is built from the regeneration the comparison tests already run (the `regenerated` fixture: nothing is
executed twice), then every page is opened: it must load without console errors or failed requests, every image
must load (natural width > 0), every internal link must resolve (file and anchor), each notebook page must show
each figure its notebook saved (the very PNG bytes) and its comparison table, and the report's counts must equal
REPRODUCTION.md's. Screenshots of the front page and of one notebook page are kept in build/book-screenshots/.
"""
from __future__ import annotations

import functools
import hashlib
import http.server
import json
import os
import re
import threading
import urllib.error
import urllib.request
from pathlib import Path
from urllib.parse import unquote, urldefrag, urlparse

import pytest

from playwright.sync_api import sync_playwright

from aselib.pipeline.book import COMPARISON_CLASS
from aselib.pipeline.discovery import discover

from conftest import REPO_ROOT

pytestmark = pytest.mark.regeneration
NOTEBOOKS = [nb.slug for nb in discover(REPO_ROOT / "notebooks")]
SCREENSHOTS = REPO_ROOT / "build" / "book-screenshots"
SCREENSHOT_NOTEBOOK = "06_b747_tail_loss"
# Debian's chromium (./ase.sh setup installs it as root); playwright drives it, no browser is downloaded. The flags
# keep it off the network (no updates, sync, QUIC) and make it run headless as root in a container.
CHROMIUM = Path(os.environ.get("ASELIB_CHROMIUM", "/usr/bin/chromium"))
BROWSER_FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                 "--disable-background-networking", "--disable-component-update", "--disable-sync"]
MATHJAX_DONE = "() => !window.MathJax || (MathJax.isReady && MathJax.Hub.queue.pending === 0)"


class _Quiet(http.server.SimpleHTTPRequestHandler):
    def log_message(self, *args):
        pass


@pytest.fixture(scope="session")
def book(book_built, regenerated):
    # built by aselib.pipeline.book.build_book in a subprocess right after the regeneration (tests/conftest.py)
    out, _ = regenerated
    print(f"book built in {book_built.seconds:.1f} s, {book_built.warnings} Sphinx warnings")
    return book_built, out


@pytest.fixture(scope="session")
def served(book):
    built, _ = book
    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), functools.partial(_Quiet, directory=built.site))
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    yield f"http://127.0.0.1:{server.server_port}/"
    server.shutdown()


@pytest.fixture(scope="session")
def browser(tmp_path_factory):
    assert CHROMIUM.is_file(), f"no Chromium at {CHROMIUM}: ./ase.sh setup installs Debian's chromium when run as root"
    with sync_playwright() as playwright:
        context = playwright.chromium.launch_persistent_context(
            str(tmp_path_factory.mktemp("chromium-profile")), executable_path=str(CHROMIUM), headless=True,
            args=BROWSER_FLAGS, viewport={"width": 1280, "height": 900})
        yield context
        context.close()


def _served(url: str) -> bool:
    """Whether the test server answers `url` with 200 (fetched outside the browser)."""
    try:
        with urllib.request.urlopen(url, timeout=30) as response:
            return response.status == 200
    except (urllib.error.URLError, OSError):
        return False


@pytest.fixture(scope="session")
def visited(book, served, browser):
    """Every page of the site, opened in the browser: its problems, images, links, anchors and tables."""
    built, _ = book
    pages = sorted(p.relative_to(built.site).as_posix() for p in built.site.rglob("*.html")
                   if not p.relative_to(built.site).parts[0].startswith("_"))
    assert "index.html" in pages and len(pages) > len(NOTEBOOKS)
    page = browser.new_page()
    problems: list[str] = []
    page.on("console", lambda message: message.type == "error" and problems.append(f"console: {message.text}"))
    page.on("pageerror", lambda error: problems.append(f"page error: {error}"))
    # A request the browser gives up on (e.g. the favicon, fetched after load, aborted when the loop navigates on;
    # seen once in CI) is a problem of the site only if the file is not served: each is fetched again over HTTP
    # below (a missing file answers 404, which the response handler reports as well).
    failed: list[tuple[str, str | None]] = []
    page.on("requestfailed", lambda request: failed.append((request.url, request.failure)))
    page.on("response", lambda response: response.status >= 400
            and problems.append(f"HTTP {response.status}: {response.url}"))
    seen = {}
    for name in pages:
        problems.clear()
        page.goto(served + name, wait_until="load")
        # Math is typeset after load (MathJax 2, on pages that have math).
        page.wait_for_function(MATHJAX_DONE, timeout=30000)
        for url, failure in failed:
            if not _served(url):
                problems.append(f"request failed ({failure}) and the file is not served: {url}")
        failed.clear()
        info = page.evaluate("""() => ({
            images: [...document.images].map(i => [i.getAttribute('src'), i.complete, i.naturalWidth]),
            links: [...document.querySelectorAll('a[href]')].map(a => a.href),
            ids: [...document.querySelectorAll('[id]')].map(e => e.id)
                 .concat([...document.querySelectorAll('a[name]')].map(a => a.name)),
            comparison: [...document.querySelectorAll('table.%s tbody tr')].map(r => r.id),
            text: document.body.innerText,
            math: document.querySelectorAll('.MathJax_SVG').length,
        })""" % COMPARISON_CLASS)
        info["problems"] = list(problems)
        seen[name] = info
    page.close()
    return built, served, seen


def test_every_page_loads_without_console_errors(visited):
    _, _, seen = visited
    bad = {name: info["problems"] for name, info in seen.items() if info["problems"]}
    assert not bad, json.dumps(bad, indent=1)[:4000]


def test_every_image_loads(visited):
    _, _, seen = visited
    broken = [(name, src) for name, info in seen.items() for src, complete, width in info["images"]
              if not (complete and width > 0)]
    assert not broken, broken[:20]


def test_every_internal_link_resolves(visited):
    built, served, seen = visited
    checked, broken = 0, []
    for name, info in seen.items():
        for href in info["links"]:
            if not href.startswith(served):
                continue
            url, fragment = urldefrag(href)
            path = unquote(urlparse(url).path).lstrip("/") or "index.html"
            if path.endswith("/"):
                path += "index.html"
            target = built.site / path
            checked += 1
            if not target.is_file():
                broken.append(f"{name}: {href} (no file)")
            elif fragment and path.endswith(".html"):
                ids = seen[path]["ids"] if path in seen else None
                if ids is not None and unquote(fragment) not in ids:
                    broken.append(f"{name}: {href} (no anchor)")
    assert checked > 100
    assert not broken, broken[:20]


@pytest.mark.parametrize("notebook", NOTEBOOKS)
def test_notebook_page_shows_its_figures_and_comparison_table(visited, book, notebook):
    built, _, seen = visited
    _, out = book
    name = f"notebooks/{notebook}.html"
    assert name in seen, f"no page for {notebook}"
    info = seen[name]
    assert built.states[notebook].state == "current", built.states[notebook].message
    assert "Current" in info["text"]
    shown = set()
    for src, _, width in info["images"]:
        path = built.site / "notebooks" / src
        if path.is_file() and width > 0:
            shown.add(hashlib.sha256(path.read_bytes()).hexdigest())
    saved = {png.name: hashlib.sha256(png.read_bytes()).hexdigest() for png in (out / notebook).glob("*.png")}
    missing = sorted(png for png, digest in saved.items() if digest not in shown)
    assert saved and not missing, f"{notebook}: figures not shown inline: {missing}"
    rows = (out / notebook / "comparison.csv").read_text(encoding="utf-8").count("\n") - 1
    assert len(info["comparison"]) == rows > 0 or (rows == 0 and "source vs reproduced" in info["text"])


def _counts(text: str) -> list[list[str]]:
    """The rows of the count tables in REPRODUCTION.md's summary (per section and 'all')."""
    summary = text.split("\n## Summary", 1)[1].split("\n## ", 1)[0]
    return [[c.strip() for c in line.strip().strip("|").split("|")] for line in summary.splitlines()
            if re.match(r"\| (\d\d|all) \|", line)]


def test_report_counts_equal_reproduction_md(visited):
    _, _, seen = visited
    committed = _counts((REPO_ROOT / "REPRODUCTION.md").read_text(encoding="utf-8"))
    assert sum(row[0] == "all" for row in committed) >= 3, "REPRODUCTION.md's summary has no count tables"
    for page in ("report/index.html", "index.html"):
        text = seen[page]["text"]
        for row in committed:
            assert re.search(r"\s+".join(re.escape(cell) for cell in row), text), f"{page} lacks the counts {row}"


def test_report_rows_link_to_comparison_rows(visited):
    _, served, seen = visited
    for notebook in NOTEBOOKS:
        page = seen.get(f"report/{notebook}.html")
        assert page is not None, f"no report page for {notebook}"
        if "The source prints no number in this section" in page["text"]:
            continue
        targets = [href for href in page["links"] if f"notebooks/{notebook}.html#result-" in href]
        anchors = set(seen[f"notebooks/{notebook}.html"]["ids"])
        assert targets, f"report/{notebook}: no row links"
        assert {urldefrag(h)[1] for h in targets} <= anchors


def test_screenshots(visited, browser):
    """The front page and one notebook page (its top, and its first figure), kept for a person to look at."""
    _, served, _ = visited
    SCREENSHOTS.mkdir(parents=True, exist_ok=True)
    page = browser.new_page()
    shots = [("index.html", None, "front.png"),
             (f"notebooks/{SCREENSHOT_NOTEBOOK}.html", None, "notebook.png"),
             (f"notebooks/{SCREENSHOT_NOTEBOOK}.html", "article img", "notebook-figure.png"),
             (f"notebooks/{SCREENSHOT_NOTEBOOK}.html", f"table.{COMPARISON_CLASS}", "notebook-comparison.png")]
    for name, locator, target in shots:
        page.goto(served + name, wait_until="load")
        page.wait_for_function(MATHJAX_DONE, timeout=30000)
        if locator:
            page.locator(locator).first.scroll_into_view_if_needed()
        page.screenshot(path=str(SCREENSHOTS / target))
        assert (SCREENSHOTS / target).stat().st_size > 10_000
    page.close()


def test_the_build_log_has_no_ambiguous_links_or_broken_markup(book):
    # A type written in a docstring ("numpy.ndarray, shape (n,)") must stay text: as a cross-reference each word that
    # names several attributes (n, m, B) linked to an arbitrary one of them, and Sphinx said so; markup errors
    # (an indented equation without its blank line) render as a stray block quote.
    built, _ = book
    log = built.warnings_file.read_text().splitlines()
    bad = [line for line in log if "more than one target found" in line or "ERROR" in line
           or "unexpected unindent" in line]
    assert not bad, f"{len(bad)} lines of {built.warnings_file}, e.g. {bad[:3]}"
