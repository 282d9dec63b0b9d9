"""Strips what changes from run to run from the outputs that scripts/golden.sh
records, in place: wall-clock timings and what is computed from them (compute
ms, decisions/s, the profile's shares, checks/s, steps/s), and the version.
Simulated times (recovery_time, "time s", "median s") are results and stay.

JSON and JSON-lines files lose the keys named like a timing; CSV files lose
such columns; text tables (a header line over a line of dashes) print `*` in
such columns, with their cells joined by ` | ` so that a narrower number does
not move the rest of the line. PNG, .bt and everything else stay bytes.
"""
import csv
import io
import json
import pathlib
import re
import sys

TIMING_KEY = re.compile(r"(_ms|_seconds|_per_second)$|^version$")
TIMING_COLUMN = re.compile(
    r"\bms\b|/s$|^(sensing|mapping|checking|planning|learning \+ rest)$")
TEXT_PATTERNS = [
    (re.compile(r"^version \S+$", re.M), "version *"),
    (re.compile(r" in [0-9.]+ s on "), " in * s on "),
    (re.compile(r"[0-9.]+ M steps/s"), "* M steps/s"),
    (re.compile(r"[0-9.]+ ms for all fits"), "* ms for all fits"),
]
CELL_SPLIT = re.compile(r"\s{2,}")


def strip_json(value):
    if isinstance(value, dict):
        return {k: strip_json(v) for k, v in value.items()
                if not TIMING_KEY.search(k)}
    if isinstance(value, list):
        return [strip_json(v) for v in value]
    return value


def normalize_json(text):
    return json.dumps(strip_json(json.loads(text)), indent=2) + "\n"


def normalize_jsonl(text):
    lines = [json.dumps(strip_json(json.loads(line)), sort_keys=True)
             for line in text.splitlines() if line.strip()]
    return "\n".join(lines) + "\n"


def normalize_csv(text):
    rows = list(csv.reader(io.StringIO(text)))
    if not rows:
        return text
    keep = [i for i, name in enumerate(rows[0]) if not TIMING_KEY.search(name)]
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    for row in rows:
        writer.writerow([row[i] for i in keep if i < len(row)])
    return out.getvalue()


def normalize_text(text):
    for pattern, replacement in TEXT_PATTERNS:
        text = pattern.sub(replacement, text)
    lines = text.split("\n")
    out = []
    timing = None  # the timing columns of the table being read
    for i, line in enumerate(lines):
        is_header = (i + 1 < len(lines) and lines[i + 1].startswith("---")
                     and set(lines[i + 1].strip()) == {"-"})
        if is_header:
            names = CELL_SPLIT.split(line.strip())
            timing = {j for j, n in enumerate(names) if TIMING_COLUMN.search(n)}
            out.append(" | ".join(names))
            continue
        if timing is not None and set(line.strip()) == {"-"}:
            out.append("---")
            continue
        if timing is not None and line.strip() and not line.startswith("```"):
            cells = CELL_SPLIT.split(line.strip())
            out.append(" | ".join("*" if j in timing else c
                                  for j, c in enumerate(cells)))
            continue
        timing = None
        out.append(line)
    return "\n".join(out)


def main(root):
    for path in sorted(pathlib.Path(root).rglob("*")):
        if not path.is_file():
            continue
        suffix = path.suffix
        if suffix in (".png", ".bt", ".ot"):
            continue
        text = path.read_text()
        if suffix == ".json":
            text = normalize_json(text)
        elif suffix == ".jsonl":
            text = normalize_jsonl(text)
        elif suffix == ".csv":
            text = normalize_csv(text)
        else:
            text = normalize_text(text)
        path.write_text(text)


if __name__ == "__main__":
    main(sys.argv[1])
