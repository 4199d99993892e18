#!/usr/bin/env python3
"""Carries every paper object of the catalog to a goal and prints the README's table (issue 13).

Each object goes to a goal AHEAD metres (default 1.1) beyond its start along +x (lift and push)
or PIVOT_AHEAD (default 0.6, the issue asks at least 0.5 m) for pivoted objects, with
`bt-run trees/carry.yaml --object NAME --goal X,0 --json`, built in release first. Columns: the
decided strategy, the ground-truth distance carried and goal error, footsteps, simulated and wall
time, and wall time per metre. `--further M` moves every object M metres further from the robot
(+x; the catalog file copied to a temporary folder with its pose moved), so the mission walks to
the probing stance first (issue 13 asks 1.0). Run from the repository root:

    python3 scripts/carry_catalog.py [--ahead 1.1] [--pivot-ahead 0.6] [--further 1.0] [OBJECT ...]
"""
import argparse
import json
import pathlib
import re
import subprocess
import sys
import tempfile

PAPER_OBJECTS = [
    "garbage_box", "small_cardboard_box",                      # lift
    "drawer", "tool_cart", "paper_carton", "storage_bin",      # push
    "bookshelf", "cupboard", "pc_case", "speaker_cabinet",     # pivot
]
PIVOTED = {"bookshelf", "cupboard", "pc_case", "speaker_cabinet"}


POSE_X = re.compile(r"(pose: \{ xyz: \[)([-0-9.]+)")


def start_x(path):
    m = POSE_X.search(path.read_text())
    if not m:
        raise SystemExit(f"{path}: no kinematic pose line")
    return float(m.group(2))


def moved(root, name, further, folder):
    """The catalog object's file, or a copy in `folder` with its pose `further` m along +x."""
    src = root / "objects" / f"{name}.yaml"
    if further == 0:
        return src
    text = POSE_X.sub(lambda m: f"{m.group(1)}{float(m.group(2)) + further:.3f}", src.read_text(), count=1)
    dst = pathlib.Path(folder) / f"{name}.yaml"
    dst.write_text(text)
    return dst


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--ahead", type=float, default=1.1)
    ap.add_argument("--pivot-ahead", type=float, default=0.6)
    ap.add_argument("--further", type=float, default=0.0)
    ap.add_argument("objects", nargs="*", default=PAPER_OBJECTS)
    a = ap.parse_args()
    root = pathlib.Path(__file__).resolve().parent.parent
    subprocess.run(["cargo", "build", "--release", "--bin", "bt-run"], cwd=root, check=True)
    exe = root / "target" / "release" / "bt-run"
    folder = tempfile.mkdtemp(prefix="haul-carry-catalog-")
    print("| object | strategy | carried, m | goal error, m | steps | sim time, s | wall time, s | wall s per m | result |")
    print("|---|---|---|---|---|---|---|---|---|")
    for name in a.objects:
        ahead = a.pivot_ahead if name in PIVOTED else a.ahead
        path = moved(root, name, a.further, folder)
        goal = round(start_x(path) + ahead, 3)
        out = subprocess.run([str(exe), "trees/carry.yaml", "--object", str(path), "--goal", f"{goal},0", "--json"],
                             cwd=root, capture_output=True, text=True)
        try:
            s = json.loads(out.stdout.strip().splitlines()[-1])
        except (IndexError, json.JSONDecodeError):
            print(f"| {name} | - | - | - | - | - | - | - | bt-run exit {out.returncode}: {out.stderr.strip()[:80]} |")
            continue
        d = s.get("object_displacement_m") or [0, 0, 0]
        dist = (d[0] ** 2 + d[1] ** 2) ** 0.5
        wall = s["wall_time_s"]
        per_m = wall / dist if dist > 0.01 else float("nan")
        err = s.get("goal_error_m")
        result = "fell" if s["fell"] else s["status"]
        print(f"| {name} | {s['strategy']} | {dist:.3f} | {err:.3f} | {s.get('steps')} | {s['sim_time_s']:.1f} | {wall:.1f} | {per_m:.1f} | {result} |")
        sys.stdout.flush()


if __name__ == "__main__":
    main()
