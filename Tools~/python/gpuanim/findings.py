"""What a spec rule found: a failure (the bundle breaks the spec) or a note."""

from dataclasses import dataclass
from pathlib import Path

FAIL, NOTE = "fail", "note"


@dataclass(frozen=True)
class Finding:
    """One result of a spec rule that is not a plain pass.

    Attributes
    ----------
    rule : str
        The rule's id, a key of `gpuanim.rules.RULES` (``"bounds"``, ...).
    severity : str
        ``"fail"``: the bundle breaks the spec and the check fails (exit 1);
        ``"note"``: worth knowing, the check still passes.
    path : Path
        The file at fault (the manifest, a map file, a reference folder).
    message : str
        What was found, with the numbers, and what to do.
    """

    rule: str
    severity: str
    path: Path
    message: str

    @property
    def failed(self) -> bool:
        return self.severity == FAIL
