"""The error hierarchy shared by the whole toolkit.

Every error the toolkit raises on purpose derives from :class:`ToolkitError`, so a
command-line front end can catch one class and print one line.
"""

from __future__ import annotations

__all__ = [
    "ExactnessError",
    "FieldError",
    "FieldSizeError",
    "GeometryError",
    "NumberFormatError",
    "SettingError",
    "ToolkitError",
]


class ToolkitError(Exception):
    """Root of every error raised on purpose by ``algorithms`` and ``verify``."""


class SettingError(ToolkitError, ImportError):
    """An environment variable of the toolkit (``VERIFY_KERNEL``) asks for what cannot be
    had; raised while the toolkit is imported, so it is also an ImportError."""


class NumberFormatError(ToolkitError, ValueError):
    """A text number is outside the accepted grammar, or too long."""


class ExactnessError(ToolkitError, TypeError):
    """A value that is not exact (a float, say) reached an exact computation."""


class FieldError(ToolkitError, ValueError):
    """A number field cannot be made or used as asked: a reducible minimal polynomial, an
    interval that isolates no root or several, a size past the documented limits, or two
    numbers of fields that cannot be combined."""


class FieldSizeError(FieldError):
    """A field would pass a documented size limit (degree, dimension of a compositum): a
    search can treat it as a branch it does not follow, not as a fault."""


class GeometryError(ToolkitError, ValueError):
    """A geometric construction was asked of degenerate input (e.g. two equal points)."""
