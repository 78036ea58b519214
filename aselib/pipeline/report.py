"""REPRODUCTION.md: every result, claim and requirement of the sources beside ours, with its status.

Built from `data/paper/*.yaml` (what the sources say) and `figures/NN_slug/results.json` (ours). An entry that no
notebook has recorded yet is `pending`, so the report shows the whole distance from the start. Every recorded row
is checked against the status rules (:func:`aselib.pipeline.provenance.rule_violations`) before anything is
written: a committed row that breaks one is an error naming it.

    python -m aselib.pipeline.report            # rewrite REPRODUCTION.md from the committed figures/
"""
from __future__ import annotations

import json
import os
import sys
from collections import Counter
from pathlib import Path

from aselib.datafile import REPO_ROOT
from aselib.pipeline.outputs import format_number
from aselib.pipeline.provenance import CLAIM_STATUSES, INPUT_STATUSES, REQUIREMENT_STATUSES, RESULT_STATUSES, \
    STATUS_RULES, STATUSES, load_all_paper_values, load_verdicts, rule_violations

SECTION_TITLES = {
    "01_flight_dynamics": "01 Flight-dynamics kinematics (talk, slides 12-30)",
    "02_unified_eom_hale": "02 Unified dynamics of the flexible HALE aircraft (talk, slides 31-39, 65)",
    "03_mpc_gla": "03 MPC gust-load alleviation (talk, slides 40-51)",
    "04_mixed_norm_lmi": "04 Mixed-norm LMI control (talk, slides 52-64)",
    "05_mdo": "05 Control-integrated MDO (talk, slides 65-77)",
    "06_b747_tail_loss": "06 B747 vertical-tail damage (talk, slides 78-87)",
    "07_flutter_onera_lpv": "07 Flutter suppression, ONERA + LPV (talk, slides 88-95)",
    "08_crj200": "08 CRJ200 autopilot (talk, slides 96-98)",
    "09_bwb_lqr": "09 BWB LQR gust alleviation (thesis)",
}
# The rows counted apart in the summary: source results (axis limits apart), claims, requirements, inputs.
GROUPS = (("results", RESULT_STATUSES), ("axis limits", RESULT_STATUSES), ("claims", CLAIM_STATUSES),
          ("requirements", REQUIREMENT_STATUSES), ("inputs", INPUT_STATUSES))


class ReportError(ValueError):
    """A results.json is malformed, disagrees with data/paper, or records a row that breaks a status rule."""


def load_results(figures_dir: Path) -> tuple[dict[str, dict], dict[str, dict]]:
    """All recorded rows of every notebook folder in `figures_dir`, by id; and each notebook's calibrations.

    Parameters
    ----------
    figures_dir : pathlib.Path
        Folder holding one output folder per notebook, each with its ``results.json``.

    Returns
    -------
    results : dict of str to dict
        Every recorded row by its id, each with the ``notebook`` that recorded it added.
    calibrations : dict of str to dict
        Each notebook's declared calibrations (knob -> record), by notebook slug.

    Raises
    ------
    ReportError
        If a ``results.json`` is not valid JSON or lacks its ``results`` mapping.
    """
    results: dict[str, dict] = {}
    calibrations: dict[str, dict] = {}
    for path in sorted(Path(figures_dir).glob("*/results.json")):
        try:
            payload = json.loads(path.read_text(encoding="utf-8"))
            records = payload["results"]
            notebook = payload.get("notebook", path.parent.name)
            calibrations[notebook] = payload.get("calibrations", {})
            for key, record in records.items():
                results[key] = dict(record, notebook=notebook)
        except (json.JSONDecodeError, KeyError, TypeError, AttributeError) as exc:
            raise ReportError(f"{path}: malformed results file ({exc})") from None
    return results, calibrations


def _cell(text: str) -> str:
    return str(text).replace("|", "\\|").replace("\n", " ")


