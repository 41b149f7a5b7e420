"""Every claim's ``where`` names a section the paper has, and that section holds the claim:
its lemma or theorem, or its quoted words (read from the paper's LaTeX in ../shared/paper/)."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from verify.claims.registry import CLAIMS

PAPERS = sorted((Path(__file__).resolve().parent.parent.parent / "shared" / "paper").glob("*.txt"))
pytestmark = pytest.mark.skipif(not PAPERS, reason="the paper's source is not beside this checkout")


def sections(tex: str) -> dict[str, str]:
    """Section number ("4", "4.3") -> its text, numbered as LaTeX numbers them."""
    out: dict[str, str] = {}
    sec = sub = 0
    current: list[str] = []
    starts = [(m.start(), m.group(1)) for m in re.finditer(r"\\(section|subsection)\b", tex)]
    begin = tex.find("\\begin{document}")
    for i, (pos, kind) in enumerate(starts):
        if pos < begin:
            continue
        if kind == "section":
            sec, sub = sec + 1, 0
            current = [str(sec)]
        else:
            sub += 1
            current = [str(sec), f"{sec}.{sub}"]
        end = starts[i + 1][0] if i + 1 < len(starts) else len(tex)
        for key in current:
            out[key] = out.get(key, "") + tex[pos:end]
    return out


def numbered(tex: str, env: str) -> list[int]:
    """Offsets of the lemma (or theorem) environments, numbered 1, 2, ... in order."""
    return [m.start() for m in re.finditer(r"\\begin\{" + env + r"\}", tex)]


def words(text: str) -> list[str]:
    return re.findall(r"[a-z]{4,}", re.sub(r"\\[a-zA-Z]+|\$[^$]*\$", " ", text.lower()))


@pytest.fixture(scope="module")
def paper():
    return PAPERS[0].read_text()


@pytest.mark.parametrize("claim", CLAIMS, ids=lambda c: c.id)
def test_the_where_of_every_claim_is_where_the_paper_has_it(claim, paper):
    parts = sections(paper)
    m = re.match(r"Section (\d+(?:\.\d+)?)", claim.where)
    assert m, f"{claim.id}: where {claim.where!r} names no section"
    number = m.group(1)
    assert number in parts, f"{claim.id}: the paper has no Section {number}"
    text = parts[number]
    start = paper.find(text)
    span = range(start, start + len(text))
    for env, label in (("lemma", "Lemma"), ("theorem", "Theorem")):
        for k in re.findall(label + r"s? (\d+)", claim.where):
            offsets = numbered(paper, env)
            assert int(k) <= len(offsets) and offsets[int(k) - 1] in span, f"{claim.id}: {label} {k} is not in {number}"
    if not re.search(r"Lemma|Theorem", claim.where):
        quoted = [w for w in words(claim.quote) if w not in {"that", "with", "across", "only"}]
        found = sum(w in words(text) for w in quoted)
        assert found >= 0.7 * len(quoted), f"{claim.id}: the quote's words are not in Section {number}"


def test_the_numbering_matches_the_papers_own_headings(paper):
    parts = sections(paper)
    assert "Correctness" in parts["4.3"].split("\n")[0] and "Correctness" in parts["6.3"].split("\n")[0]
    assert "(4,2)" in parts["7.1"].split("\n")[0] and "(N,K)" in parts["7.2"].split("\n")[0]
