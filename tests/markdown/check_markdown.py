#!/usr/bin/env python3
"""Markdown written by qtutor sheet, through other tools.

    check_markdown.py --user-text FILE [--katex KATEX_JS] MD_FILE...

For every file:
  * its $...$ spans, found by pandoc's tex_math_dollars rule (an opening $ with no
    space after it, a closing $ with no space before it and no digit after it, no
    unescaped $ that is not a delimiter);
  * pandoc -f markdown -t html --mathjax: no error and no warning, and the math
    elements of its HTML, in order, are exactly those spans;
  * cmark-gfm with GitHub's extensions (table, strikethrough, autolink, tagfilter):
    every span found verbatim in its HTML (HTML-escaped as cmark escapes text), so
    no emphasis, no eaten backslash, no raw HTML, no table cell split inside it;
    no bullet list and as many headings as the source's # lines;
    every table row with as many cells as its header, none empty; every picture
    found next to the file;
  * no Unicode mathematics outside the spans (is_math_character below), once the
    user text listed in --user-text (names, ids, titles: one a line) and the alt
    text of images are taken out;
  * every line of --user-text shown as written (tags out, entities read) in
    the HTML of some file, by pandoc and by cmark-gfm;
  * with --katex, every span typeset by KaTeX (node) with throwOnError.
Prints one line per problem (at most 20 a file, CHECK_MARKDOWN_LINES) and exits 1 when there is one.
"""
import argparse
import html
import json
import os
import re
import subprocess
import sys
import unicodedata

# Unicode mathematics that must not stand outside $...$: the math symbols (general
# category Sm: = + < > | ~ are ASCII and allowed as text), Greek letters,
# superscripts and subscripts, combining accents (q̃, v̂, v⃗), arrows, the
# mathematical blocks, primes and the few Latin-1 signs mathematics uses.
MATH_RANGES = [
    (0x0300, 0x036F),    # combining diacritical marks (tilde, circumflex over a letter)
    (0x0370, 0x03FF),    # Greek and Coptic
    (0x2070, 0x209F),    # superscripts and subscripts
    (0x20D0, 0x20FF),    # combining marks for symbols (the vector arrow U+20D7)
    (0x2100, 0x214F),    # letterlike symbols
    (0x2190, 0x21FF),    # arrows
    (0x2200, 0x22FF),    # mathematical operators (− √ ≈ ≠ ≤ ∈ …)
    (0x2300, 0x23FF),    # miscellaneous technical (⌈ ⌉ …)
    (0x27C0, 0x27EF),    # miscellaneous mathematical symbols A (⟨ ⟩)
    (0x2980, 0x2AFF),    # miscellaneous mathematical symbols B, supplemental operators
    (0x1D400, 0x1D7FF),  # mathematical alphanumeric symbols
]
MATH_SINGLES = {0x00B0, 0x00B1, 0x00B2, 0x00B3, 0x00B7, 0x00B9, 0x00D7, 0x00F7, 0x00AC,
                0x2016, 0x2022, 0x2032, 0x2033, 0x2034}


def is_math_character(c):
    code = ord(c)
    if code < 0x80:
        return False
    return (code in MATH_SINGLES or unicodedata.category(c) == "Sm"
            or any(low <= code <= high for low, high in MATH_RANGES))


class Problems:
    def __init__(self, name):
        self.name = name
        self.lines = []

    def add(self, text):
        self.lines.append(text)

    def report(self):
        limit = int(os.environ.get("CHECK_MARKDOWN_LINES", "20"))
        for line in self.lines[:limit]:
            print(f"{self.name}: {line}")
        if len(self.lines) > limit:
            print(f"{self.name}: ... and {len(self.lines) - limit} more")
        return not self.lines


def line_of(text, at):
    return text.count("\n", 0, at) + 1


