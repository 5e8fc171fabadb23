"""gpuanim-check: check baked bundles against the spec and their reference frames.

Checks the manifest (types, sizes, layout, sampler params, bounds), the maps
(size, channels, bit depth, colour chunks, padding) and every clip's decoded
frames against its reference frames, and its decoded normals by angle where the
bundle stores normals; names the likely cause of a failure.

Usage examples::

    gpuanim-check out/Fox                  # one table per bundle, then a summary line
    gpuanim-check out/Fox out/greenman     # several bundles
    gpuanim-check out/                     # every bundle in out/, at any depth
    gpuanim-check out/ --quiet             # one line per passing bundle
    gpuanim-check out/Fox/manifest.json    # the manifest works as well
    gpuanim-check out/Fox --json > r.json  # one JSON document instead
    gpuanim-check out/ --report report/    # pictures and report/index.html (and, for a
                                           # bundle with normals, lit.png: the model lit
                                           # from its decoded normals)
    python -m gpuanim out/Fox              # without the installed script

Exit status: 0 every bundle passes, 1 some bundle fails a check, 2 some input
cannot be used (one line on stderr naming the file), the report cannot be
written, or the command line is wrong. GPUANIM_DEBUG=1 shows the traceback of
an unexpected error instead of its one line.
"""

import argparse
import json
import os
import sys

EXIT_PASS, EXIT_FAIL, EXIT_UNUSABLE = 0, 1, 2


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="gpuanim-check", description=__doc__,
        formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("bundles", metavar="BUNDLE", nargs="+",
                        help="bundle folder, its manifest.json, or a folder of bundles")
    parser.add_argument("--json", action="store_true",
                        help="print one JSON document instead of tables")
    parser.add_argument("--report", metavar="DIR",
                        help="write pictures per bundle (with lit.png, the model lit from its "
                             "decoded normals, for bundles with normals) and DIR/index.html")
    parser.add_argument("-q", "--quiet", action="store_true",
                        help="one line for each passing bundle (tables for the others)")
    return parser


