"""Whether another installed distribution provides the toolkit's import names.

The toolkit's import names, ``verify`` and ``algorithms``, are required by its layout but
are also used by unrelated projects on the package index. pip installs files of two
distributions into one folder without a word, so the second overwrites the first's files
of that name. pip builds a wheel in an isolated environment, which cannot see the target
environment, so an install cannot refuse; ``verify all`` looks each time it starts and
says so in one line.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from importlib.metadata import packages_distributions

from verify.version import DISTRIBUTION

__all__ = ["IMPORT_NAMES", "name_clashes"]

IMPORT_NAMES = ("verify", "algorithms")


def name_clashes(
    providers: Callable[[], Mapping[str, Sequence[str]]] = packages_distributions,
) -> list[str]:
    """One message per import name that another installed distribution also provides."""
    found = providers()
    out = []
    for name in IMPORT_NAMES:
        others = sorted({d for d in found.get(name, ()) if d.lower().replace("_", "-") != DISTRIBUTION})
        if others:
            out.append(
                f"the import name {name!r} is also provided by {', '.join(others)}: the two overwrite each "
                f"other's files; install {DISTRIBUTION} into its own virtual environment (README)"
            )
    return out
