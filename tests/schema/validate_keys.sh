#!/usr/bin/env bash
# The JSON answer key of every level and kind of sheet, validated against the
# schema by python3-jsonschema and by ajv-cli in strict mode; and two broken keys
# (one rule of an if/then each) that both must refuse, so that a validator that
# checks nothing cannot pass.
#   tests/schema/validate_keys.sh QTUTOR SCHEMA NPM_DIR ROSTER
# A missing validator skips (exit 77) on a developer's machine and fails in CI.
set -euo pipefail
qtutor=$1 schema=$2 npm_dir=$3 roster=$4
missing() {
  [[ -n ${CI:-} ]] && { echo "schema_validators: $1 is missing in CI" >&2; exit 1; }
  echo "schema_validators: $1 is not installed: skipped" >&2
  exit 77
}
# Debian's python3-jsonschema, ahead of any copy pip put in /usr/local.
debian_python=(env PYTHONPATH=/usr/lib/python3/dist-packages python3)
"${debian_python[@]}" -c 'import jsonschema, sys; sys.exit(not jsonschema.__file__.startswith("/usr/lib/python3/"))' \
  2>/dev/null || missing "python3-jsonschema"
command -v node >/dev/null || missing "node"
ajv=$npm_dir/node_modules/.bin/ajv
[[ -x $ajv ]] || missing "ajv-cli (npm ci in $npm_dir)"

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
keys=()
for level in easy medium hard; do
  # The key next to every other format, for a roster, and alone for one sheet, rationalized.
  "$qtutor" sheet -q --students "$roster" --count 2 --seed 7 --difficulty "$level" \
    --formats md,tex,json,html,moodle --out "$work/roster-$level"
  "$qtutor" sheet -q --count 1 --seed 11 --difficulty "$level" --formats json --rationalize --out "$work/one-$level"
  # The optional sections (units, compose, from-matrix, axis-angle, word-problems), which `all` leaves out.
  "$qtutor" sheet -q --count 3 --seed 16 --difficulty "$level" --sections units,compose,from-matrix,axis-angle,word-problems --formats json,moodle \
    --out "$work/optional-$level"
  keys+=("$work/roster-$level/answer-key.json" "$work/one-$level/answer-key.json" "$work/optional-$level/answer-key.json")
done
# A sheet from the example plan file, whose key records the plan.
"$qtutor" sheet -q --plan "$(dirname "$roster")/plan.json" --students "$roster" --formats json --out "$work/plan"
keys+=("$work/plan/answer-key.json")

# Broken copies: a product that accepts -q, and an angle without its tolerance in degrees.
python3 - "$work/roster-hard/answer-key.json" "$work" <<'PY'
import json, sys
key = json.load(open(sys.argv[1]))
items = [i for v in key["variants"] for i in v["items"]]
product = next(i for i in items if i["kind"] == "product")
product["check"]["accept_negated"] = True
json.dump(key, open(sys.argv[2] + "/broken-negated.json", "w"))
key = json.load(open(sys.argv[1]))
items = [i for v in key["variants"] for i in v["items"]]
angle = next(i for i in items if i["answer"]["shape"] == "angle")
del angle["check"]["tolerance"]["degrees"]
json.dump(key, open(sys.argv[2] + "/broken-tolerance.json", "w"))
PY
broken=("$work/broken-negated.json" "$work/broken-tolerance.json")

# python3-jsonschema, with the validator of the draft the schema declares.
"${debian_python[@]}" - "$schema" "${keys[@]}" -- "${broken[@]}" <<'PY'
import json, sys
from importlib.metadata import version
import jsonschema
schema = json.load(open(sys.argv[1]))
assert schema["$schema"] == "http://json-schema.org/draft-07/schema#", schema["$schema"]
cls = jsonschema.validators.validator_for(schema)
assert cls is jsonschema.Draft7Validator, cls
cls.check_schema(schema)
validator = cls(schema)
args = sys.argv[2:]
split = args.index("--")
failed = 0
for path in args[:split]:
    errors = list(validator.iter_errors(json.load(open(path))))
    for e in errors[:3]:
        print(f"jsonschema: {path}: {list(e.absolute_path)}: {e.message}", file=sys.stderr)
    failed += bool(errors)
for path in args[split + 1:]:
    if validator.is_valid(json.load(open(path))):
        print(f"jsonschema: {path} is broken but passed", file=sys.stderr)
        failed += 1
print(f"jsonschema {version('jsonschema')} ({jsonschema.__file__}): {split} keys valid, {len(args) - split - 1} broken keys refused" if not failed else "jsonschema: FAILED")
sys.exit(1 if failed else 0)
PY

# ajv-cli, strict mode (strictTypes, strictRequired, strictTuples ...), draft-07.
ajv_args=(--spec=draft7 --strict=true --all-errors -s "$schema")
for key in "${keys[@]}"; do ajv_args+=(-d "$key"); done
"$ajv" validate "${ajv_args[@]}"
for key in "${broken[@]}"; do
  if "$ajv" validate --spec=draft7 --strict=true -s "$schema" -d "$key" >/dev/null 2>&1; then
    echo "ajv: $key is broken but passed" >&2
    exit 1
  fi
done
echo "ajv --strict: ${#keys[@]} keys valid, ${#broken[@]} broken keys refused"
