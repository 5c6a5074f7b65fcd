#!/usr/bin/env python3
"""Updates configs/reference_optima.json from a campaign directory.

For every quadrotor problem of the campaign, the record with the lowest J replaces the file's
entry when it is lower than the entry's f_ref (or when the file has none): its J, its point x
(best_x), its full gain vector, and how it was found (the command given here, the optimizer, its
options, the seed, the evaluations and the git revision of the record). Test functions keep their
analytic entries. A problem the file does not list yet gets an entry when it is named with
--new PROBLEM=FUNCTION_ID. Rebuild afterwards: the file is compiled into the report library.

    python3 scripts/update_reference_optima.py out/reference-optima \
        --command "quadtune campaign configs/reference_optima_search.json --out out/reference-optima --jobs 2"
"""
import argparse
import json
import pathlib
import re
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
FILE = ROOT / "configs" / "reference_optima.json"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("campaign", type=pathlib.Path)
    parser.add_argument("--command", required=True, help="the campaign command, as run")
    parser.add_argument("--file", type=pathlib.Path, default=FILE)
    parser.add_argument("--new", action="append", default=[], metavar="PROBLEM=FUNCTION_ID",
                        help="add an entry for a problem the file does not list yet")
    args = parser.parse_args()

    optima = json.loads(args.file.read_text())
    ids = {e["function_id"] for e in list(optima["problems"].values()) +
           list(optima["test_functions"].values())}
    for new in args.new:
        problem, _, function_id = new.partition("=")
        if not problem or not function_id.isdigit():
            sys.exit(f"--new {new}: expected PROBLEM=FUNCTION_ID")
        if problem in optima["problems"]:
            sys.exit(f"--new {new}: the file already lists {problem}")
        if int(function_id) in ids:
            sys.exit(f"--new {new}: function id {function_id} is taken")
        optima["problems"][problem] = {"function_id": int(function_id)}
        ids.add(int(function_id))
    best = {}
    for line in (args.campaign / "results.jsonl").read_text().splitlines():
        if not line.strip():
            continue
        r = json.loads(line)
        if r["problem"] not in optima["problems"] or r.get("best_f") is None:
            continue
        if r["problem"] not in best or r["best_f"] < best[r["problem"]]["best_f"]:
            best[r["problem"]] = r
    changed = 0
    for problem, r in best.items():
        entry = optima["problems"][problem]
        if "f_ref" in entry and entry["f_ref"] <= r["best_f"]:
            continue
        entry.update({
            "f_ref": r["best_f"],
            "x": r["best_x"],
            "gains": r.get("best_gains", r["best_x"]),
            "found_by": {
                "command": args.command,
                "optimizer": r["optimizer"],
                "options": r["options"],
                "seed": r["seed"],
                "evaluations": r["evaluations"],
                "git_revision": r.get("version", ""),
            },
        })
        changed += 1
        print(f"{problem}: f_ref = {r['best_f']!r} by {r['optimizer']} seed {r['seed']}")
    text = json.dumps(optima, indent=2)
    # Lists of numbers on one line each.
    text = re.sub(r"\[\s+([-+0-9.eE,\s]+?)\s+\]",
                  lambda m: "[" + ", ".join(v.strip() for v in m.group(1).split(",")) + "]", text)
    args.file.write_text(text + "\n")
    print(f"{changed} entries updated in {args.file}", file=sys.stderr)


if __name__ == "__main__":
    main()