def group_of(sv) -> str:
    """The summary group of an entry: results (axis limits apart), claims, requirements or inputs.

    Parameters
    ----------
    sv : aselib.pipeline.provenance.SourceValue
        An entry of the ledger.

    Returns
    -------
    str
        ``"results"``, ``"axis limits"``, ``"claims"``, ``"requirements"`` or ``"inputs"``.
    """
    if sv.kind == "result":
        return "axis limits" if sv.axis else "results"
    return {"claim": "claims", "requirement": "requirements", "input": "inputs"}[sv.kind]


def build_report(figures_dir: Path, paper_dir: Path) -> str:
    """The text of REPRODUCTION.md.

    Parameters
    ----------
    figures_dir : pathlib.Path
        Folder of the notebooks' output folders (their ``results.json``).
    paper_dir : pathlib.Path
        Folder of the ledger, ``data/paper/*.yaml``.

    Returns
    -------
    str
        The Markdown report: every source number beside ours with its status, per section, and the status counts.

    Raises
    ------
    ReportError
        When a recorded row breaks the status rules (:func:`aselib.pipeline.provenance.rule_violations`), was recorded
        by another notebook than the one its ledger entry names, or carries a status not valid for its kind.
    """
    paper = load_all_paper_values(paper_dir)
    verdicts = load_verdicts(paper_dir)
    results, calibrations = load_results(figures_dir)
    numbers: dict[str, list[list[str]]] = {}
    claims: dict[str, list[list[str]]] = {}
    counts: dict[tuple[str, str], Counter] = {}
    problems = []
    for sv in sorted(paper.values(), key=lambda s: (s.notebook, ["result", "requirement", "input", "claim"].index(
            s.kind), s.id)):
        record = results.get(sv.id)
        status = record["status"] if record else "pending"
        if record is not None:
            if record.get("notebook") != sv.notebook:
                problems.append(f"{sv.id}: recorded by {record.get('notebook')}, but it belongs to {sv.notebook}")
            problems += [f"{sv.id}: {p}" for p in rule_violations(sv, record, calibrations.get(sv.notebook))]
        elif status not in STATUSES[sv.kind]:
            problems.append(f"{sv.id}: status {status!r} is not valid for a source {sv.kind}")
        counts.setdefault((sv.notebook, group_of(sv)), Counter())[status] += 1
        note = record["note"] if record else sv.note
        if record and record.get("knob"):
            note = f"knob: {record['knob']}. {note}"
        if sv.kind == "claim":
            claims.setdefault(sv.notebook, []).append([
                sv.id, f"{sv.seed}, {sv.where}", sv.says, sv.form.describe(),
                record.get("evidence", "") if record else "", f"**{status}**", note])
            continue
        ours = format_number(record["value"], 4) if record and record["value"] is not None else ""
        error = format_number(record.get("rel_error"), 2) if record and record.get("rel_error") is not None else ""
        source = format_number(sv.value, 6) + (f" ({sv.bound} bound)" if sv.bound else "")
        if sv.axis:
            tolerance = "axis limit: our curve within it"
        elif sv.kind == "requirement":
            tolerance = "requirement"
        else:
            tolerance = f"{sv.tolerance} margin" if sv.bound else str(sv.tolerance)
        if record and record.get("sweep"):
            note = f"sweep of {record.get('unknown')}: {format_number(min(record['sweep']), 4)} to " \
                   f"{format_number(max(record['sweep']), 4)}. {note}"
        numbers.setdefault(sv.notebook, []).append([
            sv.kind, sv.id, f"{sv.seed}, {sv.where}", source, ours, error, tolerance, f"**{status}**",
            sv.unit, note])
    if problems:
        raise ReportError("rows that break the status rules (README, 'Status words'):\n  " + "\n  ".join(problems))
    notebooks = sorted(set(SECTION_TITLES) | {sv.notebook for sv in paper.values()})
    lines = ["# Reproduction report", "",
             "Generated by `python -m aselib.pipeline.report` from `data/paper/*.yaml` (what the sources say) and "
             "`figures/*/results.json` (ours). Do not edit by hand.", "",
             "## Summary", ""]
    for notebook in notebooks:
        verdict = verdicts.get(notebook) or "(no verdict written yet)"
        lines.append(f"* **{SECTION_TITLES.get(notebook, notebook)}**: {verdict} {_count_sentence(counts, notebook)}")
    lines.append("")
    for group, statuses in GROUPS:
        shown = list(statuses)          # every word, zeros included: an empty 'reproduced' column is news
        total = Counter()
        lines += [f"**{group.capitalize()}** per section", "",
                  "| section | " + " | ".join(shown) + " | total |", "|---|" + "---|" * (len(shown) + 1)]
        for notebook in notebooks:
            row = counts.get((notebook, group), Counter())
            total += row
            if sum(row.values()):
                lines.append(f"| {notebook[:2]} | " + " | ".join(str(row[s]) for s in shown)
                             + f" | {sum(row.values())} |")
        lines += ["| all | " + " | ".join(str(total[s]) for s in shown) + f" | {sum(total.values())} |", ""]
    lines += ["**Status words**, one rule each, enforced in code when a notebook records a row and again when this "
              "report is built:", ""]
    lines += [f"* `{word}`: {rule}." for word, rule in STATUS_RULES.items()]
    lines.append("")
    header = ["kind", "id", "where", "source", "ours", "rel. error", "tolerance", "status", "unit", "note"]
    claim_header = ["id", "where", "the source says", "checked form", "ours", "status", "note"]
    for notebook in notebooks:
        lines += [f"## {SECTION_TITLES.get(notebook, notebook)}", ""]
        if notebook not in numbers and notebook not in claims:
            lines += ["The source states no number, claim or requirement in this section.", ""]
            continue
        if notebook in numbers:
            lines.append("| " + " | ".join(header) + " |")
            lines.append("|" + "---|" * len(header))
            lines += ["| " + " | ".join(_cell(c) for c in row) + " |" for row in numbers[notebook]]
            lines.append("")
        if notebook in claims:
            lines += ["Claims (what the source says about its results, checked on ours):", ""]
            lines.append("| " + " | ".join(claim_header) + " |")
            lines.append("|" + "---|" * len(claim_header))
            lines += ["| " + " | ".join(_cell(c) for c in row) + " |" for row in claims[notebook]]
            lines.append("")
        own = sorted(i for i, r in results.items() if i not in paper and r.get("notebook") == notebook)
        if own:
            # results the sources do not print (model properties, validations against other codes, hypotheses,
            # calibrations, checks): no status, the value and what it is
            lines += [f"Our own results ({len(own)}; not printed in the sources, so no status):", "",
                      "| id | ours | unit | note |", "|---|---|---|---|"]
            lines += ["| " + " | ".join(_cell(c) for c in [
                i, format_number(results[i]["value"], 4) if results[i].get("value") is not None else "",
                results[i].get("unit", ""), results[i].get("note", "")]) + " |" for i in own]
            lines.append("")
    return "\n".join(lines)


