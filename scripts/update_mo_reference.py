#!/usr/bin/env python3
"""Updates configs/mo_reference.json from the records of long multi-objective runs.

For every problem the file lists (and each one named with --new PROBLEM=FUNCTION_ID), the reference
front becomes the non-dominated set of the file's front and of every point of every record's final
front (`mo.front`) in the given campaign directories, leaving out diverged points (J at or above the
divergence penalty, 1000). The frame is then the region of interest of problems/mo_reference.h:
with J_min the front's lowest J and E_min its lowest effort among the points with J <= 10 J_min,
the ideal is (J_min, E_min) and the nadir (10 J_min, 3 E_min): tracking within a factor of ten of
the best known, effort within a factor of three of the least that such tracking takes. (The
front's own extremes, bbob-biobj's choice, are useless here: its tails, 12 % less J for 6.5 times
the effort at one end and 0.3 % less effort for four times the J at the other, would squeeze the
trade-off into a corner of the box.) The front's normalised hypervolume against the nadir is
written as front_hypervolume, computed as quadtune computes it (the parser checks it). The version
goes up by one when any number changes. Rebuild afterwards: the file is compiled in.

    python3 scripts/update_mo_reference.py out/mo-reference --new mo:step=1 \\
        --new mo:robust:step+climb=2 \\
        --command "quadtune campaign configs/mo_reference_search.json --out out/mo-reference --jobs 2"
"""
import argparse
import json
import pathlib
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
FILE = ROOT / "configs" / "mo_reference.json"
PENALTY = 1000.0
J_FACTOR = 10.0  # the nadir's J, in units of the front's lowest
EFFORT_FACTOR = 3.0  # the nadir's effort, in units of the least within J_FACTOR J_min


def non_dominated(points):
    """The points no other dominates, without repeats, sorted by J (then effort)."""
    out = []
    lowest = float("inf")
    for j, e in sorted(set(points)):
        if e < lowest:
            out.append((j, e))
            lowest = e
    return out


def hypervolume(front, ideal, nadir):
    """optimizers/pareto.h's sweep over the normalised front against (1, 1)."""
    points = sorted(((j - ideal[0]) / (nadir[0] - ideal[0]), (e - ideal[1]) / (nadir[1] - ideal[1]))
                    for j, e in front)
    volume, lowest = 0.0, 1.0
    for a, b in points:
        if a < 1.0 and b < lowest:
            volume += (1.0 - a) * (lowest - b)
            lowest = b
    return volume


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("campaigns", type=pathlib.Path, nargs="+")
    parser.add_argument("--command", action="append", required=True,
                        help="a campaign command, as run (repeatable)")
    parser.add_argument("--file", type=pathlib.Path, default=FILE)
    parser.add_argument("--new", action="append", default=[], metavar="PROBLEM=FUNCTION_ID")
    args = parser.parse_args()

    reference = json.loads(args.file.read_text())
    problems = reference["problems"]
    ids = {e["function_id"] for e in problems.values()}
    for new in args.new:
        problem, _, function_id = new.partition("=")
        if not problem.startswith("mo:") or not function_id.isdigit():
            sys.exit(f"--new {new}: expected mo:P=FUNCTION_ID")
        if problem in problems:
            sys.exit(f"--new {new}: the file already lists {problem}")
        if int(function_id) in ids:
            sys.exit(f"--new {new}: function id {function_id} is taken")
        problems[problem] = {"function_id": int(function_id), "front": []}
        ids.add(int(function_id))

    points = {p: [tuple(f) for f in e.get("front", [])] for p, e in problems.items()}
    runs = {p: 0 for p in problems}
    revisions = {p: set() for p in problems}
    for campaign in args.campaigns:
        for line in (campaign / "results.jsonl").read_text().splitlines():
            if not line.strip():
                continue
            r = json.loads(line)
            if r["problem"] not in problems or "mo" not in r:
                continue
            runs[r["problem"]] += 1
            revisions[r["problem"]].add(r.get("version", ""))
            for p in r["mo"]["front"]:
                j, e = p["f"]
                if j is not None and e is not None and j < PENALTY:
                    points[r["problem"]].append((j, e))

    changed = 0
    for problem, entry in problems.items():
        front = non_dominated(points[problem])
        if len(front) < 2:
            sys.exit(f"{problem}: fewer than two non-diverged points; run longer")
        j_min = min(j for j, _ in front)
        e_min = min(e for j, e in front if j <= J_FACTOR * j_min)
        ideal = [j_min, e_min]
        nadir = [J_FACTOR * j_min, EFFORT_FACTOR * e_min]
        volume = hypervolume(front, ideal, nadir)
        new_entry = {
            "function_id": entry["function_id"],
            "ideal": ideal,
            "nadir": nadir,
            "front_hypervolume": volume,
            "front": [list(p) for p in front],
            "found_by": {
                "commands": args.command,
                "runs": runs[problem],
                "git_revisions": sorted(r for r in revisions[problem] if r),
                "note": "the non-dominated union of the final fronts of every run, without "
                        "diverged points; ideal (J_min, E_min), nadir (10 J_min, 3 E_min), E_min "
                        "the least effort among the points with J <= 10 J_min",
            },
        }
        if {k: entry.get(k) for k in ("ideal", "nadir", "front")} != \
                {k: new_entry[k] for k in ("ideal", "nadir", "front")}:
            changed += 1
        problems[problem] = new_entry
        print(f"{problem}: {len(front)} points from {runs[problem]} runs, frame J "
              f"[{ideal[0]:.6g}, {nadir[0]:.6g}], effort [{ideal[1]:.6g}, {nadir[1]:.6g}], "
              f"hypervolume {volume:.6f}")
    if changed:
        reference["version"] += 1
    args.file.write_text(json.dumps(reference, indent=2) + "\n")
    print(f"{args.file}: version {reference['version']}, {changed} problem(s) changed")


if __name__ == "__main__":
    main()
