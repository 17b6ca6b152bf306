#!/usr/bin/env python3
"""Every shipped scene is valid, and the guide shows the scenes as shipped.

1. `swell validate` accepts every scene under scenes/ (sweep files, *.sweep.json,
   are not scenes: the sweep tests check those).
2. A fenced block in docs/*.md whose info string is `json scenes/PATH.json`
   is that whole file, character for character: the tutorial
   (docs/authoring-a-scene.md) builds scenes/tutorial/ step by step, and a
   reader who copies a block gets the file that was run.

Usage: shipped_scenes_check.py SWELL REPOSITORY_ROOT; prints "shipped scenes: ok"
and exits 0, or names each problem and exits 1.
"""

import pathlib
import re
import subprocess
import sys

BLOCK = re.compile(r"^```json (scenes/\S+\.json)\n(.*?)^```$", re.MULTILINE | re.DOTALL)


def check_blocks(root: pathlib.Path):
    problems, shown = [], set()
    for page in sorted((root / "docs").glob("*.md")):
        for match in BLOCK.finditer(page.read_text(encoding="utf-8")):
            path, text = match.group(1), match.group(2)
            line = page.read_text(encoding="utf-8").count("\n", 0, match.start()) + 1
            where = f"{page.relative_to(root)}:{line}"
            file = root / path
            if not file.is_file():
                problems.append(f"{where}: shows {path}, which does not exist")
            elif file.read_text(encoding="utf-8") != text:
                problems.append(f"{where}: the block differs from {path} (copy the file into it)")
            shown.add(path)
    return problems, shown


def check_scenes(swell: str, root: pathlib.Path):
    problems, count = [], 0
    for scene in sorted((root / "scenes").rglob("*.json")):
        if scene.name.endswith(".sweep.json"):
            continue
        count += 1
        run = subprocess.run([swell, "validate", str(scene)], capture_output=True, text=True,
                             cwd=root, timeout=300)
        if run.returncode != 0:
            problems.append(f"{scene.relative_to(root)}: swell validate exited {run.returncode}: "
                            f"{run.stderr.strip()}")
    return problems, count


def main() -> int:
    swell, root = sys.argv[1], pathlib.Path(sys.argv[2]).resolve()
    block_problems, shown = check_blocks(root)
    scene_problems, count = check_scenes(swell, root)
    tutorial = {str(p.relative_to(root)) for p in (root / "scenes" / "tutorial").glob("*.json")
                if not p.name.endswith(".sweep.json")}
    missing = sorted(tutorial - shown)
    problems = block_problems + scene_problems
    problems += [f"{path}: in scenes/tutorial/ but shown by no ```json {path} block in docs/"
                 for path in missing]
    for problem in problems:
        print(problem)
    if problems:
        return 1
    print(f"shipped scenes: ok ({count} scenes valid, {len(shown)} shown in docs/ as shipped)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
