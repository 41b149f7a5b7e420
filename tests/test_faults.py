"""What ``verify replay`` does with input that is not a trace it can read: each fault is one
line and exit code 2, and the reader never waits, never reads past the size limit and never
spends much more memory than the file's own bytes to refuse it."""

from __future__ import annotations

import copy
import io
import json
import os
import subprocess
import sys
import textwrap
import tracemalloc
from pathlib import Path

import pytest

from verify.claims.replay import replay_file
from verify.cli.main import main
from verify.errors import TraceFormatError, excerpt
from verify.model import limits
from verify.model.trace_reader import load_json

ROOT = Path(__file__).resolve().parent.parent
FIG10 = ROOT / "counterexamples" / "theorem-1-8e985c382cef.json"
GOOD = json.loads(FIG10.read_text())
#: A guard against a hung child process only: each of these takes a second or less.
GUARD = 120


def run(*argv: str) -> tuple[int, str, str]:
    out, err = io.StringIO(), io.StringIO()
    code = main(list(argv), out, err)
    return code, out.getvalue(), err.getvalue()


def child(*argv: str, cwd: Path = ROOT) -> subprocess.CompletedProcess[str]:
    """``verify ARGV`` in a fresh process: a reader that waits for ever fails the test, it
    does not hang the suite."""
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    cmd = [sys.executable, "-m", "verify", *argv]
    return subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, timeout=GUARD, env=env, check=False)


def one_line(err: str) -> str:
    lines = err.strip().splitlines()
    assert len(lines) == 1, err
    assert "Traceback" not in err
    return lines[0]


def trace_with(tmp_path: Path, name: str, change) -> Path:
    data = copy.deepcopy(GOOD)
    change(data)
    path = tmp_path / name
    path.write_text(json.dumps(data))
    return path


# -- only regular files ---------------------------------------------------------------------
@pytest.mark.skipif(not hasattr(os, "mkfifo"), reason="no FIFOs here")
def test_a_fifo_is_refused_at_once_never_waited_on(tmp_path):
    fifo = tmp_path / "pipe.json"
    os.mkfifo(fifo)  # nobody ever writes to it: opening it to read would wait for ever
    done = child("replay", str(fifo))
    assert done.returncode == 2
    assert one_line(done.stderr) == f"{fifo}: INVALID: not a regular file (a FIFO): a trace is read from a regular file"
    # a FIFO among the trace files of a folder is one invalid file, the others replay
    (tmp_path / "good.json").write_text(FIG10.read_text())
    done = child("replay", str(tmp_path))
    assert done.returncode == 2 and "pipe.json: INVALID: not a regular file (a FIFO)" in done.stderr
    assert "good.json: valid" in done.stdout and "Summary: 1/2 valid" in done.stdout


@pytest.mark.skipif(not hasattr(os, "mkfifo"), reason="no FIFOs here")
def test_a_path_that_becomes_a_fifo_after_it_was_looked_at_is_refused_too(tmp_path):
    """The path is looked at (os.stat), then opened: if it changed in between, the open must
    not wait (O_NONBLOCK) and what was opened is looked at again (fstat)."""
    fifo = tmp_path / "pipe.json"
    os.mkfifo(fifo)
    regular = tmp_path / "regular.json"
    regular.write_text("{}")
    script = textwrap.dedent(
        f"""
        import os, sys
        from verify.errors import TraceFormatError
        from verify.model.trace_reader import load_json
        real = os.stat
        os.stat = lambda p, *a, **k: real({str(regular)!r}) if os.fspath(p) == {str(fifo)!r} else real(p, *a, **k)
        try:
            load_json({str(fifo)!r})
        except TraceFormatError as e:
            print(e)
        """
    )
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    done = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=GUARD, env=env)
    assert done.stdout.strip() == "not a regular file (a FIFO): a trace is read from a regular file", done.stderr


@pytest.mark.parametrize("path, kind", [("/dev/null", "a character device"), ("/dev/zero", "a character device")])
def test_a_device_is_refused(path, kind):
    if not os.path.exists(path):
        pytest.skip(f"no {path} here")
    code, _, err = run("replay", path)
    assert code == 2
    assert one_line(err) == f"{path}: INVALID: not a regular file ({kind}): a trace is read from a regular file"


