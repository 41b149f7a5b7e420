"""Checkpoints of a split search: which tasks are done, with their findings and stats.

The file is JSON, written atomically (a temporary file, then a rename) after tasks
complete and when the search is interrupted, so it is never half-written. Reading it back
for ``--resume`` treats it as input: it goes through the strict JSON reader (size limit,
no duplicate keys, no NaN, no floats), must describe the same search, may only name tasks
of that search, and every finding in it must decode as a trace.
"""

from __future__ import annotations

import hashlib
import json
import os
from pathlib import Path
from typing import Any

from verify.errors import CheckpointError, FileWriteError, ToolkitError
from verify.files import write_json_atomic
from verify.model.trace_reader import decode_trace, load_json
from verify.scale.tasks import TaskResult

__all__ = ["FORMAT", "checkpoint_path", "read_checkpoint", "validate_result", "write_checkpoint"]

FORMAT = "defected-view-search-checkpoint"
VERSION = 1
MAX_FINDINGS_PER_TASK = 100
MAX_STAT = 10**15
STAT_KEYS = {
    "runs",
    "steps",
    "gathered_runs",
    "complete",
    "rounds_applied",
    "canonical_states",
    "exhausted",
    # the states that met the claim's premise, and the states it was asked of (verify/claims/premises.py)
    "premise_states",
    "states",
    "premise_met",
}


def signature_digest(signature: dict[str, Any]) -> str:
    return hashlib.sha256(json.dumps(signature, sort_keys=True).encode()).hexdigest()[:12]


def checkpoint_path(folder: str | os.PathLike[str], signature: dict[str, Any]) -> Path:
    """The default place: the findings folder, named by a hash of the search's description
    (not ``*.json``, so it is never taken for a counterexample file)."""
    return Path(folder) / f".verify-search-{signature_digest(signature)}.checkpoint"


def write_checkpoint(path: str | os.PathLike[str], signature: dict[str, Any], done: dict[str, TaskResult]) -> None:
    data = {
        "format": FORMAT,
        "version": VERSION,
        "search": signature,
        "done": [done[k] for k in sorted(done)],
    }
    try:
        Path(path).parent.mkdir(parents=True, exist_ok=True)
    except OSError as e:
        raise FileWriteError(path, e) from None
    write_json_atomic(path, data, overwrite=True)  # FileWriteError (a full disk, ...) names the file


def validate_result(res: Any, task_ids: set[str], where: str = "result") -> TaskResult:
    """A task result of this search, checked field by field (findings must decode)."""
    if not isinstance(res, dict) or set(res) != {"id", "findings", "stats"}:
        raise CheckpointError(f"{where}: expected an object with exactly id, findings, stats")
    if not isinstance(res["id"], str) or res["id"] not in task_ids:
        raise CheckpointError(f"{where}.id: not a task of this search: {str(res['id'])[:80]!r}")
    findings = res["findings"]
    if not isinstance(findings, list) or len(findings) > MAX_FINDINGS_PER_TASK:
        raise CheckpointError(f"{where}.findings: expected a list of at most {MAX_FINDINGS_PER_TASK} traces")
    for i, f in enumerate(findings):
        try:
            decode_trace(f)
        except ToolkitError as e:
            raise CheckpointError(f"{where}.findings[{i}]: {e}") from None
    stats = res["stats"]
    if not isinstance(stats, dict) or "complete" not in stats:
        raise CheckpointError(f"{where}.stats: expected an object with a 'complete' count")
    for k, v in stats.items():
        if k not in STAT_KEYS:
            raise CheckpointError(f"{where}.stats: unknown field {k!r}")
        if type(v) is not int or not 0 <= v <= MAX_STAT:
            raise CheckpointError(f"{where}.stats.{k}: expected an integer in 0..{MAX_STAT}")
    return res


def read_checkpoint(
    path: str | os.PathLike[str], signature: dict[str, Any], task_ids: set[str]
) -> dict[str, TaskResult]:
    """The completed tasks recorded in ``path``, for the search described by ``signature``."""
    try:
        data = load_json(path)
    except ToolkitError as e:
        raise CheckpointError(f"checkpoint {path}: {e}") from None
    if not isinstance(data, dict) or data.get("format") != FORMAT:
        raise CheckpointError(f'checkpoint {path}: expected "format": "{FORMAT}"')
    if set(data) != {"format", "version", "search", "done"}:
        raise CheckpointError(f"checkpoint {path}: expected exactly the fields format, version, search, done")
    if type(data["version"]) is not int or data["version"] != VERSION:
        raise CheckpointError(f"checkpoint {path}: unsupported version {data['version']!r}")
    if data["search"] != signature:
        raise CheckpointError(
            f"checkpoint {path} is of another search (other claims, method, seed, model or budget); "
            "run the same command to resume it"
        )
    if not isinstance(data["done"], list):
        raise CheckpointError(f"checkpoint {path}: done: expected a list")
    out: dict[str, TaskResult] = {}
    for i, res in enumerate(data["done"]):
        r = validate_result(res, task_ids, f"checkpoint {path}: done[{i}]")
        if r["id"] in out:
            raise CheckpointError(f"checkpoint {path}: done[{i}]: task {r['id']} listed twice")
        out[r["id"]] = r
    return out
