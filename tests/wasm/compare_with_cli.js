// The module's check and steps against the qtutor binary, for every item of a
// sheet's JSON answer key: core.check(item, answer) must be what `qtutor check
// --format json` prints, member for member and number for number (its "text"
// byte for byte what it prints without --format json), and
// core.steps(item).text what `qtutor solve KIND OPERANDS` prints; and
// core.readAnswer(kind, answer), the homework pages' reading without the key, the
// reading of check without its label.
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
  let compared = 0, readings = 0;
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
      // Read with the kind alone (a homework page's preview): the reading of check, unlabelled,
      // or none when check read it only in a named mistake's shape.
      const alone = core.readAnswer(item.kind, answer);
      if (alone.error) fail(`readAnswer of ${item.id}: ${alone.error}`);
      const inShape = mine.read !== null && mine.read.shape === item.check.shape;
      if (inShape !== (alone.read !== null) || (!mine.read && alone.message !== mine.message) ||
          (inShape && (!isDeepStrictEqual(alone.read.value, mine.read.value) || alone.read.shape !== mine.read.shape ||
                       // parts are labelled part by part ("a = 5, v⃗ = (3, 1, 7)"), the rest in front ("N(q) = 36")
                       (item.check.shape !== 'parts' && (!mine.read.text.endsWith(alone.read.text) ||
                                                         !mine.read.ascii.endsWith(alone.read.ascii)))))) {
        fail(`readAnswer of ${item.id}, answer ${JSON.stringify(answer)}:\n${JSON.stringify(alone)}\ncheck ${JSON.stringify(mine)}`);
      }
      ++readings;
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
  if (readings !== compared) fail('not every answer was read with its kind alone');
  console.log(`${compared} checks, ${readings} readings with the kind alone and ${items.length} solutions of ${items.length} items: as the qtutor binary prints them`);
}

main().catch((error) => fail(error.stack || String(error)));