def test_a_folder_given_to_the_reader_is_refused(tmp_path):
    with pytest.raises(TraceFormatError, match=r"^not a regular file \(a folder\)"):
        load_json(tmp_path)


# -- no trace to replay -----------------------------------------------------------------------
def test_an_empty_folder_is_exit_2_with_one_line(tmp_path):
    code, out, err = run("replay", str(tmp_path))
    assert code == 2 and out == ""
    assert one_line(err) == f"verify: error: {tmp_path}: no trace file in this folder (a trace file is named *.json)"


def test_a_folder_without_a_trace_file_is_refused_before_any_file_is_replayed(tmp_path):
    folder = tmp_path / "notes"
    folder.mkdir()
    (folder / "readme.txt").write_text("no trace here")
    (folder / ".verify-all.partial.json").write_text("{}")  # the tool's own bookkeeping: hidden
    code, out, err = run("replay", str(FIG10), str(folder))
    assert code == 2 and out == ""  # the good file named first is not replayed either
    assert one_line(err).endswith("notes: no trace file in this folder (a trace file is named *.json)")


# -- unknown claims ---------------------------------------------------------------------------
def test_an_unknown_claim_is_refused_with_the_nearest_names(tmp_path):
    path = trace_with(tmp_path, "t.json", lambda d: d.update(claim="lemma-66"))
    code, _, err = run("replay", str(path))
    assert code == 2
    line = one_line(err)
    assert line.startswith(f"{path}: INVALID: claim: unknown claim 'lemma-66'; did you mean 'lemma-6'")
    result = replay_file(path)  # the API says the same
    assert not result.valid and result.error is not None and "did you mean 'lemma-6'" in result.error


@pytest.mark.parametrize("claim", ["theorem-1", "lemma-5", "lemma-2.1", "generic/gathers", "mine.claims:apart"])
def test_known_claims_aliases_and_claims_of_yours_are_accepted(tmp_path, claim):
    """An id, a lemma with several readings, an alias, a generic claim, and a claim of yours
    (module:function: a file never makes the tool import code; --claim loads it)."""
    path = trace_with(tmp_path, "t.json", lambda d: d.update(claim=claim))
    assert replay_file(path).valid


def test_an_unknown_claim_is_refused_under_another_reading_too(tmp_path):
    path = trace_with(tmp_path, "t.json", lambda d: d.update(claim="theorem-3"))
    code, _, err = run("replay", "--model", "ssync", str(path))
    assert code == 2 and "claim: unknown claim 'theorem-3'; did you mean 'theorem-2' or 'theorem-1'?" in one_line(err)


def test_a_huge_unknown_claim_is_named_by_an_excerpt(tmp_path):
    path = trace_with(tmp_path, "t.json", lambda d: d.update(claim="x" * 100_000))
    code, _, err = run("replay", str(path))
    line = one_line(err)
    assert code == 2 and len(line) < 200 and "(100,000 characters)" in line


# -- size and nesting, before parsing ---------------------------------------------------------
def test_a_file_over_the_size_limit_is_refused_before_it_is_opened(tmp_path, monkeypatch):
    big = tmp_path / "big.json"
    with big.open("wb") as fh:  # sparse: 40 MiB that cost no disk and are never read
        fh.truncate(40 * 1024 * 1024)

    def never(*args, **kwargs):
        raise AssertionError("a file over the limit was opened")

    monkeypatch.setattr(os, "open", never)
    with pytest.raises(TraceFormatError, match=f"file is larger than the limit of {limits.MAX_FILE_BYTES} bytes"):
        load_json(big)


