"""CSV tables of the benchmarks: a list of dicts, the first one's keys as the header."""
import csv
import os


def write_csv(directory, name, rows):
    with open(os.path.join(directory, name), "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        writer.writeheader()
        writer.writerows(rows)
    print("writing %s/%s" % (directory, name))