def math_spans(md, problems):
    """The (start, end, tex) of every $...$ span; end is past the closing $."""
    spans = []
    i = 0
    while i < len(md):
        c = md[i]
        if c == "\\":
            i += 2
            continue
        if c == "`":
            run = len(md[i:]) - len(md[i:].lstrip("`"))
            close = md.find("`" * run, i + run)
            i = len(md) if close < 0 else close + run
            continue
        if c != "$":
            i += 1
            continue
        if md.startswith("$$", i):
            problems.add(f"line {line_of(md, i)}: display math $$ (keep math inline)")
            i += 2
            continue
        j = i + 1
        while j < len(md) and md[j] not in "$\n":
            j += 2 if md[j] == "\\" else 1
        if j >= len(md) or md[j] != "$":
            problems.add(f"line {line_of(md, i)}: a $ that opens no span on its line")
            i = j
            continue
        tex = md[i + 1:j]
        where = f"line {line_of(md, i)}: ${tex}$"
        if not tex or tex[0].isspace():
            problems.add(f"{where}: space (or nothing) after the opening $")
        elif tex[-1].isspace():
            problems.add(f"{where}: space before the closing $")
        elif j + 1 < len(md) and md[j + 1].isdigit():
            problems.add(f"{where}: a digit after the closing $")
        spans.append((i, j + 1, tex))
        i = j + 1
    return spans


def run(command, cwd, stdin=None):
    return subprocess.run(command, cwd=cwd, input=stdin, capture_output=True, text=True)


def visible_text(out):
    """The text of HTML as a reader sees it: tags out, entities read."""
    return html.unescape(re.sub(r"<[^>]*>", "", out))


def check_pandoc(md, spans, folder, problems, shown):
    result = run(["pandoc", "-f", "markdown", "-t", "html", "--mathjax", "--wrap=none", "--fail-if-warnings"], folder, md)
    if result.returncode != 0 or result.stderr.strip():
        problems.add(f"pandoc -t html: status {result.returncode}: {result.stderr.strip()}")
        return
    shown.append(visible_text(result.stdout))
    found = [html.unescape(m) for m in re.findall(r'<span class="math inline">\\\((.*?)\\\)</span>', result.stdout,
                                                 re.S)]
    if re.search(r'class="math display"', result.stdout):
        problems.add("pandoc -t html: display math")
    expected = [tex for _, _, tex in spans]
    if found != expected:
        for k, (want, got) in enumerate(zip(expected, found)):
            if want != got:
                problems.add(f"pandoc -t html: math span {k + 1} is {got!r}, the source has {want!r}")
                break
        if len(found) != len(expected):
            problems.add(f"pandoc -t html: {len(found)} math spans, the source has {len(expected)}")


def cmark_escape(text):
    return text.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;").replace('"', "&quot;")


def gfm_cells(row):
    """The cells of a GFM table row: split on every | not escaped by a backslash."""
    body = row.strip()
    body = body[1:] if body.startswith("|") else body
    body = body[:-1] if body.endswith("|") and not body.endswith("\\|") else body
    return re.split(r"(?<!\\)\|", body)


def check_cmark(md, spans, folder, problems, shown):
    extensions = ["-e", "table", "-e", "strikethrough", "-e", "autolink", "-e", "tagfilter"]
    result = run(["cmark-gfm", *extensions], folder, md)
    if result.returncode != 0 or result.stderr.strip():
        problems.add(f"cmark-gfm: status {result.returncode}: {result.stderr.strip()}")
        return
    out = result.stdout
    shown.append(visible_text(out))
    if "<ul>" in out:
        problems.add("cmark-gfm: a bullet list (a line that starts with - + or *)")
    headings = len(re.findall(r"(?m)^#{1,6} ", md))
    if len(re.findall(r"<h[1-6]>", out)) != headings:
        problems.add(f"cmark-gfm: {len(re.findall(r'<h[1-6]>', out))} headings, the source has {headings}")
    at = 0
    for start, end, tex in spans:
        where = out.find(cmark_escape(md[start:end]), at)
        if where < 0:
            near = out.find(cmark_escape(md[start:start + 12]), at)
            snippet = out[near:near + len(tex) + 40] if near >= 0 else "(its start is gone too)"
            problems.add(f"cmark-gfm: line {line_of(md, start)}: ${tex}$ not intact; the HTML has {snippet!r}")
            continue
        at = where + end - start
    # Tables: each source table as many rows as cmark's, each row the header's cells.
    source_tables = re.findall(r"(?m)(?:^\|.*\n?)+", md)
    html_tables = re.findall(r"<table>.*?</table>", out, re.S)
    if len(source_tables) != len(html_tables):
        problems.add(f"cmark-gfm: {len(html_tables)} tables, the source has {len(source_tables)}")
    for table, rendered in zip(source_tables, html_tables):
        rows = [r for r in table.splitlines() if r.strip()]
        width = len(gfm_cells(rows[0]))
        for row in rows[2:]:
            if len(gfm_cells(row)) != width:
                problems.add(f"table row {row!r}: {len(gfm_cells(row))} cells, its header {width}")
        html_rows = re.findall(r"<tr>(.*?)</tr>", rendered, re.S)
        if len(html_rows) != len(rows) - 1:
            problems.add(f"cmark-gfm: a table of {len(html_rows)} rows, the source has {len(rows) - 1}")
        for r in html_rows:
            cells = re.findall(r"<t[hd][^>]*>(.*?)</t[hd]>", r, re.S)
            if len(cells) != width or any(not c.strip() for c in cells):
                problems.add(f"cmark-gfm: table row {r.strip()!r}: not {width} cells with text")
    for source in re.findall(r'<img src="([^"]*)"', out):
        if not os.path.isfile(os.path.join(folder, html.unescape(source))):
            problems.add(f"picture {source} is not next to the file")


