// The module's check and steps against the qtutor binary, for every item of a
// sheet's JSON answer key: core.check(item, answer) must be what `qtutor check
// --format json` prints, member for member and number for number (its "text"
// byte for byte what it prints without --format json), and
// core.steps(item).text what `qtutor solve KIND OPERANDS` prints.
//   node compare_with_cli.js MODULE.js QTUTOR_BINARY answer-key.json
'use strict';
const fs = require('fs');
const path = require('path');
const {spawnSync} = require('child_process');
const {isDeepStrictEqual} = require('util');

const fail = (message) => { console.error('FAIL: ' + message); process.exit(1); };

// What the binary prints, whatever its exit status (1 for an answer not fully correct).
function qtutor(binary, args) {
  const run = spawnSync(binary, args, {encoding: 'utf8'});
  if (run.error) fail(`${binary}: ${run.error.message}`);
  return run.stdout;
}

async function main() {
  const [modulePath, binary, keyPath] = process.argv.slice(2);
  const core = await require(path.resolve(modulePath))();
  const key = JSON.parse(fs.readFileSync(keyPath, 'utf8'));
  const items = key.variants[0].items;
  let compared = 0;
  for (const item of items) {
    for (const answer of [item.answer.ascii, '[1, 2, 3, 4]', '(1, 2, 3)', '0.5', 'nonsense']) {
      const mine = core.check(item, answer);
      if (mine.error) fail(`check of ${item.id}: ${mine.error}`);
      const text = mine.text;
      delete mine.text;
      const json = qtutor(binary, ['check', '--key', keyPath, '--item', item.id, '--answer', answer, '--format', 'json']);
      if (!isDeepStrictEqual(mine, JSON.parse(json))) {
        fail(`check of ${item.id}, answer ${JSON.stringify(answer)}:\nwasm ${JSON.stringify(mine)}\nqtutor ${json}`);
      }
      if (mine.verdict !== 'invalid') {
        const printed = qtutor(binary, ['check', '--key', keyPath, '--item', item.id, '--answer', answer]);
        if (text !== printed) fail(`check text of ${item.id}, answer ${JSON.stringify(answer)}:\nwasm\n${text}\nqtutor\n${printed}`);
      }
      ++compared;
    }
    const steps = core.steps(item);
    const solved = qtutor(binary, ['solve', item.kind, ...item.parameters.operands]);
    if (steps.text !== solved) fail(`steps of ${item.id}:\nwasm\n${steps.text}\nqtutor solve\n${solved}`);
    if (steps.steps.length === 0 || !solved.includes(steps.steps[0])) fail(`steps of ${item.id}: the first step is not in qtutor solve's`);
  }
  console.log(`${compared} checks and ${items.length} solutions of ${items.length} items: as the qtutor binary prints them`);
}

main().catch((error) => fail(error.stack || String(error)));
