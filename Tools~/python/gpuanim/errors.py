"""The one exception the checker raises for input it cannot use."""

from pathlib import Path
from typing import Optional, Union


class BundleError(Exception):
    """A bundle file is missing, malformed or inconsistent with its manifest.

    ``str(error)`` is the one line the command prints after ``error:``:
    ``FILE: MESSAGE``, or ``FILE:LINE: MESSAGE`` for a fault on one line of a
    text file (an OBJ frame).

    Parameters
    ----------
    path : str or Path
        The file (or folder) at fault.
    message : str
        What is wrong with it and what to do about it.
    line : int, optional
        The 1-based line of the file at fault.
    """

    def __init__(self, path: Union[str, Path], message: str, line: Optional[int] = None):
        where = f"{path}:{line}" if line is not None else f"{path}"
        super().__init__(f"{where}: {message}")
        self.path = Path(path)
        self.message = message
        self.line = line
