#!/usr/bin/env python3
"""Checks that every relative Markdown link of README.md, CHANGELOG.md and docs/ resolves: the
file exists and, for a link to a heading, the heading does (GitHub's anchor rule). Code blocks
are skipped. Prints each broken link; exit status 1 when there is one."""
import glob
import os
import re
import sys

root = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), ".."))


def anchors(path):
    found = set()
    text = re.sub(r"```.*?```", "", open(path, encoding="utf-8").read(), flags=re.S)
    for line in text.splitlines():
        if line.startswith("#"):
            title = line.lstrip("#").strip().lower()
            found.add(re.sub(r"[^\w\- ]", "", title).replace(" ", "-"))
    return found


broken = 0
files = ["README.md", "CHANGELOG.md"] + sorted(os.path.relpath(f, root) for f in glob.glob(os.path.join(root, "docs", "*.md")))
for name in files:
    path = os.path.join(root, name)
    text = re.sub(r"```.*?```", "", open(path, encoding="utf-8").read(), flags=re.S)
    for link in re.findall(r"\]\(([^)\s]+)\)", text):
        if re.match(r"[a-z]+:", link):
            continue  # a URL, not a file of the tree
        target, _, anchor = link.partition("#")
        resolved = os.path.normpath(os.path.join(os.path.dirname(path), target)) if target else path
        if not os.path.exists(resolved):
            print(f"{name}: {link}: no such file")
            broken += 1
        elif anchor and resolved.endswith(".md") and anchor not in anchors(resolved):
            print(f"{name}: {link}: no such heading")
            broken += 1
print(f"{len(files)} documents checked, {broken} broken links")
sys.exit(1 if broken else 0)
