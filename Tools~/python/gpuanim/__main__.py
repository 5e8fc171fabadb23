"""gpuanim-check: check baked bundles against the spec and their reference frames.

Checks the manifest (types, sizes, layout, sampler params, bounds), the maps
(size, channels, bit depth, colour chunks, padding) and every clip's decoded
frames against its reference frames; names the likely cause of a failure.

Usage examples::

    gpuanim-check out/Fox                  # one table per bundle, then a summary line
    gpuanim-check out/Fox out/greenman     # several bundles
    gpuanim-check out/                     # every bundle in out/, at any depth
    gpuanim-check out/ --quiet             # one line per passing bundle
    gpuanim-check out/Fox/manifest.json    # the manifest works as well
    gpuanim-check out/Fox --json > r.json  # one JSON document instead
    gpuanim-check out/ --report report/    # pictures and report/index.html
    python -m gpuanim out/Fox              # without the installed script

Exit status: 0 every bundle passes, 1 some bundle fails a check, 2 some input
cannot be used (one line on stderr naming the file) or the command line is
wrong.
"""

import argparse
import json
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
                        help="write pictures per bundle and DIR/index.html")
    parser.add_argument("-q", "--quiet", action="store_true",
                        help="one line for each passing bundle (tables for the others)")
    return parser


def main(argv=None) -> int:
    args = build_parser().parse_args(argv)
    # Heavy imports (numpy, Pillow, trimesh) only once the arguments are good.
    from pathlib import Path

    from . import __version__
    from .check import check_bundle
    from .discover import find_bundles
    from .errors import BundleError
    from .report import format_table, report_dict

    results, used = [], set()
    report_root = Path(args.report) if args.report else None
    if report_root is not None:
        try:
            report_root.mkdir(parents=True, exist_ok=True)
        except OSError as e:
            print(f"gpuanim-check: error: {report_root}: cannot write the report here "
                  f"({e.strerror or e})", file=sys.stderr)
            return EXIT_UNUSABLE

    def unusable(path, error: BundleError):
        print(f"gpuanim-check: error: {error}", file=sys.stderr)
        results.append({"path": str(path), "status": "unusable", "error": str(error),
                        "file": str(error.path)})

    for argument in args.bundles:
        try:
            bundles = find_bundles(argument)
        except BundleError as e:
            unusable(argument, e)
            continue
        for bundle in bundles:
            try:
                report = check_bundle(bundle)
            except BundleError as e:
                unusable(bundle, e)
                continue
            result = report_dict(report)
            if report_root is not None:
                result["pictures"] = _pictures(report, report_root, used)
            results.append(result)
            if args.json:
                continue
            if args.quiet and report.passed:
                print(f"PASS {report.manifest.name} ({report.path})")
            else:
                print(format_table(report))
                print()

    counts = {s: sum(r["status"] == s for r in results) for s in ("passed", "failed", "unusable")}
    summary = (f"{len(results)} bundle{'' if len(results) == 1 else 's'}: "
               f"{counts['passed']} passed, {counts['failed']} failed, "
               f"{counts['unusable']} unusable")
    if report_root is not None:
        from .reportdir import write_index
        index = write_index(report_root, results, summary)
    if args.json:
        document = {"tool": "gpuanim-check", "version": __version__,
                    "passed": counts["passed"] == len(results), "summary": counts,
                    "bundles": results}
        print(json.dumps(document, indent=1))
    else:
        if report_root is not None:
            print(f"report: {index}")
        print(summary)
    if counts["unusable"]:
        return EXIT_UNUSABLE
    return EXIT_FAIL if counts["failed"] else EXIT_PASS


def _pictures(report, root, used):
    """Write one bundle's pictures; their paths relative to the report folder."""
    from .pictures import write_pictures
    from .reportdir import bundle_folder

    folder = bundle_folder(root, report.path, used)
    return [p.relative_to(root).as_posix() for p in write_pictures(report, folder)]


if __name__ == "__main__":
    sys.exit(main())