def _count_sentence(counts, notebook) -> str:
    parts = []
    for group, statuses in GROUPS[:4]:
        row = counts.get((notebook, group), Counter())
        if sum(row.values()):
            parts.append(f"{group}: " + ", ".join(f"{row[s]} {s}" for s in statuses if row[s]))
    return ("(" + "; ".join(parts) + ")") if parts else "(nothing the source states is checkable here)"


def write_report(figures_dir: Path, paper_dir: Path, target: Path) -> Path:
    """Write the report atomically (a temporary file renamed over the old one).

    Parameters
    ----------
    figures_dir : pathlib.Path
        Folder of the notebooks' output folders.
    paper_dir : pathlib.Path
        Folder of the ledger, ``data/paper/*.yaml``.
    target : pathlib.Path
        The file to write (``REPRODUCTION.md``).

    Returns
    -------
    pathlib.Path
        `target`.
    """
    text = build_report(figures_dir, paper_dir)
    temporary = target.with_name(target.name + ".tmp")
    temporary.write_text(text, encoding="utf-8")
    os.replace(temporary, target)
    return target


def main() -> int:
    """Command line: rewrite REPRODUCTION.md from the committed figures/ and data/paper/.

    Returns
    -------
    int
        Exit status 0.
    """
    target = write_report(REPO_ROOT / "figures", REPO_ROOT / "data" / "paper", REPO_ROOT / "REPRODUCTION.md")
    print(f"wrote {target}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
