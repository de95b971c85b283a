"""What the `make validate` scripts share: their arguments, the state of the source they
measure, paragraph wrapping, and writing their section of docs/validation.md between its
markers (nothing outside them is touched)."""

import argparse
import pathlib
import subprocess
import textwrap

ROOT = pathlib.Path(__file__).resolve().parent.parent


def arguments(description):
    """--tava (the binary), --out (docs/validation.md), --work (out/validation, created)."""
    parser = argparse.ArgumentParser(description=description)
    parser.add_argument("--tava", required=True, type=pathlib.Path)
    parser.add_argument("--out", type=pathlib.Path, default=ROOT / "docs" / "validation.md")
    parser.add_argument("--work", type=pathlib.Path, default=ROOT / "out" / "validation")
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
