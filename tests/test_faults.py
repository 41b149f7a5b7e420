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


# ===========================================================================================
# Faults of the environment (issue #29, point 4) and one rule for files (point 7): a write the
# system refuses, a bad environment variable, Ctrl-C at any moment, child processes stopped
# with their parent, and no command replacing a file of yours without --force.
# ===========================================================================================
import errno  # noqa: E402 - this section's own imports
import resource  # noqa: E402
import signal  # noqa: E402
import stat  # noqa: E402

from verify import files as files_module  # noqa: E402
from verify.cli import main as main_module  # noqa: E402
from verify.cli.resumable import REPORT_HINT, locked, writable  # noqa: E402
from verify.errors import FileWriteError, UsageError  # noqa: E402
from verify.model.trace import save_trace  # noqa: E402
from verify.model.trace_reader import load_trace  # noqa: E402
from verify.project import make_folder  # noqa: E402


def _child_env(**extra: str) -> dict[str, str]:
    env = {k: v for k, v in os.environ.items() if k != "VERIFY_KERNEL"}
    return {**env, "PYTHONPATH": str(ROOT), **extra}


def _refuse(code: int, calls: list[str] | None = None):
    """A replacement for an os function that fails as a full disk (or another fault) would."""

    def refuse(*args, **kwargs):
        if calls is not None:
            calls.append("called")
        raise OSError(code, os.strerror(code))

    return refuse


def _no_temporary_left(folder: Path) -> None:
    assert [p.name for p in folder.iterdir() if p.name.endswith(".tmp")] == []


# -- a full disk, a size limit, a read-only folder: one line, exit 2, the file kept ----------
@pytest.mark.parametrize("where", ["write", "fsync", "replace"])
@pytest.mark.parametrize("code", [errno.ENOSPC, errno.EFBIG, errno.EROFS, errno.EACCES])
def test_a_refused_write_names_the_file_and_keeps_the_old_one(tmp_path, monkeypatch, where, code):
    out = tmp_path / "picture.svg"
    out.write_text("the user's picture")
    if where == "write":
        real_fdopen = os.fdopen

        def fdopen(fd, *args, **kwargs):
            fh = real_fdopen(fd, *args, **kwargs)

            class Full:
                def __enter__(self):
                    return self

                def __exit__(self, *exc):
                    fh.close()

                def write(self, data):
                    raise OSError(code, os.strerror(code))

                def __getattr__(self, name):
                    return getattr(fh, name)

            return Full()

        monkeypatch.setattr(files_module.os, "fdopen", fdopen)
    else:
        monkeypatch.setattr(files_module.os, where, _refuse(code))
    rc, stdout, err = run("show", str(FIG10), "--out", str(out), "--force")
    assert rc == 2 and stdout == ""
    assert one_line(err) == f"verify: error: cannot write {out}: {os.strerror(code)}"
    assert out.read_text() == "the user's picture"
    _no_temporary_left(tmp_path)


def test_a_full_disk_is_one_line_for_every_writer(tmp_path, monkeypatch):
    """simulate --out, export --csv, a trace saved by the API, a finding, a checkpoint, the report."""
    monkeypatch.setattr(files_module.os, "replace", _refuse(errno.ENOSPC))
    monkeypatch.setattr(files_module.os, "link", _refuse(errno.ENOSPC))
    nospace = os.strerror(errno.ENOSPC)
    rc, _, err = run("simulate", "--algorithm", "gather42", "--steps", "2", "--out", str(tmp_path / "t.json"))
    assert rc == 2 and one_line(err) == f"verify: error: cannot write {tmp_path / 't.json'}: {nospace}"
    rc, _, err = run("export", str(FIG10), "--csv", str(tmp_path / "t.csv"))
    assert rc == 2 and one_line(err) == f"verify: error: cannot write {tmp_path / 't.csv'}: {nospace}"
    with pytest.raises(FileWriteError, match=f"^cannot write {tmp_path / 'copy.json'}: {nospace}$") as caught:
        save_trace(load_trace(FIG10), tmp_path / "copy.json")
    assert isinstance(caught.value, OSError) and caught.value.errno == errno.ENOSPC  # still an OSError
    from verify.scale.checkpoint import write_checkpoint
    from verify.searches.findings import save_finding
    from verify.verdicts.report import write_report

    with pytest.raises(FileWriteError, match="^cannot write .*theorem-1-.*json: No space left"):
        save_finding(load_trace(FIG10), tmp_path)
    with pytest.raises(FileWriteError, match="^cannot write .*c.checkpoint: No space left"):
        write_checkpoint(tmp_path / "c.checkpoint", {}, {})
    with pytest.raises(FileWriteError, match="^cannot write .*paper_checks.json: No space left"):
        write_report([], tmp_path)
    assert sorted(p.name for p in tmp_path.iterdir()) == []


