"""Files written atomically (a temporary file renamed into place) and JSON laid out for reading.

Every file the toolkit writes goes through :func:`write_atomic`: an interrupted run leaves
either the old file or the new one, never half of one, and never replaces a user's file
unless asked to.
"""

from __future__ import annotations

import contextlib
import json
import os
import tempfile
from collections.abc import Callable
from pathlib import Path
from typing import Any, BinaryIO

from verify.errors import FileWriteError


def _flat(v: Any) -> bool:
    """A value printed on one line: a scalar, or a list/object of scalars and such lists."""
    if isinstance(v, list):
        return all(not isinstance(x, (list, dict)) or (isinstance(x, list) and _flat(x)) for x in v)
    if isinstance(v, dict):
        return all(not isinstance(x, dict) and _flat(x) for x in v.values())
    return True


def dumps(data: Any, indent: str = "") -> str:
    """JSON text with short lists and moves on one line, the rest one item per line."""
    # ASCII only: \u escapes keep any string (even a lone surrogate) writable as UTF-8.
    one_line = json.dumps(data)
    if (
        _flat(data)
        and (not isinstance(data, dict) or indent)
        and len(one_line) <= 100
        or not isinstance(data, (list, dict))
    ):
        return one_line
    inner = indent + " "
    if isinstance(data, list):
        items = [inner + dumps(x, inner) for x in data]
        return "[\n" + ",\n".join(items) + "\n" + indent + "]" if items else "[]"
    if isinstance(data, dict):
        items = [f"{inner}{json.dumps(k)}: {dumps(v, inner)}" for k, v in data.items()]
        return "{\n" + ",\n".join(items) + "\n" + indent + "}" if items else "{}"
    return one_line


def _umask() -> int:
    mask = os.umask(0o022)
    os.umask(mask)
    return mask


def write_atomic(path: str | os.PathLike[str], write: Callable[[BinaryIO], object], overwrite: bool = True) -> None:
    """Write a file atomically: ``write`` fills a temporary file in the same folder, which
    is flushed to disk and then renamed onto ``path``; the file gets the usual permissions
    (the umask's), not the temporary file's private ones. Without ``overwrite``, an
    existing file is never replaced (FileExistsError).

    A write the system refuses (a full disk, a file size limit, a read-only or forbidden
    folder) raises :class:`~verify.errors.FileWriteError`, naming ``path`` and the reason;
    the temporary file is removed and a file already at ``path`` is left as it was."""
    p = Path(path)
    try:
        fd, tmp = tempfile.mkstemp(prefix=f".{p.name}.", suffix=".tmp", dir=p.parent or ".")
    except OSError as e:
        raise FileWriteError(p, e) from None
    try:
        os.chmod(tmp, 0o666 & ~_umask())
        with os.fdopen(fd, "wb") as fh:
            write(fh)
            fh.flush()
            os.fsync(fh.fileno())
        if overwrite:
            os.replace(tmp, p)
        else:
            _place_new(tmp, p)
    except BaseException as e:
        with contextlib.suppress(OSError):
            os.unlink(tmp)
        if isinstance(e, OSError) and not isinstance(e, (FileExistsError, FileWriteError)):
            raise FileWriteError(p, e) from None
        raise


def _place_new(tmp: str, p: Path) -> None:
    """Rename ``tmp`` to ``p`` only if ``p`` does not exist (FileExistsError otherwise)."""
    try:
        os.link(tmp, p)  # fails if p exists; never clobbers a user's file
    except FileExistsError:
        raise
    except OSError:  # a file system without hard links: reserve the name, then fill it
        os.close(os.open(p, os.O_CREAT | os.O_EXCL | os.O_WRONLY, 0o600))  # FileExistsError if p exists
        try:
            os.replace(tmp, p)
        except BaseException:
            with contextlib.suppress(OSError):
                os.unlink(p)
            raise
        return
    os.unlink(tmp)


def write_json_atomic(path: str | os.PathLike[str], data: Any, overwrite: bool = False) -> None:
    """Write JSON to ``path`` atomically (:func:`write_atomic`); without ``overwrite`` an
    existing file is never replaced (FileExistsError)."""
    text = (dumps(data) + "\n").encode("utf-8")
    write_atomic(path, lambda fh: fh.write(text), overwrite)


def trace_files(folder: str | os.PathLike[str]) -> list[Path]:
    """The trace files of a folder: its ``*.json`` files, sorted, without hidden ones (the
    toolkit's own bookkeeping files start with a dot)."""
    return sorted(p for p in Path(folder).glob("*.json") if not p.name.startswith("."))
