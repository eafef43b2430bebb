#!/usr/bin/env python3
"""Compare two CSV files of the same columns: whether they are byte-identical, and per column the largest relative
difference |a - b| / max(|a|, |b|) over all rows (NaN equal to NaN). Usage: compare_csv.py A.csv B.csv"""

import csv
import math
import sys


def main(a_path, b_path):
    with open(a_path, "rb") as fa, open(b_path, "rb") as fb:
        if fa.read() == fb.read():
            print("byte-identical")
            return
    a = list(csv.reader(open(a_path)))
    b = list(csv.reader(open(b_path)))
    if a[0] != b[0] or len(a) != len(b):
        print(f"different shape: {len(a)} vs {len(b)} rows, headers equal: {a[0] == b[0]}")
        return
    for i, name in enumerate(a[0]):
        worst = 0.0
        for ra, rb in zip(a[1:], b[1:]):
            x, y = float(ra[i]), float(rb[i])
            if x == y or (math.isnan(x) and math.isnan(y)):
                continue
            worst = max(worst, abs(x - y) / max(abs(x), abs(y), 1e-300))
        print(f"{worst:9.2e}  {name}")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
