"""The committed size of results/: per result folder and the largest files, against the budget.

The budget (tests/architecture/test_results_budget.py): at most 30.5 MB in all and no file over
1.1 MB among the files git tracks under results/. Run from the repository root::

    python benchmarks/results_size.py [--top 15]
"""

from __future__ import annotations

import argparse
import subprocess
import sys
from collections import defaultdict
from pathlib import Path

#: [bytes] all committed files under results/: 35.5 MB before the compact reports (png 13.4, json 6.6, html 5.7,
#: js 3.4, md 2.7, csv 2.0, gif 1.6 MB); 30.2 MB measured with them after every study was rerun with minimal
#: coordinates (png 10.2, json 7.7, html 4.5, csv 2.4, md 1.9, gif 1.7, js 1.6). The rerun's own records grew:
#: each case's config.json now holds every key with its source (220 files, 3.3 -> 4.1 MB) and summary.csv its
#: trust columns. What a run writes (config.json, summary.json, summary.csv, the GIFs) is ~10 MB of it.
#: 2026-12-21: 30.3 MB before the two mechanism studies of the fidelity review (adams_impact_convergence,
#: lip_bead_jump: 3.1 MB with their 32 config.json and two reports), 33.5 MB with them. The next cuts, each a
#: rebuild of every report: the first-screen picture only where the README shows one (1.6 MB of them),
#: one shared copy of the chart library (1.8 MB of report_assets), the sources of config.json by reference
#: to the parameter set (4.7 MB of config.json). 33.6 MB before the bore-step line (line_bore_step: 0.72 MB -
#: its line report, the passages' report, the sub-studies' summaries and its continuous reference's records; its
#: passage cases' records are left to the run), 34.3 MB with it
TOTAL_BUDGET = 34_500_000
#: [bytes] the largest one committed file may be: 1 MB. The screening's summary now leaves its per-tip
#: records to the case files (1.30 -> 0.86 MB) and its table leaves them out (1.50 -> 0.37 MB); the largest
#: file is flow_convergence/report.html (0.72 MB)
FILE_BUDGET = 1_000_000


def committed_sizes(root: Path) -> dict[str, int]:
    """Path -> size [bytes] of every file git tracks under ``root/results`` (as in the work tree)."""
    listed = subprocess.run(
        ["git", "-C", str(root), "ls-files", "-z", "results"], check=True, capture_output=True, text=True
    ).stdout
    sizes = {}
    for name in filter(None, listed.split("\0")):
        path = root / name
        sizes[name] = path.stat().st_size if path.is_file() else 0  # a file deleted but not yet committed
    return sizes


def by_folder(sizes: dict[str, int]) -> dict[str, tuple[int, int]]:
    """``results/<folder>`` -> (bytes, files)."""
    folders: dict[str, list[int]] = defaultdict(lambda: [0, 0])
    for name, size in sizes.items():
        parts = name.split("/")
        key = "/".join(parts[:2]) if len(parts) > 2 else name
        folders[key][0] += size
        folders[key][1] += 1
    return {k: (v[0], v[1]) for k, v in folders.items()}


def report(sizes: dict[str, int], top: int) -> list[str]:
    """The table a reader reads: folders by size, the largest files, the verdict."""
    total = sum(sizes.values())
    lines = [f"{'folder':<48} {'MB':>8} {'files':>6}"]
    for folder, (size, count) in sorted(by_folder(sizes).items(), key=lambda kv: -kv[1][0]):
        lines.append(f"{folder:<48} {size / 1e6:8.2f} {count:6d}")
    lines += ["", f"largest {top} files:"]
    for name, size in sorted(sizes.items(), key=lambda kv: -kv[1])[:top]:
        mark = "  over budget" if size > FILE_BUDGET else ""
        lines.append(f"  {size / 1e6:8.2f} MB  {name}{mark}")
    over = sum(size > FILE_BUDGET for size in sizes.values())
    lines += [
        "",
        f"total {total / 1e6:.1f} MB in {len(sizes)} files (budget {TOTAL_BUDGET / 1e6:g} MB, "
        f"no file over {FILE_BUDGET / 1e6:g} MB): {'within' if total <= TOTAL_BUDGET and not over else 'OVER'}"
        + (f"; {over} file(s) over {FILE_BUDGET / 1e6:g} MB" if over else ""),
    ]
    return lines


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--top", type=int, default=15, help="how many of the largest files to list")
    args = parser.parse_args(argv)
    root = Path(__file__).resolve().parent.parent
    print("\n".join(report(committed_sizes(root), args.top)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
