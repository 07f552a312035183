#!/usr/bin/env bash
# The Markdown of `qtutor sheet` (worksheets, answer keys, class keys) of every
# section and level through other tools: pandoc to HTML and cmark-gfm on every
# file, KaTeX on every math span, pandoc to PDF (pdflatex) on one combined
# sample; check_markdown.py says what each must show.
#   tests/markdown/markdown_tools.sh QTUTOR KATEX_JS
# A missing tool skips (exit 77) on a developer's machine and fails in CI.
set -euo pipefail
qtutor=$1 katex=$2
here=$(cd "$(dirname "$0")" && pwd)
missing() {
  [[ -n ${CI:-} ]] && { echo "markdown_tools: $1 is missing in CI" >&2; exit 1; }
  echo "markdown_tools: $1 is not installed: skipped" >&2
  exit 77
}
for tool in pandoc cmark-gfm pdflatex rsvg-convert node python3 pdftotext; do
  command -v "$tool" >/dev/null || missing "$tool"
done
[[ -f $katex ]] || missing "$katex (libjs-katex)"

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# Names that pdflatex can set (the PDF sample), one with every Markdown and pandoc
# special; and names in other scripts with a title of Unicode mathematics, which
# are user text and stay as written.
cat > "$work/latin.csv" <<'CSV'
id,name
s01,Ana García
s02,Seán O'Brien
s03,"Ann *B* _c_ [e](f) <g> & #1 $5 ~h~ ^i^ --j... ""k"""
CSV
cat > "$work/world.csv" <<'CSV'
id,name
w1,李娜
w2,Ελένη Παπαδοπούλου
w3,Амира Хаддад
w4,Nguyễn Thị Hương
w5,Jonas Öberg
CSV
world_title="Quaternions: θ, q₁q₂ and √2 — homework"
{
  echo "Quaternions: homework"
  echo "$world_title"
  tail -n +2 "$work/latin.csv" | python3 -c 'import csv, sys; [print(r[1]) for r in csv.reader(sys.stdin)]'
  tail -n +2 "$work/world.csv" | cut -d, -f2
} > "$work/user-text.txt"

files=()
for level in easy medium hard; do
  "$qtutor" sheet -q --students "$work/latin.csv" --sections all --count 2 --seed 5 --difficulty "$level" \
    --formats md --out "$work/latin-$level"
  files+=("$work/latin-$level"/class-key.md "$work/latin-$level"/s0*/*.md)
done
"$qtutor" sheet -q --students "$work/world.csv" --sections all --count 1 --seed 9 --title "$world_title" \
  --formats md --out "$work/world"
"$qtutor" sheet -q --sections all --count 1 --seed 3 --difficulty hard --rationalize --formats md --out "$work/one"
files+=("$work/world"/class-key.md "$work/world"/w*/*.md "$work/one"/*.md)

python3 "$here/check_markdown.py" --user-text "$work/user-text.txt" --katex "$katex" "${files[@]}"

# pandoc to PDF with pdflatex: a worksheet, its answer key (with pictures, which
# pandoc converts with rsvg-convert) and the class key, in one document.
sample=$work/latin-hard/s03
status=0
(cd "$sample" && pandoc -f markdown --pdf-engine=pdflatex --fail-if-warnings worksheet.md answer-key.md \
  ../class-key.md -o "$work/sample.pdf") > "$work/pandoc-pdf.log" 2>&1 || status=$?
if [[ $status -ne 0 || -s $work/pandoc-pdf.log ]]; then
  echo "markdown_tools: pandoc -t pdf: status $status" >&2
  cat "$work/pandoc-pdf.log" >&2
  exit 1
fi
pdftotext -raw "$work/sample.pdf" "$work/sample.txt"
# Every name as written (pandoc's LaTeX leaves ' to LaTeX, which sets it as ’,
# and writes ^ as \^{}, which the font sets as ˆ), and every exercise twice: on
# the worksheet and in the key.
python3 - "$work/latin.csv" "$work/sample.txt" "$sample/answer-key.md" <<'PY'
import csv, re, sys
text = open(sys.argv[2], encoding="utf-8").read().replace("\u2019", "'").replace("\u02c6", "^")
names = [row["name"] for row in csv.DictReader(open(sys.argv[1], encoding="utf-8"))]
lost = [n for n in names if n not in text]
if lost:
    sys.exit(f"markdown_tools: the PDF lacks the names {lost}")
count = len(re.findall(r"(?m)^### Exercise ", open(sys.argv[3], encoding="utf-8").read()))
words = " ".join(text.split())
short = [n for n in range(1, count + 1) if len(re.findall(rf"Exercise {n} \(\d+ points?\)", words)) < 2]
if count == 0 or short:
    sys.exit(f"markdown_tools: the PDF shows exercises {short} of {count} fewer than twice")
print(f"markdown_tools: pandoc -t pdf: every name, each of the {count} exercises on the worksheet and in the key")
PY
