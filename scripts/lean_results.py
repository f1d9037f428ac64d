#!/usr/bin/env python3
"""Keeps docs/results/ lean without losing what a page shows.

    scripts/lean_results.py dedup [ROOT]   (default docs/results)
        A figure (PNG, SVG) whose bytes another committed one already has is removed, and every
        Markdown link to it under ROOT points at the copy that stays (the first
        by path, main experiments before ablations: ablations reuse the main
        runs' worlds, so their world previews are the same pictures).
    scripts/lean_results.py thin DIR
        Keeps only DIR's figures (plots/): maps, frame strips, overlays, world
        previews and contact sheets are removed, and the report's links to them
        become a line that names the file and says how to draw it again
        (`tcva report` on the run folder); so are the gnuplot scripts beside the
        figures (plots/*.gp, which no report links: `tcva report` writes them
        again, and results.json holds their numbers). For an ablation whose
        page shows its tables and sweep figures only.

    scripts/lean_results.py json DIR
        Rewrites every JSON file under DIR with one value per line and no
        indentation (the same values, keys in the same order, still a line per
        value for diffs): a third of the bytes of tcva's indented JSON.

All are idempotent and print what they removed and the bytes saved.
"""
import json
import hashlib
import os
import re
import sys
from pathlib import Path

root_of_repo = Path(__file__).resolve().parent.parent
LINK = re.compile(r"(!?\[[^\]]*\])\(([^)\s]+)\)")


def markdown_files(root):
    return sorted(p for p in root.rglob("*.md"))


def rewrite_links(md, resolve):
    """rewrites each relative link of md through resolve(abs_target) -> new link text or None (unchanged)"""
    text = md.read_text()
    def sub(m):
        target = m.group(2)
        if "://" in target or target.startswith("#"):
            return m.group(0)
        new = resolve(m, (md.parent / target).resolve(), md.parent.resolve())
        return m.group(0) if new is None else new
    out = LINK.sub(sub, text)
    if out != text:
        md.write_text(out)


def dedup(root):
    groups = {}
    images = [p for ext in ("*.png", "*.svg") for p in root.rglob(ext)]
    for image in sorted(images, key=lambda p: ("/ablations/" in str(p), str(p))):
        groups.setdefault(hashlib.sha256(image.read_bytes()).hexdigest(), []).append(image)
    moved = {}  # removed file -> the copy that stays
    for files in groups.values():
        for extra in files[1:]:
            moved[extra.resolve()] = files[0].resolve()
    def resolve(m, target, here):
        if target not in moved:
            return None
        return f"{m.group(1)}({os.path.relpath(moved[target], here)})"
    for md in markdown_files(root):
        rewrite_links(md, resolve)
    saved = 0
    for extra in moved:
        saved += extra.stat().st_size
        extra.unlink()
    print(f"lean_results dedup: {len(moved)} duplicate figures removed, {saved} bytes saved")


def thin(folder):
    plots = (folder / "plots").resolve()
    drop = [p for p in folder.rglob("*.png") if plots not in p.resolve().parents]
    gone = {p.resolve() for p in drop}
    def resolve(m, target, here):
        if target not in gone:
            return None
        rel = os.path.relpath(target, folder.resolve())
        return f"*(figure `{rel}` not committed, to keep the repository lean; `tcva report` on the run folder draws it)*"
    for md in markdown_files(folder):
        rewrite_links(md, resolve)
    scripts = sorted((folder / "plots").glob("*.gp"))
    saved = sum(p.stat().st_size for p in drop + scripts)
    for p in drop + scripts:
        p.unlink()
    print(f"lean_results thin: {len(drop)} figures outside plots/ and {len(scripts)} gnuplot scripts removed from {folder}, "
          f"{saved} bytes saved")


def unindent_json(folder):
    saved = 0
    for p in sorted(folder.rglob("*.json")):
        before = p.read_bytes()
        try:
            value = json.loads(before)
        except ValueError as e:
            sys.exit(f"lean_results: {p}: not JSON ({e})")
        after = (json.dumps(value, indent=0, ensure_ascii=False) + "\n").encode()
        if after != before:
            p.write_bytes(after)
            saved += len(before) - len(after)
    print(f"lean_results json: JSON under {folder} unindented, {saved} bytes saved")


def main():
    if len(sys.argv) < 2 or sys.argv[1] not in ("dedup", "thin", "json"):
        sys.exit(__doc__)
    if sys.argv[1] == "dedup":
        root = Path(sys.argv[2]) if len(sys.argv) > 2 else root_of_repo / "docs" / "results"
        if not root.is_dir():
            sys.exit(f"lean_results: no folder {root}")
        dedup(root)
    else:
        if len(sys.argv) != 3 or not Path(sys.argv[2]).is_dir():
            sys.exit(f"lean_results: {sys.argv[1]} needs an existing results folder")
        (thin if sys.argv[1] == "thin" else unindent_json)(Path(sys.argv[2]))


if __name__ == "__main__":
    main()
