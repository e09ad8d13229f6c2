"""The command line every README test takes: --root SOURCE_DIR --ascent ASCENT_BINARY."""

import argparse
import os


def root_and_ascent(doc):
    """(the source folder, the ascent binary as an absolute path, or None when it cannot run);
    `doc` is the calling script's docstring, whose first paragraph is its --help."""
    parser = argparse.ArgumentParser(description=doc.split("\n\n")[0])
    parser.add_argument("--root", required=True, help="the source folder")
    parser.add_argument("--ascent", required=True, help="the ascent binary")
    args = parser.parse_args()
    ascent = os.path.abspath(args.ascent)
    if not os.access(ascent, os.X_OK):
        print(f"FAIL --ascent {args.ascent}: not an executable file")
        return args.root, None
    return args.root, ascent