def main(argv=None) -> int:
    args = build_parser().parse_args(argv)
    try:
        return _run(args)
    except KeyboardInterrupt:
        print("gpuanim-check: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:
        # The reader of stdout went away (`| head`): nothing more to say to it.
        _silence_stdout()
        return EXIT_UNUSABLE
    except Exception as e:  # a last resort: every bundle is guarded on its own
        if _debug():
            raise
        _error(f"{' '.join(args.bundles)}: {_what_happened(e)}")
        return EXIT_UNUSABLE


def _run(args) -> int:
    # Heavy imports (numpy, Pillow) only once the arguments are good.
    from pathlib import Path

    from . import __version__
    from .discover import find_bundles
    from .errors import BundleError

    results, used = [], set()
    report_root = Path(args.report) if args.report else None
    report_error = None  # the first error writing the report; later pictures are skipped
    if report_root is not None:
        from .reportdir import check_report_folder
        refused = check_report_folder(report_root)
        if refused is not None:
            _error(str(refused))
            return EXIT_UNUSABLE
        try:
            report_root.mkdir(parents=True, exist_ok=True)
        except OSError as e:
            _error(f"{report_root}: cannot write the report here ({e.strerror or e})")
            return EXIT_UNUSABLE

    def unusable(path, error: BundleError):
        _error(str(error))
        results.append({"path": str(path), "status": "unusable", "error": _one_line(error),
                        "file": str(error.path)})

    for argument in args.bundles:
        try:
            bundles = find_bundles(argument)
        except BundleError as e:
            unusable(argument, e)
            continue
        except Exception as e:
            if _debug():
                raise
            unusable(argument, _unexpected(argument, e))
            continue
        for bundle in bundles:
            try:
                result, report, text = _check(bundle, args)
            except BundleError as e:
                unusable(bundle, e)
                continue
            except Exception as e:  # a bug, memory, a disk: this bundle is unusable
                if _debug():
                    raise
                unusable(bundle, _unexpected(bundle, e))
                continue
            if report_root is not None and report_error is None:
                try:
                    result["pictures"] = _pictures(report, report_root, used)
                except Exception as e:
                    if _debug():
                        raise
                    report_error = _report_failed(report_root, e)
            del report  # before the next bundle is loaded: one bundle's arrays at a time
            results.append(result)
            if text is not None:
                print(text)

    counts = {s: sum(r["status"] == s for r in results) for s in ("passed", "failed", "unusable")}
    summary = (f"{len(results)} bundle{'' if len(results) == 1 else 's'}: "
               f"{counts['passed']} passed, {counts['failed']} failed, "
               f"{counts['unusable']} unusable")
    index = None
    if report_root is not None:
        from .reportdir import write_index
        try:
            index = write_index(report_root, results, summary)
        except Exception as e:
            if _debug():
                raise
            error = _report_failed(report_root / "index.html", e, quiet=report_error is not None)
            report_error = report_error or error
    if args.json:
        document = {"tool": "gpuanim-check", "version": __version__,
                    "passed": counts["passed"] == len(results) and report_error is None,
                    "summary": counts, "bundles": results}
        if report_error is not None:
            document["reportError"] = report_error
        print(json.dumps(document, indent=1))
    else:
        if index is not None and report_error is None:
            print(f"report: {index}")
        print(summary + ("; the report could not be written" if report_error else ""))
    if counts["unusable"] or report_error is not None:
        return EXIT_UNUSABLE
    return EXIT_FAIL if counts["failed"] else EXIT_PASS


def _check(bundle, args):
    """(result dict, report, text to print or None) of one bundle."""
    from .check import check_bundle
    from .report import format_table, report_dict

    report = check_bundle(bundle)
    result = report_dict(report)
    if args.json:
        text = None
    elif args.quiet and report.passed:
        text = f"PASS {report.manifest.name} ({report.path})"
    else:
        text = format_table(report) + "\n"
    return result, report, text


def _debug() -> bool:
    """GPUANIM_DEBUG=1: let an unexpected error raise, with its traceback."""
    return os.environ.get("GPUANIM_DEBUG", "") not in ("", "0")


def _one_line(text) -> str:
    return " ".join(str(text).split("\n")).replace("\r", " ")


def _error(line: str) -> None:
    print(f"gpuanim-check: error: {_one_line(line)}", file=sys.stderr)


def _what_happened(e: BaseException) -> str:
    """What an unexpected exception means, and what to do: one sentence."""
    if isinstance(e, MemoryError):
        return ("ran out of memory; close other programs, or check the bundles one at a "
                "time on a machine with more memory")
    if isinstance(e, RecursionError):
        return "nested too deeply to check (RecursionError); re-export the bundle"
    if isinstance(e, OSError):
        return (f"cannot read or write a file ({e.strerror or e}); check the files' "
                "permissions and the disk")
    text = str(e)
    if len(text) > 200:
        text = text[:200] + "..."
    return (f"the check stopped on an unexpected error ({type(e).__name__}: {text}); this is "
            "a bug in gpuanim-check: please report it with the bundle (GPUANIM_DEBUG=1 shows "
            "the traceback)")


def _unexpected(path, e: Exception):
    """A BundleError for an exception that escaped the checks of one bundle."""
    from .errors import BundleError

    if isinstance(e, OSError) and e.filename:
        return BundleError(e.filename, _what_happened(e))
    return BundleError(path, _what_happened(e))


def _report_failed(path, e: Exception, quiet: bool = False) -> str:
    """Print (unless quiet) and return the one line for an error writing the report."""
    if isinstance(e, OSError):
        where = e.filename or path
        line = (f"{where}: cannot write the report ({e.strerror or e}); free some disk space "
                "or choose another --report folder (the check itself went on)")
    else:
        line = f"{path}: the report could not be drawn: {_what_happened(e)}"
    if not quiet:
        _error(line)
    return _one_line(line)


def _silence_stdout() -> None:
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
    except (OSError, ValueError):
        pass


def _pictures(report, root, used):
    """Write one bundle's pictures; their paths relative to the report folder."""
    from .pictures import write_pictures
    from .reportdir import bundle_folder

    folder = bundle_folder(root, report.path, used)
    return [p.relative_to(root).as_posix() for p in write_pictures(report, folder)]


if __name__ == "__main__":
    sys.exit(main())
