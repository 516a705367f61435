#!/usr/bin/env python3
"""Instruction counts of bench/instruction_count under callgrind: reads the dumps, compares two.

usage:
  instruction_count.py parse DUMP_DIR --binary PATH --valgrind VERSION [--out FILE.json]
  instruction_count.py compare BASE.json NEW.json [--tolerance 0.005]

parse reads DUMP_DIR/workloads.txt (the program's stdout: "workload NAME KIND EVALUATIONS
BASE" lines) and DUMP_DIR/callgrind.out.* (one dump per workload, named by its "desc: Trigger:
Client Request: NAME" line, its count on the "summary:" or "totals:" line) and writes the JSON
described in docs/instruction-counts.md; scripts/instruction-count.sh runs it.

compare prints, per workload, both instruction counts per evaluation, their ratio NEW/BASE and a
verdict: "same" within the relative tolerance, "more" or "fewer" beyond it. Exit status: 0 when
no workload is more than the tolerance above its base, 1 when one is (a cost regression), 2 for
bad input (an unreadable or malformed file, different sets of workloads).

Only the standard library: it runs on Debian's python3 as installed.
"""
import argparse
import glob
import json
import math
import os
import sys

FORMAT = "gfobench-instructions/1"
TRIGGER = "desc: Trigger: Client Request: "


class BadInput(Exception):
    """A file that cannot be read or does not hold what it should; exit status 2."""


def read_dump(path):
    """(name, instructions) of one callgrind dump; name is None for a dump not requested by
    the program (callgrind's own at exit)."""
    name, events, total = None, ["Ir"], None
    try:
        with open(path, encoding="utf-8", errors="replace") as f:
            for line in f:
                if line.startswith(TRIGGER):
                    name = line[len(TRIGGER):].strip()
                elif line.startswith("events:"):
                    events = line.split()[1:]
                elif line.startswith("summary:") or (total is None and line.startswith("totals:")):
                    total = line.split()[1:]
    except OSError as error:
        raise BadInput(f"{path}: {error.strerror}")
    if name is None:
        return None, None
    if "Ir" not in events or total is None:
        raise BadInput(f"{path}: no Ir count (events: {' '.join(events)})")
    index = events.index("Ir")
    # Callgrind leaves out trailing zero counts.
    return name, int(total[index]) if index < len(total) else 0


def read_base(text, where):
    """The workloads a solver's count is reduced by: {workload: evaluations}, from
    "WORKLOAD*EVALUATIONS,..."; None for "-"."""
    if text == "-":
        return None
    base = {}
    for term in text.split(","):
        name, _, count = term.rpartition("*")
        if not name or not count.isdigit():
            raise BadInput(f"{where}: expected WORKLOAD*EVALUATIONS, got {term}")
        base[name] = base.get(name, 0) + int(count)
    return base


def read_manifest(path):
    workloads = []
    try:
        with open(path, encoding="utf-8") as f:
            for number, line in enumerate(f, 1):
                fields = line.split()
                if not fields or fields[0] != "workload":
                    continue
                if len(fields) != 5 or not fields[3].isdigit() or int(fields[3]) == 0:
                    raise BadInput(f"{path}:{number}: expected 'workload NAME KIND EVALUATIONS "
                                   f"BASE', got: {line.strip()}")
                workloads.append({"name": fields[1], "kind": fields[2],
                                  "evaluations": int(fields[3]),
                                  "base": read_base(fields[4], f"{path}:{number}")})
    except OSError as error:
        raise BadInput(f"{path}: {error.strerror}")
    if not workloads:
        raise BadInput(f"{path}: no workloads listed")
    return workloads


def parse(dump_dir, binary, valgrind):
    counts = {}
    for path in glob.glob(os.path.join(dump_dir, "callgrind.out*")):
        name, instructions = read_dump(path)
        if name is None:
            continue
        if name in counts:
            raise BadInput(f"{dump_dir}: two dumps named {name}")
        counts[name] = instructions
    workloads = read_manifest(os.path.join(dump_dir, "workloads.txt"))
    listed = {w["name"] for w in workloads}
    if listed != set(counts):
        raise BadInput(f"{dump_dir}: workloads listed without a dump: "
                       f"{sorted(listed - set(counts)) or 'none'}; dumps not listed: "
                       f"{sorted(set(counts) - listed) or 'none'}")
    per_evaluation = {w["name"]: counts[w["name"]] / w["evaluations"] for w in workloads}
    out = []
    for w in workloads:
        entry = {"name": w["name"], "kind": w["kind"], "evaluations": w["evaluations"],
                 "instructions": counts[w["name"]]}
        if w["base"] is None:
            entry["per_evaluation"] = per_evaluation[w["name"]]
        else:
            # A solver's overhead: its whole solve less what the same evaluations cost in the
            # base workloads (bench/instruction_count.cpp says why).
            unknown = sorted(set(w["base"]) - set(per_evaluation))
            if unknown:
                raise BadInput(f"{dump_dir}: {w['name']} subtracts unknown workloads {unknown}")
            subtracted = sum(count * per_evaluation[name] for name, count in w["base"].items())
            entry["base"] = w["base"]
            entry["base_instructions"] = subtracted
            entry["per_evaluation"] = (counts[w["name"]] - subtracted) / w["evaluations"]
        out.append(entry)
    return {"format": FORMAT, "binary": binary, "valgrind": valgrind, "workloads": out}