def check_characters(md, spans, user_text, problems):
    text = list(md)
    for start, end, _ in spans:
        text[start:end] = [" "] * (end - start)
    text = "".join(text)
    # An image's alt text is an attribute, not typeset (pandoc's LaTeX drops it; the
    # template keeps the image from standing alone as a figure): Unicode for screen readers.
    for alt in re.finditer(r"!\[((?:\\.|[^\]\\])*)\]\(", text):
        text = text[:alt.start(1)] + " " * (alt.end(1) - alt.start(1)) + text[alt.end(1):]
    for user in sorted(user_text, key=len, reverse=True):
        text = text.replace(user, " " * len(user))
    for at, c in enumerate(text):
        if is_math_character(c):
            line_start = text.rfind("\n", 0, at) + 1
            line_end = text.find("\n", at)
            problems.add(f"line {line_of(md, at)}: U+{ord(c):04X} {c} outside $...$ in "
                         f"{md[line_start:line_end if line_end >= 0 else None].strip()!r}")


KATEX_RUNNER = r"""
const katex = require(process.argv[1]);
const spans = JSON.parse(require("fs").readFileSync(0, "utf8"));
const failed = [];
for (const tex of spans) {
  try { katex.renderToString(tex, {throwOnError: true}); } catch (e) { failed.push([tex, e.message]); }
}
process.stdout.write(JSON.stringify(failed));
"""


def check_katex(katex_js, all_spans, problems):
    result = subprocess.run(["node", "-e", KATEX_RUNNER, katex_js], input=json.dumps(sorted(all_spans)),
                            capture_output=True, text=True)
    if result.returncode != 0:
        problems.add(f"node: status {result.returncode}: {result.stderr.strip()}")
        return
    for tex, message in json.loads(result.stdout):
        problems.add(f"KaTeX refuses ${tex}$: {message}")


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--user-text", required=True)
    parser.add_argument("--katex")
    parser.add_argument("files", nargs="+")
    args = parser.parse_args()
    with open(args.user_text, encoding="utf-8") as f:
        user_text = [line.rstrip("\n") for line in f if line.strip()]
    ok = True
    counts = {"files": 0, "spans": 0}
    all_spans = set()
    shown = {"pandoc": [], "cmark-gfm": []}
    for name in args.files:
        problems = Problems(name)
        with open(name, encoding="utf-8") as f:
            md = f.read()
        spans = math_spans(md, problems)
        folder = os.path.dirname(os.path.abspath(name))
        check_pandoc(md, spans, folder, problems, shown["pandoc"])
        check_cmark(md, spans, folder, problems, shown["cmark-gfm"])
        check_characters(md, spans, user_text, problems)
        if not spans:
            problems.add("no $...$ span at all")
        counts["files"] += 1
        counts["spans"] += len(spans)
        all_spans.update(tex for _, _, tex in spans)
        ok = problems.report() and ok
    problems = Problems("user text")
    for tool, texts in shown.items():
        for user in user_text:
            if not any(user in text for text in texts):
                problems.add(f"{tool} shows {user!r} in no file as written")
    ok = problems.report() and ok
    if args.katex:
        problems = Problems("KaTeX")
        check_katex(args.katex, all_spans, problems)
        ok = problems.report() and ok
    print(f"check_markdown: {counts['files']} files, {counts['spans']} math spans ({len(all_spans)} different)"
          f"{', KaTeX' if args.katex else ''}: {'all intact' if ok else 'PROBLEMS above'}")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
