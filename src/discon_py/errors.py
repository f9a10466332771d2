"""Errors raised by discon_py outside the per-step law."""
from __future__ import annotations


class ParameterError(ValueError):
    """Bad input in a parameter or data file.

    The message names the file, the key, what was expected and what was found,
    for example ``params/x.yaml: controller.schedule.kp: expected a list of
    finite numbers, found 'abc'``.
    """

    def __init__(self, source: str, key: str, expected: str, found: object, detail: str = ""):
        self.source, self.key, self.expected, self.found, self.detail = source, key, expected, found, detail
        found_text = found if isinstance(found, str) and found.startswith(("missing", "unknown", "a ")) else repr(found)
        msg = f"{source}: {key}: expected {expected}, found {found_text}"
        if detail:
            msg += f" ({detail})"
        super().__init__(msg)


def read_text(path, what: str, errors: str = "strict") -> str:
    """The text of the input file ``path``; if it cannot be read, a
    :class:`ParameterError` naming the file: "expected a readable <what>"."""
    from pathlib import Path
    try:
        return Path(path).read_text(errors=errors)
    except OSError as e:
        raise ParameterError(str(path), "<file>", f"a readable {what}", e.strerror or str(e)) from None


class TuningError(ValueError):
    """The tuning inputs cannot produce a valid controller (the message says why)."""


class StudyError(ValueError):
    """A study that cannot be run as asked (the message says why and what to change)."""
