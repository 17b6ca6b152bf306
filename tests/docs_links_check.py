#!/usr/bin/env python3
"""Every relative link in the repository's Markdown resolves.

A link [text](path) or [text](path#anchor) from a .md file must name a file
or folder of the repository, and its anchor a heading of that file (as GitHub
makes anchors: lower case, punctuation dropped, spaces to hyphens). Links to
the web (http:, https:, mailto:) are not followed. Nothing may point outside
the repository.

Usage: docs_links_check.py REPOSITORY_ROOT; prints "docs links: ok" and exits
0, or one line per broken link and exits 1.
"""

import pathlib
import re
import subprocess
import sys

LINK = re.compile(r"(?<!\!)\[[^\]]*\]\(([^)\s]+)\)|\!\[[^\]]*\]\(([^)\s]+)\)")
HEADING = re.compile(r"^(#{1,6})\s+(.*?)\s*#*\s*$")
FENCE = re.compile(r"^(```|~~~)")


def anchors(path: pathlib.Path):
    found, counts, fenced = set(), {}, False
    for line in path.read_text(encoding="utf-8").splitlines():
        if FENCE.match(line):
            fenced = not fenced
            continue
        match = None if fenced else HEADING.match(line)
        if not match:
            continue
        text = re.sub(r"\[([^\]]*)\]\([^)]*\)", r"\1", match.group(2))  # a link's text
        slug = re.sub(r"[^\w\- ]", "", text.lower().replace("`", "")).replace(" ", "-")
        n = counts.get(slug, 0)
        counts[slug] = n + 1
        found.add(slug if n == 0 else f"{slug}-{n}")
    return found


def markdown_files(root: pathlib.Path):
    listed = subprocess.run(["git", "ls-files", "*.md"], cwd=root, capture_output=True, text=True)
    if listed.returncode == 0 and listed.stdout.strip():
        return [root / line for line in listed.stdout.splitlines()]
    return sorted(p for p in root.rglob("*.md") if "build" not in p.parts)


def main() -> int:
    root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else ".").resolve()
    problems = []
    for page in markdown_files(root):
        text = page.read_text(encoding="utf-8")
        fenced_spans, start = [], None
        offset = 0
        for line in text.splitlines(keepends=True):
            if FENCE.match(line):
                if start is None:
                    start = offset
                else:
                    fenced_spans.append((start, offset))
                    start = None
            offset += len(line)
        for match in LINK.finditer(text):
            if any(a <= match.start() < b for a, b in fenced_spans):
                continue
            target = match.group(1) or match.group(2)
            if re.match(r"^[a-z]+:", target) or "(" in target:
                continue  # the web; or an equation's brackets, [d rho/dt](r(t), ...), not a link
            where = f"{page.relative_to(root)}:{text.count(chr(10), 0, match.start()) + 1}"
            path, _, anchor = target.partition("#")
            file = (page.parent / path).resolve() if path else page
            try:
                file.relative_to(root)
            except ValueError:
                problems.append(f"{where}: {target} points outside the repository")
                continue
            if not file.exists():
                problems.append(f"{where}: {target}: no such file")
            elif anchor and file.suffix == ".md" and anchor not in anchors(file):
                problems.append(f"{where}: {target}: no heading with that anchor in "
                                f"{file.relative_to(root)}")
    for problem in problems:
        print(problem)
    if problems:
        return 1
    print("docs links: ok")
    return 0


if __name__ == "__main__":
    sys.exit(main())