def test_a_file_in_place_of_the_folder_is_one_line(tmp_path):
    """A read-only folder cannot be made for root (who writes anyway): a file where the
    folder should be is refused by the system for everyone."""
    blocker = tmp_path / "not-a-folder"
    blocker.write_text("")
    rc, _, err = run("simulate", "--algorithm", "gather42", "--steps", "2", "--out", str(blocker / "t.json"))
    assert rc == 2 and one_line(err) == f"verify: error: cannot write {blocker / 't.json'}: Not a directory"
    rc, _, err = run("show", str(FIG10), "--out", str(blocker / "p.svg"))
    assert rc == 2 and one_line(err) == f"verify: error: no such folder: {blocker}"


@pytest.mark.skipif(os.geteuid() == 0, reason="root writes into a read-only folder")
def test_a_read_only_folder_is_one_line(tmp_path):
    folder = tmp_path / "ro"
    folder.mkdir()
    folder.chmod(0o555)
    try:
        rc, _, err = run("show", str(FIG10), "--out", str(folder / "p.svg"))
    finally:
        folder.chmod(0o755)
    assert rc == 2 and one_line(err) == f"verify: error: cannot write {folder / 'p.svg'}: Permission denied"


def test_the_read_only_hint_names_what_works(tmp_path, monkeypatch):
    import verify.cli.resumable as resumable

    monkeypatch.setattr(resumable.tempfile, "mkstemp", _refuse(errno.EROFS))
    with pytest.raises(UsageError) as caught:
        writable(tmp_path)
    assert "--dir DIR" in str(caught.value) and "--report DIR" in str(caught.value)
    (tmp_path / "paper_checks.json").write_text((ROOT / "paper_checks.json").read_text())
    rc, _, err = run("report", "--report", str(tmp_path))
    assert rc == 2 and one_line(err).endswith(REPORT_HINT) and "Read-only file system" in err
    assert "--dir" not in err  # verify report has no --dir


def test_a_size_limit_in_a_child_process_is_one_line(tmp_path):
    """``ulimit -f``: the system refuses to grow a file past the limit (EFBIG; SIGXFSZ, which
    would kill the process, ignored as Python does)."""

    def limit():
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
        resource.setrlimit(resource.RLIMIT_FSIZE, (4096, 4096))

    out = tmp_path / "big.html"
    cmd = [sys.executable, "-m", "verify", "show", str(FIG10), "--out", str(out)]
    done = subprocess.run(
        cmd, cwd=ROOT, capture_output=True, text=True, timeout=GUARD, env=_child_env(), preexec_fn=limit
    )
    assert done.returncode == 2, done.stderr
    assert one_line(done.stderr) == f"verify: error: cannot write {out}: File too large"
    assert not out.exists()
    _no_temporary_left(tmp_path)


@pytest.mark.skipif(not os.path.exists("/dev/full"), reason="no /dev/full here")
@pytest.mark.parametrize("argv", [["list"], ["--version"], ["replay", str(FIG10)]])
def test_a_full_standard_output_is_one_line(argv):
    with open("/dev/full", "w") as full:
        done = subprocess.run(
            [sys.executable, "-m", "verify", *argv],
            cwd=ROOT,
            stdout=full,
            stderr=subprocess.PIPE,
            text=True,
            timeout=GUARD,
            env=_child_env(),
        )
    assert done.returncode == 2
    assert one_line(done.stderr) == "verify: error: cannot write standard output: No space left on device"


