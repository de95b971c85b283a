"""What the `make validate` scripts share: their arguments, the state of the source they
measure, the tasks of a scenario file, paragraph wrapping, and writing their section of
docs/validation.md between its markers (nothing outside them is touched)."""

import argparse
import pathlib
import subprocess
import sys
import textwrap

ROOT = pathlib.Path(__file__).resolve().parent.parent


def arguments(description, more=None):
    """--tava (the binary), --out (docs/validation.md), --work (out/validation, created); `more`,
    when given, adds a script's own options to the parser."""
    parser = argparse.ArgumentParser(description=description)
    parser.add_argument("--tava", required=True, type=pathlib.Path)
    parser.add_argument("--out", type=pathlib.Path, default=ROOT / "docs" / "validation.md")
    parser.add_argument("--work", type=pathlib.Path, default=ROOT / "out" / "validation")
    if more is not None:
        more(parser)
    parsed = parser.parse_args()
    parsed.work.mkdir(parents=True, exist_ok=True)
    return parsed


def source_state():
    def git(*options):
        done = subprocess.run(["git", *options], cwd=ROOT, capture_output=True, text=True,
                              check=False)
        return done.stdout.strip() if done.returncode == 0 else ""
    commit = git("rev-parse", "--short", "HEAD") or "unknown commit"
    dirty = git("status", "--porcelain", "--untracked-files=no")
    return commit + (" with uncommitted changes" if dirty else "")


def tasks_of(scenario):
    """The task names of a scenario file: the `name` of each entry of its top-level `tasks:`
    list (the shipped files write one mapping a line; PyYAML is not among the packages
    scripts/setup installs)."""
    names = []
    in_tasks = False
    for line in scenario.read_text(encoding="utf-8").splitlines():
        stripped = line.split("#", 1)[0].rstrip()
        if not stripped:
            continue
        if not line.startswith(" ") and not line.startswith("-"):
            in_tasks = stripped.startswith("tasks:")
            continue
        if in_tasks and "name:" in stripped and stripped.lstrip().startswith("- "):
            names.append(stripped.split("name:", 1)[1].split(",", 1)[0].strip().strip("'\""))
    if not names:
        sys.exit(f"{scenario}: no tasks found")
    return names


def paragraph(text):
    return textwrap.fill(text, width=100, break_long_words=False, break_on_hyphens=False)


def write_section(out, section, begin, end_marker):
    """Replaces the text from `begin` to `end_marker` in `out` with `section` (which carries
    the markers), or appends `section` when the markers are absent."""
    text = out.read_text(encoding="utf-8") if out.exists() else ""
    if begin in text and end_marker in text:
        end = text.index(end_marker) + len(end_marker)
        if text[end:end + 1] == "\n":
            end += 1
        text = text[:text.index(begin)] + section + text[end:]
    else:
        text = text + ("" if text.endswith("\n") or not text else "\n") + "\n" + section
    out.write_text(text, encoding="utf-8")
