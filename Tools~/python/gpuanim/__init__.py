"""Verification tool for GPU Anim Baker bundles.

Import is light: the numpy/Pillow/trimesh modules load on first use of
``check_bundle`` or ``load_manifest``.
"""

__version__ = "0.1.0"

from .errors import BundleError

__all__ = ["BundleError", "check_bundle", "load_manifest", "__version__"]


def __getattr__(name):
    # Lazy re-exports (PEP 562), so `import gpuanim` does not pull in numpy.
    if name == "check_bundle":
        from .check import check_bundle
        return check_bundle
    if name == "load_manifest":
        from .manifest import load_manifest
        return load_manifest
    raise AttributeError(f"module 'gpuanim' has no attribute {name!r}")
