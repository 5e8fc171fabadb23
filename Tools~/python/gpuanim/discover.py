"""Which bundles a command-line argument names."""

import os
from pathlib import Path
from typing import List, Union

from .errors import BundleError


def find_bundles(argument: Union[str, Path]) -> List[Path]:
    """The bundles an argument names, in sorted path order.

    A bundle folder (one with manifest.json) or a manifest file is one bundle.
    Any other folder is searched recursively for bundle folders; the search
    does not go into a bundle (its reference frames are not bundles) nor into
    hidden folders (``.git``, ...), and does not follow links to folders. A
    path that does not exist is returned as it is: checking it reports it.

    Raises
    ------
    BundleError
        A folder holds no bundle at any depth.
    """
    path = Path(argument)
    # A manifest.json that is not a file (a folder) is the bundle's to report.
    if not path.is_dir() or os.path.lexists(path / "manifest.json"):
        return [path]
    found = []
    for folder, subfolders, files in os.walk(path):
        if "manifest.json" in files:
            found.append(Path(folder))
            subfolders[:] = []
            continue
        subfolders[:] = sorted(s for s in subfolders if not s.startswith("."))
    if not found:
        raise BundleError(path / "manifest.json", "no manifest.json here, nor in any folder "
                                                  "below; pass a bundle folder or a folder of "
                                                  "bundles")
    return sorted(found)