def load(path):
    try:
        with open(path, encoding="utf-8") as f:
            data = json.load(f)
    except OSError as error:
        raise BadInput(f"{path}: {error.strerror}")
    except (json.JSONDecodeError, UnicodeDecodeError) as error:
        raise BadInput(f"{path}: not JSON: {error}")
    if not isinstance(data, dict) or data.get("format") != FORMAT:
        raise BadInput(f"{path}: not a {FORMAT} file")
    workloads = data.get("workloads")
    if not isinstance(workloads, list) or not workloads:
        raise BadInput(f"{path}: no workloads")
    by_name = {}
    for w in workloads:
        value = w.get("per_evaluation") if isinstance(w, dict) else None
        name = w.get("name") if isinstance(w, dict) else None
        if (not isinstance(name, str) or isinstance(value, bool) or
                not isinstance(value, (int, float)) or not math.isfinite(value)):
            raise BadInput(f"{path}: a workload without a name and a finite per_evaluation: {w}")
        if name in by_name:
            raise BadInput(f"{path}: workload {name} listed twice")
        by_name[name] = w
    return data, by_name


def verdict(base, new, tolerance):
    """(ratio or None, verdict). The change is taken relative to |base|, so that an overhead
    below zero (a solver whose evaluations cost the Evaluator less than the fixed points do)
    that grows towards zero still counts as more; its ratio, meaningless, is None."""
    ratio = new / base if base > 0 else None
    if base == new:
        return ratio, "same"
    if base == 0:
        return None, "more" if new > base else "fewer"
    change = (new - base) / abs(base)
    if change > tolerance:
        return ratio, "more"
    if change < -tolerance:
        return ratio, "fewer"
    return ratio, "same"


def compare(base_path, new_path, tolerance):
    base, base_by = load(base_path)
    new, new_by = load(new_path)
    if set(base_by) != set(new_by):
        raise BadInput(f"different workloads: only in {base_path}: "
                       f"{sorted(set(base_by) - set(new_by)) or 'none'}; only in {new_path}: "
                       f"{sorted(set(new_by) - set(base_by)) or 'none'}")
    for name in base_by:
        if base_by[name].get("kind") != new_by[name].get("kind"):
            raise BadInput(f"workload {name} is {base_by[name].get('kind')} in {base_path} but "
                           f"{new_by[name].get('kind')} in {new_path}")
    if base.get("valgrind") != new.get("valgrind"):
        print(f"note: counted by {base.get('valgrind')} and {new.get('valgrind')}",
              file=sys.stderr)
    print(f"base: {base_path} ({base.get('binary')})")
    print(f"new:  {new_path} ({new.get('binary')})")
    print(f"instructions per evaluation; tolerance {100 * tolerance:g} %\n")
    rows = []
    for w in base["workloads"]:
        name = w["name"]
        b, n = w["per_evaluation"], new_by[name]["per_evaluation"]
        ratio, word = verdict(b, n, tolerance)
        rows.append((name, w.get("kind", ""), f"{b:.1f}", f"{n:.1f}",
                     "n/a" if ratio is None else f"{ratio:.4f}", word))
    header = ("workload", "kind", "base", "new", "new/base", "verdict")
    widths = [max(len(r[i]) for r in rows + [header]) for i in range(len(header))]
    for r in [header] + rows:
        print("  ".join(c.ljust(w) if i < 2 or i == 5 else c.rjust(w)
                        for i, (c, w) in enumerate(zip(r, widths))).rstrip())
    more = [r[0] for r in rows if r[5] == "more"]
    fewer = sum(r[5] == "fewer" for r in rows)
    print(f"\n{len(more)} more, {fewer} fewer, {len(rows) - len(more) - fewer} the same")
    if more:
        print("cost regression: " + ", ".join(more))
        return 1
    return 0


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    commands = parser.add_subparsers(dest="command", required=True)
    p = commands.add_parser("parse", help="callgrind dumps to JSON")
    p.add_argument("dump_dir")
    p.add_argument("--binary", required=True)
    p.add_argument("--valgrind", required=True)
    p.add_argument("--out", help="JSON file (default: standard output)")
    c = commands.add_parser("compare", help="two JSON files; exit 1 on a cost regression")
    c.add_argument("base")
    c.add_argument("new")
    c.add_argument("--tolerance", type=float, default=0.005,
                   help="relative, per workload (default 0.005: 0.5 %%)")
    args = parser.parse_args(argv)  # a usage error exits with 2, as bad input does
    try:
        if args.command == "compare":
            if not (math.isfinite(args.tolerance) and args.tolerance >= 0):
                raise BadInput(f"tolerance {args.tolerance} is not a number >= 0")
            return compare(args.base, args.new, args.tolerance)
        result = parse(args.dump_dir, args.binary, args.valgrind)
        text = json.dumps(result, indent=2) + "\n"
        if args.out:
            try:
                with open(args.out, "w", encoding="utf-8") as f:
                    f.write(text)
            except OSError as error:
                raise BadInput(f"{args.out}: {error.strerror}")
        else:
            sys.stdout.write(text)
        return 0
    except BadInput as error:
        print(f"instruction_count.py: {error}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