def test_a_closed_standard_output_is_a_quiet_stop():
    """``verify list | head -1``: the reader is gone before the first write (deterministic:
    the pipe's read end is closed before the child starts)."""
    read, write = os.pipe()
    os.close(read)
    try:
        done = subprocess.run(
            [sys.executable, "-m", "verify", "list"],
            cwd=ROOT,
            stdout=write,
            stderr=subprocess.PIPE,
            text=True,
            timeout=GUARD,
            env=_child_env(),
        )
    finally:
        os.close(write)
    assert done.returncode == 141 and done.stderr == ""


# -- environment variables --------------------------------------------------------------------
@pytest.mark.parametrize("value", ["bogus", "C++", "pyhton"])
def test_a_bad_kernel_choice_is_one_line(value):
    done = subprocess.run(
        [sys.executable, "-m", "verify", "list"],
        cwd=ROOT,
        capture_output=True,
        text=True,
        timeout=GUARD,
        env=_child_env(VERIFY_KERNEL=value),
    )
    assert done.returncode == 2 and done.stdout == ""
    assert one_line(done.stderr) == f"verify: error: VERIFY_KERNEL must be 'c', 'python' or unset, not {value!r}"


_NO_COMPILED_KERNEL = """
import sys
sys.modules["algorithms._qsqrt3"] = None  # as if pip install could not build it
sys.argv = ["verify", *sys.argv[1:]]
from verify.cli.main import console_main
console_main()
"""


def test_asking_for_a_compiled_kernel_that_is_not_built_is_one_line():
    done = subprocess.run(
        [sys.executable, "-c", _NO_COMPILED_KERNEL, "list"],
        cwd=ROOT,
        capture_output=True,
        text=True,
        timeout=GUARD,
        env=_child_env(VERIFY_KERNEL="c"),
    )
    assert done.returncode == 2 and done.stdout == ""
    line = one_line(done.stderr)
    assert line.startswith("verify: error: VERIFY_KERNEL=c asks for the compiled kernel, which cannot be loaded")
    assert "unset VERIFY_KERNEL" in line


@pytest.mark.parametrize(
    "env, why",
    [({}, "pip install did not build it"), ({"VERIFY_KERNEL": "python"}, "VERIFY_KERNEL=python")],
)
def test_the_version_says_why_the_pure_kernel_runs(env, why):
    done = subprocess.run(
        [sys.executable, "-c", _NO_COMPILED_KERNEL, "--version"],
        cwd=ROOT,
        capture_output=True,
        text=True,
        timeout=GUARD,
        env=_child_env(**env),
    )
    assert done.returncode == 0 and done.stderr == ""
    assert "(Q(sqrt3) kernel: pure Python: " in done.stdout and why in done.stdout


@pytest.mark.parametrize("value", ["lots", "-5", "0", "1e6"])
def test_a_bad_solver_limit_is_one_line(tmp_path, value):
    done = subprocess.run(
        [sys.executable, "-m", "verify", "check", "lemma-2"],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        timeout=GUARD,
        env=_child_env(VERIFY_Z3_RLIMIT=value),
    )
    assert done.returncode == 2 and done.stdout == ""
    assert one_line(done.stderr) == f"verify: error: VERIFY_Z3_RLIMIT must be a positive whole number, not {value!r}"


# -- Ctrl-C at any moment -----------------------------------------------------------------------
def test_ctrl_c_while_the_command_is_imported_is_130_and_one_line(monkeypatch):
    import builtins

    real_import = builtins.__import__

    def interrupted_import(name, *args, **kwargs):
        if name == "verify.cli.listing":  # the command's module, imported by its options
            raise KeyboardInterrupt
        return real_import(name, *args, **kwargs)

    monkeypatch.setattr(builtins, "__import__", interrupted_import)
    rc, out, err = run("list")
    assert rc == 130 and out == "" and one_line(err) == "verify: interrupted"