def test_nesting_is_limited_at_its_boundary(tmp_path, monkeypatch):
    monkeypatch.setattr(limits, "MAX_DEPTH", 3)
    p = tmp_path / "t.json"
    p.write_text('{"a": [{"b": 1}]}')  # three levels
    assert load_json(p) == {"a": [{"b": 1}]}
    p.write_text('{"a": [{"b": [1]}]}')  # four
    with pytest.raises(TraceFormatError, match=r"^JSON nested too deeply \(more than 3 levels\)$"):
        load_json(p)
    p.write_text("[" * 10)  # unbalanced and too deep
    with pytest.raises(TraceFormatError, match="nested too deeply"):
        load_json(p)
    p.write_text('{"a": [')  # unbalanced, shallow: the parser says where
    with pytest.raises(TraceFormatError, match="not valid JSON"):
        load_json(p)
    p.write_text('{"a": "[[[[[[", "b": "\\"{{{{{{\\\\"}')  # brackets in strings are not nesting
    assert load_json(p) == {"a": "[[[[[[", "b": '"{{{{{{\\'}


def test_lists_and_objects_are_counted_at_their_boundary(tmp_path, monkeypatch):
    monkeypatch.setattr(limits, "MAX_CONTAINERS", 3)
    p = tmp_path / "t.json"
    p.write_text('{"a": [], "b": {}, "c": "[{[{"}')  # three, and brackets in a string
    assert load_json(p)["c"] == "[{[{"
    p.write_text('{"a": [], "b": {}, "c": [1]}')
    with pytest.raises(TraceFormatError, match=r"^4 lists and objects are more than the 3 a trace file may hold$"):
        load_json(p)


def test_a_file_of_small_objects_is_refused_for_a_few_times_its_size(tmp_path):
    """Once parsed, each of these 3-byte objects would cost about 70 bytes (over 20 times the
    file); refused before parsing, the file costs its bytes and its brackets."""
    count = limits.MAX_CONTAINERS + 10
    p = tmp_path / "objects.json"
    p.write_text('{"meta": {"x": [' + ",".join(["{}"] * count) + "]}}")
    size = p.stat().st_size
    tracemalloc.start()
    try:
        with pytest.raises(TraceFormatError, match=f"{count + 3:,} lists and objects are more than the"):
            load_json(p)
        _, peak = tracemalloc.get_traced_memory()
    finally:
        tracemalloc.stop()
    assert peak < 4 * size, (peak, size)


def test_a_small_trace_is_read_for_a_few_times_its_size():
    """A small file costs no buffer of the size of the limit (32 MiB), nor of a chunk (1 MiB):
    it is read as large as it says it is, and once more to see its end."""
    tracemalloc.start()
    try:
        load_json(FIG10)
        _, peak = tracemalloc.get_traced_memory()
    finally:
        tracemalloc.stop()
    assert peak < 10 * FIG10.stat().st_size, peak


# -- short messages ---------------------------------------------------------------------------
def test_a_long_number_is_elided_in_the_error_line(tmp_path):
    long = "1" + "0" * 9990  # 9,991 digits: the file's state is not the replay's
    path = trace_with(tmp_path, "t.json", lambda d: d["states"][0][0].__setitem__(0, long))
    code, _, err = run("replay", str(path))
    line = one_line(err)
    assert code == 2 and len(line) < 300, len(line)
    assert "states[0][0]: the file says" in line and "digits)" in line
    code, out, _ = run("replay", "--json", str(path))
    error = json.loads(out)["error"]
    assert code == 2 and len(error) < 300 and "digits)" in error


def test_a_long_argument_is_cut_in_the_error_line():
    code, _, err = run("replay", "--variant", "v" * 5000, str(FIG10))
    line = one_line(err)
    assert code == 2 and line.startswith("verify: error: ") and len(line) < 600 and "characters) ..." in line


def test_excerpt_keeps_short_messages_and_cuts_long_ones():
    assert excerpt("unknown claim 'lemma-66'") == "unknown claim 'lemma-66'"
    assert excerpt("1" * 40) == "1" * 40
    assert excerpt("x " + "7" * 41) == "x 777777777777...777777777777 (41 digits)"
    cut = excerpt("a" * 5000, limit=100)
    assert cut.startswith("a" * 50 + " ... (4,900 characters) ... ") and cut.endswith("a" * 50)
