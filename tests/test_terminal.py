"""In a terminal the progress bar (on stderr) and the result lines (on stdout) never share a
line, and no bar is left on the screen or in the scrollback: `verify all` and `verify check`
run in a pseudo-terminal, whose output a small terminal emulator lays out as a screen would."""

from __future__ import annotations

import fcntl
import os
import re
import select
import shutil
import struct
import subprocess
import sys
import termios
import time
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent

#: Characters of rich's progress bar (its bar column).
BAR = set("━╺╸")

_CSI = re.compile(r"\x1b\[([?0-9;]*)([A-Za-z])")
_OSC = re.compile(r"\x1b\][^\x07]*\x07")


def screen(raw: str) -> list[str]:
    """The lines a terminal shows (scrollback included) after writing ``raw``: text
    overwrites at the cursor; carriage return, newline, cursor up/down/column and erase in
    line move or clear as in a VT100 terminal; other control sequences are ignored."""
    lines: list[list[str]] = [[]]
    row = col = 0
    raw = _OSC.sub("", raw)
    i = 0
    while i < len(raw):
        m = _CSI.match(raw, i)
        if m:
            params, op = m.group(1), m.group(2)
            n = int(params) if params.isdigit() else None
            if op == "A":
                row = max(0, row - (n or 1))
            elif op == "B":
                row += n or 1
            elif op == "G":
                col = (n or 1) - 1
            elif op == "K":
                line = lines[row] if row < len(lines) else []
                if n == 2:
                    line.clear()
                elif not n:  # to the end of the line
                    del line[col:]
                else:  # to the cursor
                    line[: col + 1] = [" "] * min(col + 1, len(line))
            i = m.end()
            while len(lines) <= row:
                lines.append([])
            continue
        ch = raw[i]
        i += 1
        if ch == "\r":
            col = 0
        elif ch == "\n":
            row += 1
            col = 0  # the terminal's onlcr: a newline also returns the carriage
            while len(lines) <= row:
                lines.append([])
        elif ch == "\x1b" or ch < " " and ch != "\t":
            continue
        else:
            line = lines[row]
            while len(line) < col:
                line.append(" ")
            if col < len(line):
                line[col] = ch
            else:
                line.append(ch)
            col += 1
    return ["".join(line).rstrip() for line in lines]


def in_terminal(argv: list[str], cwd: Path, timeout: float = 120) -> tuple[int, str]:
    """Run ``verify argv`` with stdout and stderr on one pseudo-terminal (200 columns);
    its exit code and everything it wrote."""
    leader, follower = os.openpty()
    fcntl.ioctl(follower, termios.TIOCSWINSZ, struct.pack("HHHH", 50, 200, 0, 0))
    env = {k: v for k, v in os.environ.items() if k not in ("NO_COLOR", "COLUMNS", "LINES")}
    env.update(TERM="xterm-256color", PYTHONUNBUFFERED="1")
    proc = subprocess.Popen(
        [sys.executable, "-m", "verify", *argv],
        stdin=subprocess.DEVNULL,
        stdout=follower,
        stderr=follower,
        cwd=cwd,
        env=env,
        close_fds=True,
    )
    os.close(follower)
    chunks: list[bytes] = []
    deadline = time.monotonic() + timeout
    try:
        while time.monotonic() < deadline:
            ready, _, _ = select.select([leader], [], [], 1.0)
            if ready:
                try:
                    data = os.read(leader, 65536)
                except OSError:  # EIO: the child closed the terminal
                    break
                if not data:
                    break
                chunks.append(data)
            elif proc.poll() is not None:
                break
        else:
            proc.kill()
            pytest.fail(f"verify {' '.join(argv)} did not finish in {timeout} s")
        code = proc.wait(timeout=30)
    finally:
        os.close(leader)
    return code, b"".join(chunks).decode("utf-8", "replace")


def _copy(tmp_path: Path) -> Path:
    folder = tmp_path / "counterexamples"
    shutil.copytree(ROOT / "counterexamples", folder)
    return folder


def _check_screen(raw: str) -> list[str]:
    assert BAR & set(raw), "no progress bar was drawn: the test would prove nothing"
    shown = screen(raw)
    results = [line for line in shown if re.match(r"(lemma|theorem|generic)-?[\w/-]* ", line)]
    assert results
    for line in shown:
        assert not BAR & set(line), f"a progress bar is left on the screen: {line!r}"
    return results


def test_verify_check_in_a_terminal(tmp_path):
    folder = _copy(tmp_path)
    argv = ["check", "lemma-3", "lemma-4", "lemma-6", "--budget", "1e-9", "--allow-clock", "--dir", str(folder)]
    code, raw = in_terminal(argv, tmp_path)
    assert code == 0, raw
    results = _check_screen(raw)
    assert any(line.startswith("lemma-4/as-stated") for line in results)


def test_verify_all_in_a_terminal(tmp_path):
    folder = _copy(tmp_path)
    code, raw = in_terminal(["all", "--dir", str(folder), "--budget", "1e-9", "--allow-clock"], tmp_path)
    assert code == 0, raw
    results = _check_screen(raw)
    assert len(results) > 100  # every claim under every reading
    assert any(line.startswith("Verdicts: ") for line in screen(raw))


def test_verify_search_in_a_terminal(tmp_path):
    folder = _copy(tmp_path)
    argv = ["search", "lemma-3", "lemma-4", "--method", "random", "--budget", "2", "--dir", str(folder)]
    code, raw = in_terminal(argv, tmp_path)
    assert code in (0, 4), raw  # 4: a busy machine's clock stopped a search before its first execution
    _check_screen(raw)
    assert any(line.startswith("Searched: ") for line in screen(raw))
