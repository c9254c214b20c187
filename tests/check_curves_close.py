#!/usr/bin/env python3
"""Two curve.csv files of one run agree: the same rows and times, every force within RTOL of the
larger curve's peak force. Used where a deliberate change of the arithmetic (the bond outputs in
single precision, tests/data/reference/README.md) moves a stored curve by round-off only.
Usage: check_curves_close.py NEW.csv REFERENCE.csv RTOL"""
import csv
import sys


def read(path):
    with open(path, newline="") as f:
        rows = [r for r in csv.reader(line for line in f if not line.startswith("#"))]
    header, body = rows[0], [[float(v) for v in r] for r in rows[1:] if r]
    return header, body


def main():
    new_path, ref_path, rtol = sys.argv[1], sys.argv[2], float(sys.argv[3])
    h_new, new = read(new_path)
    h_ref, ref = read(ref_path)
    if h_new != h_ref or len(new) != len(ref):
        sys.exit(f"{new_path}: columns {h_new} and {len(new)} rows against {h_ref} and {len(ref)} rows of {ref_path}")
    worst = 0.0
    for c, name in enumerate(h_ref):
        scale = max(abs(r[c]) for r in ref) or 1.0
        if not name.endswith("_N"):
            # time and displacement are set by the run's schedule, not by the forces: equal
            bad = [k for k, (a, b) in enumerate(zip(new, ref)) if a[c] != b[c]]
            if bad:
                sys.exit(f"{new_path}: column {name} differs from {ref_path} first at data row {bad[0] + 1}")
            continue
        d = max(abs(a[c] - b[c]) for a, b in zip(new, ref)) / scale
        worst = max(worst, d)
        print(f"{name}: largest difference {d:.2e} of the peak {scale:.6g} N")
    if worst > rtol:
        sys.exit(f"{new_path}: a force differs from {ref_path} by {worst:.2e} of its peak (allowed {rtol:g})")


if __name__ == "__main__":
    main()
