"""The one exception the checker raises for input it cannot use."""

from pathlib import Path
from typing import Union


class BundleError(Exception):
    """A bundle file is missing, malformed or inconsistent with its manifest.

    Parameters
    ----------
    path : str or Path
        The file (or folder) at fault.
    message : str
        What is wrong with it and what to do about it.
    """

    def __init__(self, path: Union[str, Path], message: str):
        super().__init__(f"{path}: {message}")
        self.path = Path(path)
        self.message = message
