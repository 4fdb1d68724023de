#!/usr/bin/env python3
"""Fails where the documentation or a header cites an issue by number.

"issue 5", "issue #5", "issues 5 and 6" mean nothing to a reader of the
repository: say what is meant instead ("the colour pipeline,
docs/COLOR-PIPELINE.md"). Checks docs/ (every file), README.md and every *.h
under runtime/, backends/, apps/ and tests/. The match is case-insensitive and
may run across a line break and a comment's leading "//" or "*".

Usage: check-no-issue-numbers.py [SOURCE_DIR]   (default: this script's ../)
Exit status: 0 when nothing is found, 1 when something is, 2 on a bad argument.
"""
import pathlib
import re
import sys

# "issue" or "issues", then spaces, line breaks, comment markers or "#", then a digit.
PATTERN = re.compile(r"\bissues?[\s/*#]*\d+", re.IGNORECASE)
HEADER_ROOTS = ("runtime", "backends", "apps", "tests")


def files_to_check(root):
    docs = root / "docs"
    if docs.is_dir():
        yield from sorted(p for p in docs.rglob("*") if p.is_file())
    readme = root / "README.md"
    if readme.is_file():
        yield readme
    for name in HEADER_ROOTS:
        folder = root / name
        if folder.is_dir():
            yield from sorted(p for p in folder.rglob("*.h") if p.is_file())


def main(argv):
    if len(argv) > 2:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    root = pathlib.Path(argv[1] if len(argv) == 2 else pathlib.Path(__file__).resolve().parent.parent)
    if not (root / "runtime").is_dir():
        print(f"{root}: not a facet source tree (no runtime/)", file=sys.stderr)
        return 2
    found = 0
    checked = 0
    for path in files_to_check(root):
        try:
            text = path.read_text(encoding="utf-8")
        except UnicodeDecodeError:
            continue  # a binary file under docs/ (an image) holds no prose
        checked += 1
        for match in PATTERN.finditer(text):
            line = text.count("\n", 0, match.start()) + 1
            snippet = " ".join(match.group(0).split())
            print(f"{path.relative_to(root)}:{line}: cites an issue by number (\"{snippet}\"): "
                  "say what is meant instead")
            found += 1
    if found:
        print(f"{found} issue number(s) in {checked} files checked", file=sys.stderr)
        return 1
    print(f"no issue numbers in {checked} files")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
