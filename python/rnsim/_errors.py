"""The exceptions of rnsim (raised from the C++ library's errors)."""
import re

__all__ = ["Error", "PlanError", "ModelError", "SimulationError", "OutputError"]


class Error(Exception):
    """Base class of every rnsim error."""


class PlanError(Error):
    """Invalid plan or sweep input, with where it is: .file, .line, .column (None when the
    message has no location) and .key (e.g. 'phases[0].duration'), as the CLI prints them
    ("FILE:LINE:COL: KEY: what is wrong")."""

    _where = re.compile(r"^(?P<file>.+?):(?P<line>\d+)(?::(?P<column>\d+))?: (?:(?P<key>[\w.\[\]]+(?: / [\w.\[\]]+)?|\(top level\)): )?")

    def __init__(self, message):
        super().__init__(message)
        self.file = self.line = self.column = self.key = None
        m = self._where.match(message)
        if m:
            self.file = m.group("file")
            self.line = int(m.group("line"))
            self.column = int(m.group("column")) if m.group("column") else None
            self.key = m.group("key")
        elif ": " in message:
            self.file = message.split(": ", 1)[0]


class ModelError(Error):
    """A robot rnsim cannot use (URDF problems, invalid model built in code)."""


class SimulationError(Error):
    """The simulation failed: CVODE gave up, or a controller could not act."""


class OutputError(Error):
    """An output file could not be written (nothing was replaced)."""
