"""The errors and the warning of wingss (layer 1, no imports: ``import wingss`` stays light).

:mod:`wingss._validate` and :mod:`wingss._limits` re-export them where they are raised.
"""

from __future__ import annotations

__all__ = ["WingssError", "WingssValueError", "WingssTypeError", "WingssLimitError",
           "WingssWarning"]


class WingssError(Exception):
    """Base class of every error raised by wingss on bad input."""


class WingssValueError(WingssError, ValueError):
    """A value has the right type but is out of the allowed range."""


class WingssTypeError(WingssError, TypeError):
    """A value has a type that wingss cannot use."""


class WingssLimitError(WingssValueError, MemoryError):
    """A size needs more memory or time than this machine's limit (also a MemoryError)."""


class WingssWarning(UserWarning):
    """A result is computed but may not be what the user wants (e.g. round-off)."""
