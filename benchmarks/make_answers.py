#!/usr/bin/python3
"""Writes a class's answers CSV (student_id,item,answer) for an answer key, for scripts/bench.

    make_answers.py KEY.json ANSWERS.csv ROWS [SEED]

One row per student and item of the key, in the key's order, until ROWS rows are written: a
realistic mix of answers that are right (the key's exact values, or its decimals to 4
significant figures), wrong (a component off by one) and unreadable (cut short). Reads the key
line by line (qtutor writes one item a line), so that a key of any size is never held whole.
"""

import json
import random
import re
import sys

ITEM_ID = re.compile(r',"id":"([^"]*)","kind":"')
STUDENT = re.compile(r'^\s*\{"student": (\{[^}]*\}|null)')


def decimal(value):
    return f"{value:.4g}"


def written(shape, values):
    """The answer text of the values laid out by shape."""
    if shape in ("scalar", "angle"):
        return values
    if shape == "vector":
        return "(" + ", ".join(values) + ")"
    if shape == "quaternion":
        return "[" + ", ".join(values) + "]"
    if shape == "parts":
        return values["real"] + ", (" + ", ".join(values["vector"]) + ")"
    if shape == "matrix":
        return "[" + ", ".join("[" + ", ".join(row) + "]" for row in values) + "]"
    raise ValueError(shape)


def leaves(shape, values, convert):
    if shape in ("scalar", "angle"):
        return convert(values)
    if shape == "parts":
        return {"real": convert(values["real"]), "vector": [convert(v) for v in values["vector"]]}
    if shape == "matrix":
        return [[convert(v) for v in row] for row in values]
    return [convert(v) for v in values]


def off_by_one(shape, values):
    if shape in ("scalar", "angle"):
        return f"({values}) + 1"
    if shape == "parts":
        return {"real": f"({values['real']}) + 1", "vector": values["vector"]}
    if shape == "matrix":
        return [[f"({values[0][0]}) + 1", *values[0][1:]], *values[1:]]
    return [f"({values[0]}) + 1", *values[1:]]


def answer_text(answer, rng):
    shape = answer["shape"]
    roll = rng.random()
    if roll < 0.55:
        return written(shape, answer["exact"])
    if roll < 0.75:
        return written(shape, leaves(shape, answer["value"], decimal))
    if roll < 0.95:
        return written(shape, off_by_one(shape, answer["exact"]))
    text = written(shape, answer["exact"])
    return text[: max(1, len(text) // 2)]


def csv_field(text):
    if any(c in text for c in ',"\n'):
        return '"' + text.replace('"', '""') + '"'
    return text


def main():
    if len(sys.argv) not in (4, 5):
        sys.exit(__doc__)
    rows = int(sys.argv[3])
    rng = random.Random(int(sys.argv[4]) if len(sys.argv) == 5 else 1)
    decoder = json.JSONDecoder()
    written_rows = 0
    student = None
    with open(sys.argv[1], encoding="utf-8") as key, open(sys.argv[2], "w", encoding="utf-8") as out:
        out.write("student_id,item,answer\n")
        for line in key:
            match = STUDENT.match(line)
            if match:
                student = json.loads(match.group(1))
                continue
            if not line.lstrip().startswith('{"answer":'):
                continue
            if student is None:
                sys.exit("make_answers: the key has no roster (made without --students)")
            answer, _ = decoder.raw_decode(line, line.index('{"answer":') + len('{"answer":'))
            item = ITEM_ID.search(line).group(1)
            out.write(f"{csv_field(student['id'])},{csv_field(item)},{csv_field(answer_text(answer, rng))}\n")
            written_rows += 1
            if written_rows == rows:
                break
    if written_rows < rows:
        sys.exit(f"make_answers: the key has only {written_rows} items, not {rows}")


if __name__ == "__main__":
    main()
