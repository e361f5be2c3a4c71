"""jsonl_matches_csv.py ROWS.jsonl ROWS.csv: exit 0 when the JSON Lines file has the same rows as
the CSV file, the CSV header's names as keys in the same order, numbers equal as doubles (null for
an empty cell, inf or nan), text equal as text. Used by the CLI tests of every --format jsonl."""
import csv
import json
import math
import sys


def same(j, c):
    if j is None:
        return c == "" or c in ("inf", "-inf", "nan", "-nan")
    if isinstance(j, bool) or isinstance(j, str):
        return str(j) == c
    try:
        return float(c) == j and not math.isnan(j)
    except ValueError:
        return False


def main():
    jpath, cpath = sys.argv[1], sys.argv[2]
    rows = [json.loads(line) for line in open(jpath)]
    with open(cpath, newline="") as f:
        table = list(csv.reader(f))
    head, body = table[0], table[1:]
    if len(rows) != len(body):
        sys.exit(f"{len(rows)} JSON rows, {len(body)} CSV rows")
    for i, (j, c) in enumerate(zip(rows, body)):
        if list(j) != head:
            sys.exit(f"row {i}: keys {list(j)}, CSV header {head}")
        for k, v in zip(head, c):
            if not same(j[k], v):
                sys.exit(f"row {i}, {k}: JSON {j[k]!r}, CSV {v!r}")


main()
