#!/usr/bin/env python3
"""Finds mentions of repository files that name no file: stale paths after a file moved.

Usage: check_path_mentions.py SOURCE_DIR [--skip-file PATH ...]

A mention is a path with at least one folder and a source or text extension (`sim/mission.h`,
`core/io/input_file.h:12`, `riskplan/planners/planner.h`) in a comment of a C++, Python, shell or
CMake file, or anywhere in a Markdown file (links to web addresses are left out). It must name a
file or folder that exists:
  - a mention starting with a top-level folder (`planners/...`, after an optional `riskplan/`
    include prefix) relative to the source root, the mentioning file's folder or a folder above it;
  - a mention starting with another folder of the tree (`internal/x.h`, `plots/y.py`) relative to
    the mentioning file's folder, a folder above it, a top-level folder, or the `results/` folder
    beside the mentioning file or above it (a results page names a run's folder, whose copies
    scripts/results_page.sh keeps in `<page folder>/results/<run>/`).
Mentions starting with no folder of the tree (an output folder such as `out/summary.md`) and
mentions with a placeholder (`fuzz/NAME_fuzzer.cc`, `DIR/flight.log`) are not checked.
#include lines are not read: the compiler checks them.

Prints "file:line: mention" for each stale mention; exit 1 if there is any, 0 otherwise, 2 on
bad usage.
"""
import os
import re
import sys

EXTENSIONS = "h|cc|cpp|py|sh|cmake|md|txt|yaml|yml|json"
MENTION = re.compile(r"(?<![\w./~$-])((?:[A-Za-z0-9_.-]+/)+[A-Za-z0-9_-][A-Za-z0-9_.-]*"
                     r"\.(?:%s))(?![\w/])" % EXTENSIONS)
URL = re.compile(r"\w+://\S+")
# Upper-case words that stand for a name in examples ("NAME=MODULE: fuzz/NAME_fuzzer.cc").
PLACEHOLDER = re.compile(r"(?:^|[/_.-])(?:NAME|MODULE|DIR|OUT|PREFIX)(?:$|[/_.-])")
SKIPPED_FOLDERS = {".git", "corpus", "__pycache__", "node_modules"}
COMMENT = {".h": "//", ".cc": "//", ".cpp": "//", ".py": "#", ".sh": "#", ".cmake": "#"}


def skipped_folder(name):
    return name in SKIPPED_FOLDERS or name.startswith(".") or name.startswith("build")


def walk(root):
    for folder, subfolders, names in os.walk(root):
        # Build trees (a CMakeCache.txt) hold generated files, whatever their name.
        subfolders[:] = sorted(s for s in subfolders if not skipped_folder(s) and
                               not os.path.exists(os.path.join(folder, s, "CMakeCache.txt")))
        yield folder, subfolders, sorted(names)


def scanned_lines(path):
    """(line number, text) of what is read in a file: comments, or every line of Markdown."""
    name = os.path.basename(path)
    extension = os.path.splitext(name)[1]
    marker = "#" if name == "CMakeLists.txt" else COMMENT.get(extension)
    if extension != ".md" and marker is None:
        return
    with open(path, encoding="utf-8", errors="replace") as f:
        for number, line in enumerate(f, 1):
            if extension != ".md":
                if line.lstrip().startswith("#include"):
                    continue
                start = line.find(marker)
                if start < 0:
                    continue
                line = line[start:]
            yield number, URL.sub("", line)


def main(argv):
    if len(argv) < 2 or argv[1].startswith("-"):
        print(__doc__, file=sys.stderr)
        return 2
    root = os.path.abspath(argv[1])
    skip = set()
    rest = argv[2:]
    while rest:
        if rest[0] != "--skip-file" or len(rest) < 2:
            print(f"check_path_mentions.py: unknown argument '{rest[0]}'", file=sys.stderr)
            return 2
        skip.add(os.path.normpath(rest[1]))
        rest = rest[2:]
    if not os.path.isdir(root):
        print(f"check_path_mentions.py: {root} is not a folder", file=sys.stderr)
        return 2

    folders = set()
    for folder, subfolders, _ in walk(root):
        if folder == root:
            top = set(subfolders)
        folders.update(subfolders)

    stale = []
    for folder, _, names in walk(root):
        above = []
        f = folder
        while True:
            above.append(f)
            if f == root:
                break
            f = os.path.dirname(f)
        for name in names:
            path = os.path.join(folder, name)
            relative_path = os.path.relpath(path, root)
            if relative_path in skip:
                continue
            for number, text in scanned_lines(path):
                for match in MENTION.finditer(text):
                    mention = match.group(1)
                    if PLACEHOLDER.search(mention):
                        continue
                    parts = mention.split("/")
                    if parts[0] == "riskplan" and len(parts) > 2 and parts[1] in top:
                        parts = parts[1:]
                    target = os.path.join(*parts)
                    if parts[0] in top:
                        bases = above
                    elif parts[0] in folders:
                        bases = (above + [os.path.join(root, t) for t in sorted(top)] +
                                 [os.path.join(b, "results") for b in above])
                    else:
                        continue
                    if not any(os.path.exists(os.path.join(b, target)) for b in bases):
                        stale.append(f"{relative_path}:{number}: {mention}")
    for line in stale:
        print(line)
    if stale:
        print(f"{len(stale)} mention(s) of files that do not exist (moved or renamed?)",
              file=sys.stderr)
    return 1 if stale else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
