#!/usr/bin/env python3
"""Holds the reduced scenarios' results against the values stored in tests/data/stored_results.csv.

Usage: check_stored_results.py STORED.csv OUT_DIR
Each row names a summary.csv under OUT_DIR (quantity,simulated,physical,unit,error_pct: a lab
run's or a cut's), a quantity, the stored value and a tolerance in percent. Prints one line per
row and exits 1 if any value moved beyond its tolerance or is missing."""
import csv
import os
import sys


def read_summary(path):
    with open(path, newline="", encoding="utf-8-sig") as f:
        rows = list(csv.reader(f))
    header = rows[0]
    col = header.index("simulated")
    return {r[0]: r[col] for r in rows[1:] if r}


def main():
    stored_path, out_dir = sys.argv[1], sys.argv[2]
    with open(stored_path, newline="", encoding="utf-8") as f:
        lines = [l for l in f if l.strip() and not l.startswith("#")]
    failures = 0
    cache = {}
    for row in csv.DictReader(lines):
        path = os.path.join(out_dir, row["file"])
        try:
            summary = cache.setdefault(path, read_summary(path))
            got = float(summary[row["quantity"]])
        except (OSError, KeyError, ValueError) as e:
            print(f"MISSING  {row['file']} {row['quantity']}: {e!r}")
            failures += 1
            continue
        want, tol = float(row["value"]), float(row["tolerance_pct"])
        dev = 100.0 * (got - want) / abs(want) if want != 0 else (0.0 if got == 0 else float("inf"))
        ok = abs(dev) <= tol
        failures += not ok
        print(f"{'ok      ' if ok else 'MOVED   '} {row['file']} {row['quantity']}: {got:.6g} "
              f"(stored {want:.6g}, {dev:+.2f} %, tolerance {tol:g} %)")
    if failures:
        print(f"{failures} result(s) moved or missing: if on purpose, update {stored_path} and say why in the commit")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
