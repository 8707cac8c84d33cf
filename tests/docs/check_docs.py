#!/usr/bin/python3
"""The documentation stays true to the tree and to the program.

Every relative link in README.md and docs/**/*.md resolves: the file exists and, for a link with
#anchor, the target page has a heading with that GitHub anchor. Every option of every `ilc`
command (read from `ilc CMD --help`) appears in that command's guide page (docs/guide/CMD.md;
`ilc model` in docs/guide/urdf.md), so an option cannot be added without its documentation.

usage: check_docs.py SOURCE_DIR ILC
"""
import pathlib
import re
import subprocess
import sys

LINK = re.compile(r"\[[^\]]*\]\(([^)\s]+)\)")
HEADING = re.compile(r"^#{1,6}\s+(.*?)\s*#*\s*$", re.M)
FENCE = re.compile(r"^```.*?^```", re.M | re.S)
GUIDE = {"simulate": "simulate.md", "verify": "verify.md", "tune": "tune.md", "identify": "identify.md",
         "model": "urdf.md", "init": "new-arm.md"}


def anchor(heading):
    """GitHub's anchor of a heading: lower case, punctuation dropped, spaces to hyphens."""
    h = re.sub(r"[`*]", "", heading.strip().lower())  # '_' stays, as on GitHub (headings here use it only inside words)
    h = re.sub(r"[^\w\- ]", "", h)
    return h.replace(" ", "-")


def anchors(page, cache={}):
    if page not in cache:
        text = FENCE.sub("", page.read_text())
        cache[page] = {anchor(h) for h in HEADING.findall(text)}
    return cache[page]


def check_links(root):
    problems = []
    pages = [root / "README.md", root / "CHANGELOG.md"] + sorted((root / "docs").rglob("*.md"))
    for page in pages:
        text = FENCE.sub("", page.read_text())
        for target in LINK.findall(text):
            if re.match(r"^[a-z]+:", target):  # http:, https:, mailto:
                continue
            path, _, frag = target.partition("#")
            dest = (page.parent / path).resolve() if path else page
            rel = page.relative_to(root)
            if not dest.exists():
                problems.append(f"{rel}: link {target}: {path} does not exist")
            elif frag and dest.suffix == ".md" and frag not in anchors(dest):
                problems.append(f"{rel}: link {target}: no heading with anchor #{frag} in {dest.relative_to(root)}")
    return problems


def check_options(root, ilc):
    problems = []
    for cmd, guide in GUIDE.items():
        help_text = subprocess.run([ilc, cmd, "--help"], capture_output=True, text=True).stdout
        options = sorted(set(re.findall(r"^\s+(?:-\w,)?(--[a-z][a-z0-9-]*)", help_text, re.M)) - {"--help"})
        if not options:
            problems.append(f"ilc {cmd} --help lists no options (has the help format changed?)")
        page = (root / "docs" / "guide" / guide).read_text()
        for opt in options:
            if not re.search(re.escape(opt) + r"(?![a-z0-9-])", page):
                problems.append(f"docs/guide/{guide}: does not mention `ilc {cmd} {opt}`")
    return problems


def main():
    root, ilc = pathlib.Path(sys.argv[1]).resolve(), sys.argv[2]
    problems = check_links(root) + check_options(root, ilc)
    for p in problems:
        print(p)
    if not problems:
        print("every link resolves and every option of every command is in its guide page")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