def test_ctrl_c_while_the_parser_is_built_is_130_from_the_console_script(monkeypatch, capsys):
    import verify.cli.parser as parser

    def interrupted(*args, **kwargs):
        raise KeyboardInterrupt

    monkeypatch.setattr(parser, "build_parser", interrupted)
    monkeypatch.setattr(sys, "argv", ["verify", "list"])
    with pytest.raises(SystemExit) as stopped:
        main_module.console_main()
    assert stopped.value.code == 130
    assert one_line(capsys.readouterr().err) == "verify: interrupted"


def test_ctrl_c_while_a_command_runs_is_130(monkeypatch):
    import verify.cli.listing as listing

    def interrupted(*args, **kwargs):
        raise KeyboardInterrupt

    monkeypatch.setattr(listing, "cmd_list", interrupted)
    rc, _, err = run("list")
    assert rc == 130 and one_line(err) == "verify: interrupted"


# -- child processes end quietly with their parent ----------------------------------------------
_QUIET_CHILD = """
import multiprocessing as mp, os, signal, sys, time
from verify.processes import quiet_child

def interrupt(signum, frame):  # as verify all's stoppable() does
    raise KeyboardInterrupt

def child(ready):
    quiet_child()
    ready.set()
    time.sleep(60)

signal.signal(signal.SIGTERM, interrupt)
ctx = mp.get_context("fork")
ready = ctx.Event()
proc = ctx.Process(target=child, args=(ready,), daemon=True)
proc.start()
assert ready.wait(60)
os.kill(proc.pid, signal.SIGTERM)
proc.join(60)
print(proc.exitcode)
"""


def test_a_forked_child_stopped_by_sigterm_prints_nothing():
    done = subprocess.run(
        [sys.executable, "-c", _QUIET_CHILD], cwd=ROOT, capture_output=True, text=True, timeout=GUARD, env=_child_env()
    )
    assert done.stderr == "" and done.stdout.strip() == str(-signal.SIGTERM)


# -- one rule for files ----------------------------------------------------------------------
@pytest.mark.parametrize(
    "argv",
    [
        ["show", str(FIG10), "--out", "{out}.svg"],
        ["simulate", "--algorithm", "gather42", "--steps", "2", "--out", "{out}.json"],
        ["export", str(FIG10), "--csv", "{out}.csv"],
    ],
)
def test_no_command_replaces_a_file_without_force(tmp_path, argv):
    args = [a.format(out=tmp_path / "mine") for a in argv]
    target = Path(args[-1])
    target.write_text("the user's file")
    rc, _, err = run(*args)
    assert rc == 2 and one_line(err) == f"verify: error: {target} exists; pass --force to replace it"
    assert target.read_text() == "the user's file"
    rc, _, err = run(*args, "--force")
    assert rc == 0, err
    assert target.read_text() != "the user's file"


def test_verify_report_takes_the_lock_of_verify_all(tmp_path):
    (tmp_path / "paper_checks.json").write_text((ROOT / "paper_checks.json").read_text())
    with locked(tmp_path):
        rc, _, err = run("report", "--report", str(tmp_path))
    assert rc == 2 and "another verify all is running" in one_line(err)
    assert not (tmp_path / "paper_checks.md").exists()
    rc, _, err = run("report", "--report", str(tmp_path))
    assert rc == 0 and (tmp_path / "paper_checks.md").exists()


def test_made_folders_follow_the_umask(tmp_path):
    old = os.umask(0o027)
    try:
        folder = make_folder(tmp_path, "x.")
    finally:
        os.umask(old)
    assert stat.S_IMODE(folder.stat().st_mode) == 0o750


def test_a_new_file_is_placed_without_hard_links_too(tmp_path, monkeypatch):
    """Where the file system has no hard links (os.link fails), a new file is still written,
    and an existing one still kept."""
    monkeypatch.setattr(files_module.os, "link", _refuse(errno.EPERM))
    target = tmp_path / "new.json"
    files_module.write_json_atomic(target, {"a": 1})
    assert json.loads(target.read_text()) == {"a": 1}
    with pytest.raises(FileExistsError):
        files_module.write_json_atomic(target, {"a": 2})
    assert json.loads(target.read_text()) == {"a": 1}
    _no_temporary_left(tmp_path)
