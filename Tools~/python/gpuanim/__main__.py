"""gpuanim-check: decode baked bundles and compare them with their reference frames.

Usage examples::

    gpuanim-check out/Fox                  # one table per bundle
    gpuanim-check out/Fox out/greenman     # several bundles
    gpuanim-check out/Fox/manifest.json    # the manifest works as well
    gpuanim-check out/Fox --json > r.json  # one JSON document instead
    python -m gpuanim out/Fox              # without the installed script

Exit status: 0 every clip of every bundle is within its quantization bound,
1 some clip is not, 2 a bundle cannot be used (its problem is printed as one
line on stderr) or the command line is wrong.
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
                        help="bundle folder (or its manifest.json)")
    parser.add_argument("--json", action="store_true",
                        help="print one JSON document instead of tables")
    return parser


def main(argv=None) -> int:
    args = build_parser().parse_args(argv)
    # Heavy imports (numpy, Pillow, trimesh) only once the arguments are good.
    from . import __version__
    from .check import check_bundle
    from .errors import BundleError
    from .report import format_table, report_dict

    status, results = EXIT_PASS, []
    for bundle in args.bundles:
        try:
            report = check_bundle(bundle)
        except BundleError as e:
            print(f"gpuanim-check: error: {e}", file=sys.stderr)
            results.append({"path": bundle, "error": str(e)})
            status = EXIT_UNUSABLE
            continue
        if not report.passed and status == EXIT_PASS:
            status = EXIT_FAIL
        results.append(report_dict(report))
        if not args.json:
            print(format_table(report))
            print()
    if args.json:
        document = {"tool": "gpuanim-check", "version": __version__,
                    "passed": status == EXIT_PASS, "bundles": results}
        print(json.dumps(document, indent=1))
    return status


if __name__ == "__main__":
    sys.exit(main())
