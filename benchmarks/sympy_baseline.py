#!/usr/bin/python3
"""The baseline a user would otherwise write: the answers of qtutor's exercise mix computed with SymPy.

    sympy_baseline.py MIX.tsv QTUTOR_ANSWERS.tsv QTUTOR_SECONDS_PER_EXERCISE [QTUTOR_ANSWERS_ONLY_SECONDS]

MIX.tsv has one exercise a line: the kind and its operands as `qtutor solve KIND OPERANDS...`
reads them, tab-separated (benchmarks/make_solve_mix.py writes it from an answer key).
QTUTOR_ANSWERS.tsv is what qtutor_solve_mix computed for the same lines: the kind, then each
value of the answer, "=" and the exact value in qtutor's ASCII notation, or "~" and a decimal.

For every exercise this script computes the exact answer with SymPy (sympy.Quaternion where it
has the operation, each component simplified with sympy.simplify, as one would to get a clean
answer), timing only that computation in CPU seconds (no parsing, no comparison), then compares it with
qtutor's: exact answers must be equal exactly (their difference simplifies to 0, or agrees to
50 digits), decimals within 1e-9. Prints the times per exercise and the ratios (qtutor with its
steps, and qtutor's answers alone when that time is given); exits 1 when any answer differs.
"""

import sys
import time

import sympy as sp
from sympy.algebras.quaternion import Quaternion
from sympy.parsing.sympy_parser import parse_expr, rationalize, standard_transformations

TRANSFORMS = standard_transformations + (rationalize,)


def split_top(text):
    """Comma-separated parts of text, ignoring commas inside parentheses or brackets."""
    parts, depth, current = [], 0, ""
    for c in text:
        if c in "([":
            depth += 1
        elif c in ")]":
            depth -= 1
        if c == "," and depth == 0:
            parts.append(current.strip())
            current = ""
        else:
            current += c
    parts.append(current.strip())
    return parts


def number(text):
    return parse_expr(text.replace("^", "**"), transformations=TRANSFORMS)


def operand(text):
    """[a, b, c, d] -> Quaternion, (x, y, z) -> Matrix column, else a number."""
    text = text.strip()
    if text.startswith("[") and text.endswith("]"):
        return Quaternion(*[number(p) for p in split_top(text[1:-1])])
    if text.startswith("(") and text.endswith(")") and len(split_top(text[1:-1])) == 3:
        return sp.Matrix([number(p) for p in split_top(text[1:-1])])
    return number(text)


def components(q):
    return [q.a, q.b, q.c, q.d]


def radians(degrees):
    return degrees * sp.pi / 180


def rotation_of(axis, degrees):
    return Quaternion.from_axis_angle(tuple(axis), radians(degrees))


def solve(kind, ops):
    """The answer's values, in qtutor's order, unsimplified."""
    if kind == "parts":
        return components(ops[0])
    if kind == "from-parts":
        return [ops[0], *ops[1]]
    if kind == "norm":
        return [ops[0].norm() ** 2]
    if kind == "length":
        return [ops[0].norm()]
    if kind == "normalize":
        return components(ops[0].normalize())
    if kind == "conjugate":
        q = ops[0]
        return components(Quaternion(q.a, -q.b, -q.c, -q.d))
    if kind == "inverse":
        return components(ops[0].inverse())
    if kind == "dot":
        p, q = ops
        return [p.a * q.a + p.b * q.b + p.c * q.c + p.d * q.d]
    if kind == "add":
        return components(ops[0] + ops[1])
    if kind == "combine":
        a, p, b, q = ops
        return components(a * p + b * q)
    if kind == "product":
        return components(ops[0] * ops[1])
    if kind in ("rotation", "exp"):
        return components(rotation_of(ops[0], ops[1]))
    if kind == "angle":
        p, q = ops[0].normalize(), ops[1].normalize()
        return [sp.acos(p.a * q.a + p.b * q.b + p.c * q.c + p.d * q.d) * 180 / sp.pi]
    if kind == "vector":
        return [0, *ops[0]]
    if kind == "rotate":
        q = ops[0].normalize() if len(ops) == 2 else rotation_of(ops[0], ops[1])
        v = ops[-1]
        return list(Quaternion.rotate_point(tuple(v), q))
    if kind == "matrix":
        return list(ops[0].to_rotation_matrix())
    if kind == "rodrigues":
        axis = ops[0] / ops[0].norm()
        theta = radians(ops[1])
        cross = sp.Matrix([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
        r = sp.cos(theta) * sp.eye(3) + (1 - sp.cos(theta)) * axis * axis.T + sp.sin(theta) * cross
        return list(r)
    raise ValueError(f"unknown kind {kind}")


def agree(mine, theirs):
    """Whether SymPy's value equals qtutor's ("=exact" or "~decimal")."""
    if theirs.startswith("~"):
        return abs(float(sp.N(mine, 30)) - float(theirs[1:])) <= 1e-9 * max(1.0, abs(float(theirs[1:])))
    expected = number(theirs[1:])
    difference = sp.simplify(mine - expected)
    if difference == 0:
        return True
    return abs(sp.N(mine - expected, 60)) < sp.Float(10) ** -50


def main():
    if len(sys.argv) not in (4, 5):
        sys.exit(__doc__)
    mix = [line.rstrip("\n").split("\t") for line in open(sys.argv[1], encoding="utf-8") if line.strip()]
    answers = [line.rstrip("\n").split("\t") for line in open(sys.argv[2], encoding="utf-8") if line.strip()]
    qtutor_seconds = float(sys.argv[3])
    answers_only_seconds = float(sys.argv[4]) if len(sys.argv) == 5 else None
    if len(mix) != len(answers):
        sys.exit(f"sympy_baseline: {len(mix)} exercises but {len(answers)} answers")

    problems = [(row[0], [operand(o) for o in row[1:]]) for row in mix]
    # CPU time of this process, like qtutor_solve_mix: the figures hold on a loaded machine too.
    start = time.process_time()
    results = [[sp.simplify(v) for v in solve(kind, ops)] for kind, ops in problems]
    seconds = (time.process_time() - start) / len(problems)

    wrong = 0
    values = 0
    for number_, (row, mine, theirs) in enumerate(zip(mix, results, answers), start=1):
        if theirs[0] != row[0] or len(theirs) - 1 != len(mine):
            print(f"line {number_}: {row[0]}: qtutor gave {len(theirs) - 1} values, SymPy {len(mine)}")
            wrong += 1
            continue
        for mine_value, their_value in zip(mine, theirs[1:]):
            values += 1
            if not agree(mine_value, their_value):
                print(f"line {number_}: {row[0]} {' '.join(row[1:])}: SymPy {mine_value}, qtutor {their_value[1:]}")
                wrong += 1
    print(f"cross-check: {len(mix)} exercises, {values} values: "
          + ("all agree" if wrong == 0 else f"{wrong} DIFFER"))
    print(f"SymPy {sp.__version__} (python3 {sys.version.split()[0]}): {seconds * 1e3:10.3f} ms CPU per exercise")
    print(f"qtutor solve (steps recorded): {qtutor_seconds * 1e3:10.6f} ms CPU per exercise")
    print(f"ratio: qtutor is {seconds / qtutor_seconds:,.0f} times faster")
    if answers_only_seconds is not None:
        print(f"qtutor answers alone (no steps, as SymPy): {answers_only_seconds * 1e3:10.6f} ms CPU per exercise")
        print(f"ratio: qtutor is {seconds / answers_only_seconds:,.0f} times faster")
    sys.exit(1 if wrong else 0)


if __name__ == "__main__":
    main()
