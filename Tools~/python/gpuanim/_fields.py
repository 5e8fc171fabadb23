"""Typed access to JSON fields, raising BundleError with the field's path."""

import math
from pathlib import Path
from typing import Any, List, Tuple

import numpy as np

from .errors import BundleError


class Fields:
    """Reads fields of one JSON object and reports problems against a file.

    Parameters
    ----------
    path : Path
        The JSON file, named in every error.
    obj : dict
        The object to read.
    where : str
        Its location in the document, e.g. ``"clips[2]"``; empty at the top.
    """

    def __init__(self, path: Path, obj: Any, where: str = ""):
        self.path = path
        self.where = where
        if not isinstance(obj, dict):
            raise self.error(f"{where or 'the document'} must be a JSON object, "
                             f"not {_kind(obj)}")
        self.obj = obj

    def error(self, message: str) -> BundleError:
        return BundleError(self.path, message)

    def name(self, key: str) -> str:
        return f"{self.where}.{key}" if self.where else key

    def get(self, key: str) -> Any:
        if key not in self.obj:
            raise self.error(f"missing field \"{self.name(key)}\"; "
                             "add it (see Documentation~/bundle-format.md)")
        return self.obj[key]

    def string(self, key: str) -> str:
        value = self.get(key)
        if not isinstance(value, str) or not value:
            raise self.mistyped(key, value, "a non-empty string")
        return value

    def boolean(self, key: str) -> bool:
        value = self.get(key)
        if not isinstance(value, bool):
            raise self.mistyped(key, value, "true or false")
        return value

    def integer(self, key: str, minimum: int = 0, maximum: int = None) -> int:
        value = self.get(key)
        # bool is a subclass of int in Python; JSON true is not a count.
        if not isinstance(value, int) or isinstance(value, bool):
            raise self.mistyped(key, value, "an integer")
        if value < minimum or (maximum is not None and value > maximum):
            limit = f"{minimum}..{maximum}" if maximum is not None else f">= {minimum}"
            raise self.error(f"\"{self.name(key)}\" is {value}; it must be {limit}")
        return value

    def number(self, key: str, positive: bool = False) -> float:
        value = _finite(self.get(key))
        if value is None:
            raise self.mistyped(key, self.obj[key], "a finite number")
        if positive and value <= 0:
            raise self.error(f"\"{self.name(key)}\" is {value}; it must be > 0")
        return value

    def vector3(self, key: str) -> Tuple[float, float, float]:
        """Three numbers written from float32 values, rounded back to float32."""
        value = self.get(key)
        if not isinstance(value, list) or len(value) != 3:
            raise self.mistyped(key, value, "an array of 3 numbers")
        numbers = [_finite(v) for v in value]
        if any(n is None for n in numbers):
            raise self.mistyped(key, value, "an array of 3 finite numbers")
        # The baker writes float32 values as their shortest round-trip text.
        return tuple(float(np.float32(n)) for n in numbers)

    def array(self, key: str) -> List[Any]:
        value = self.get(key)
        if not isinstance(value, list) or not value:
            raise self.mistyped(key, value, "a non-empty array")
        return value

    def child(self, key: str) -> "Fields":
        return Fields(self.path, self.get(key), self.name(key))

    def mistyped(self, key: str, value: Any, expected: str) -> BundleError:
        return self.error(f"\"{self.name(key)}\" is {_kind(value)}; it must be {expected}")


def _finite(value: Any):
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        return None
    value = float(value)
    return value if math.isfinite(value) else None


def _kind(value: Any) -> str:
    if value is None:
        return "null"
    if isinstance(value, bool):
        return "a boolean"
    if isinstance(value, (int, float)):
        return f"the number {value}"
    if isinstance(value, str):
        return f"the string {value!r}"
    if isinstance(value, list):
        return f"an array of {len(value)}"
    return "an object"
