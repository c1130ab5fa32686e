"""Code, data and READMEs speak of the product, not of how it was written.

No dates of work, no issue numbers, no names of the tools or of the sittings the text
was written in: development history belongs in CHANGELOG.md. Publication years
("Shin et al. (2004)", "MSC.1/Circ.1627, 2020") are content and are allowed: the date
pattern is a full ISO date, which sources are not cited by; the few legitimate matches (a
third-party program's version date, another project's issue tracker) are listed below. Third-party licence texts are not ours to edit.
"""

import re
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
SCOPE = ("seasim", "spectra", "hulls", "tools", "tests", "scenarios", "docs", "README.md", "pyproject.toml")
SUFFIXES = {".py", ".toml", ".md", ".txt", ".sh", ".cfg", ".json"}
SKIP_PARTS = {"source", ".pytest_cache", "__pycache__"}   # hulls/data/*/source: third-party files
HISTORY = {REPO / "CHANGELOG.md"}

#: (pattern, what it catches); built from parts so this file does not match itself
PATTERNS = [
    (re.compile(r"\b20\d\d-[01]\d-[0-3]\d\b"), "an ISO date (a date of work)"),
    (re.compile(r"\bissues?\s*#?\s*\d+\b", re.I), "an issue number"),
    (re.compile(r"\(issue\b", re.I), "an issue reference"),
    (re.compile("search" + r"\s+tool", re.I), "the name of a tool the text was written with"),
    (re.compile(r"\b(find_string|read_file|find_repos|find_files)\b"), "a tool's function name"),
    (re.compile(r"\bissues\s+show\b"), "an issue-tracker command"),
    (re.compile(r"\bin this (build|session|sitting)\b", re.I), "session language"),
    (re.compile(r"\b(the lead|the lead's|sibling (command|helper)s?)\b", re.I), "session language"),
    (re.compile(r"\bsession[- ]\d\b", re.I), "a sitting's number"),
    (re.compile(r"could not be read here|was asked for the", re.I), "session language"),
    (re.compile(r"\bCheck of \d"), "a dated check"),
]

#: legitimate matches: (relative path, matched text) -> why
ALLOWED = {
    ("seasim/damping/ikeda_coefficients.py", "2009-07-08"): "version date of the authors' program Roll_Damping.for",
    ("seasim/radiation/variables.py", "issues #1457"): "a third-party reference: WEC-Sim's own issue tracker",
}


def product_files():
    for top in SCOPE:
        root = REPO / top
        paths = [root] if root.is_file() else root.rglob("*")
        for p in paths:
            if p.is_file() and p.suffix in SUFFIXES and not (SKIP_PARTS & set(p.relative_to(REPO).parts)) \
                    and p not in HISTORY:
                yield p


def findings(text: str, rel: str) -> list[str]:
    out = []
    for n, line in enumerate(text.splitlines(), start=1):
        for pattern, what in PATTERNS:
            for m in pattern.finditer(line):
                if (rel, m.group(0)) in ALLOWED:
                    continue
                out.append(f"{rel}:{n}: {what}: {m.group(0)!r} in {line.strip()[:100]!r}")
    return out


def test_scope_is_not_empty():
    files = list(product_files())
    assert len(files) > 200 and any(p.name == "hull.toml" for p in files) and REPO / "README.md" in files


def test_product_text_has_no_dates_of_work_issue_numbers_or_tool_names():
    problems = []
    for p in product_files():
        if p == Path(__file__).resolve():
            continue
        problems += findings(p.read_text(encoding="utf-8", errors="replace"), str(p.relative_to(REPO)))
    assert not problems, "\n".join(problems)


@pytest.mark.parametrize("line, caught", [
    ("Check of 2026-12-17 (issue 4, second check).", True),
    ("the " + "search tool found no copy of it", True),
    ("values as quoted in this build", True),
    ("until the lead lists this module", True),
    ("Shin, Y.S. et al. (2004), SNAME Transactions 112", False),
    ("MSC.1/Circ.1627 (2020), level 2", False),
    ("fixtures built once per session", False),
    ("issue a ScenarioWarning", False),
])
def test_patterns_catch_work_notes_and_spare_citations(line, caught):
    assert bool(findings(line, "x.py")) is caught, findings(line, "x.py")
