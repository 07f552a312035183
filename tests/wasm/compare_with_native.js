// Replays the requests wasm_corpus wrote through the WebAssembly module and
// compares each response with the native one (see same()); on a difference it
// names the members that differ (verdict, score, components, mistake, ...) for the
// first few. Fails on any difference, and on a corpus that does not cover what it
// must: 10,000 checks, every verdict, named mistakes.
//   node compare_with_native.js MODULE.js CORPUS.jsonl
'use strict';
const fs = require('fs');
const path = require('path');

const fail = (message) => { console.error('FAIL: ' + message); process.exit(1); };

// Whether two parsed responses are the same. Everything must be equal but the
// doubles under a "value" member (the decimals shown beside an exact value), which
// may differ in their last bits: core sums surds in long double, 80 bits on x86-64
// and 128 in WebAssembly, and acos and cos come from glibc natively, from musl in
// the module. A relative difference of 1e-12 is far below the 3 significant figures
// (or 0.001) the checker judges by; the verdict, score and everything else are exact.
function same(a, b, inValue) {
  if (typeof a === 'number' && typeof b === 'number') {
    return a === b || (inValue && Math.abs(a - b) <= 1e-12 * Math.max(1, Math.abs(a)));
  }
  if (Array.isArray(a) && Array.isArray(b)) return a.length === b.length && a.every((x, i) => same(x, b[i], inValue));
  if (a && b && typeof a === 'object' && typeof b === 'object' && !Array.isArray(a) && !Array.isArray(b)) {
    const keys = Object.keys(a);
    return keys.length === Object.keys(b).length && keys.every((k) => k in b && same(a[k], b[k], inValue || k === 'value'));
  }
  return a === b;
}

async function main() {
  const [modulePath, corpusPath] = process.argv.slice(2);
  if (!modulePath || !corpusPath) fail('usage: node compare_with_native.js MODULE.js CORPUS.jsonl');
  const started = Date.now();
  const core = await require(path.resolve(modulePath))();
  const lines = fs.readFileSync(corpusPath, 'utf8').split('\n').filter((line) => line.length > 0);
  const verdicts = {};
  const calls = {};
  let checks = 0, mistakes = 0, differences = 0, lastBits = 0;
  for (const line of lines) {
    const {request, response} = JSON.parse(line);
    const wasm = core.callText(request);
    const asked = JSON.parse(request);
    const native = JSON.parse(response);
    calls[asked.call] = (calls[asked.call] || 0) + 1;
    if (asked.call === 'check' && !native.error) {
      ++checks;
      verdicts[native.verdict] = (verdicts[native.verdict] || 0) + 1;
      if (native.mistake) ++mistakes;
    }
    if (wasm === response) continue;
    const mine = JSON.parse(wasm);
    if (same(native, mine, false)) {
      ++lastBits;
      continue;
    }
    if (++differences > 5) continue;
    const members = [...new Set([...Object.keys(native), ...Object.keys(mine)])]
      .filter((key) => !same(native[key], mine[key], key === 'value'));
    console.error(`difference ${differences}: ${asked.call} of ${asked.item ? asked.item.id : '-'} ` +
                  `answer ${JSON.stringify(asked.answer)}`);
    for (const key of members) {
      console.error(`  ${key}: native ${JSON.stringify(native[key])}\n  ${' '.repeat(key.length)}  wasm   ${JSON.stringify(mine[key])}`);
    }
  }
  const seconds = ((Date.now() - started) / 1000).toFixed(1);
  console.log(`${lines.length} requests (${JSON.stringify(calls)}) in ${seconds} s; ${checks} checks: ` +
              `${JSON.stringify(verdicts)}, ${mistakes} named mistakes; ${differences} differences ` +
              `(and ${lastBits} responses identical but for the last bits of a shown decimal)`);
  if (differences > 0) fail(`${differences} responses of the WebAssembly module differ from the native ones`);
  if (checks < 10000) fail(`only ${checks} checks in the corpus (10,000 wanted)`);
  for (const verdict of ['correct', 'partially_correct', 'incorrect', 'invalid']) {
    if (!verdicts[verdict]) fail(`no answer of the corpus is ${verdict}`);
  }
  if (mistakes === 0) fail('no answer of the corpus names a mistake');
}

main().catch((error) => fail(error.stack || String(error)));
