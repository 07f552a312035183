// The JavaScript API of qtutor's core, appended to the module emscripten writes
// (--post-js), so that it works the same in a browser page and in node:
//
//   const core = await createQtutorCore();           // node: require('./qtutor-core.js')()
//   core.read(item, '[4, 3, 4, 7]')   → {read: {shape, text, ascii, latex, value}} ("Read as: …")
//   core.readAnswer('product', '[4, 3, 4, 7]') → the same with no key item (homework pages)
//   core.check(item, '[4, 3, 4, 7]')  → the report of `qtutor check --format json`, and its text
//   core.steps(item)                  → {steps: [...], text, solution}, as `qtutor solve` shows them
//   core.practice('norm', 'easy', 7)  → {exercises: [{item, prompt, prompt_latex}]}
//
// `item` is an item of the JSON answer key (`qtutor sheet --formats json`), as an
// object or as its JSON text (text keeps integers above 2^53 exact). A refused
// input gives {error: 'one line'}. src/qtutor/wasm/web_api.hpp documents each call.

// The request as JSON text; an item given as text goes in unparsed.
function qtutorRequest(call, item, members) {
  const fields = Object.assign({call: call}, members);
  let text = JSON.stringify(fields);
  if (item !== undefined) {
    const itemText = typeof item === 'string' ? item : JSON.stringify(item);
    text = text.slice(0, -1) + ',"item":' + itemText + '}';
  }
  return text;
}

// One call into C++: the request copied into the module's memory, the response copied out.
Module['callText'] = function (requestText) {
  const size = lengthBytesUTF8(requestText) + 1;
  const request = _malloc(size);
  try {
    stringToUTF8(requestText, request, size);
    return UTF8ToString(_qtutor_call(request));
  } finally {
    _free(request);
  }
};

Module['read'] = function (item, answer) {
  return JSON.parse(Module['callText'](qtutorRequest('read', item, {answer: answer})));
};
Module['readAnswer'] = function (kind, answer) {
  return JSON.parse(Module['callText'](qtutorRequest('read_answer', undefined, {kind: kind, answer: answer})));
};
Module['check'] = function (item, answer) {
  return JSON.parse(Module['callText'](qtutorRequest('check', item, {answer: answer})));
};
Module['steps'] = function (item) {
  return JSON.parse(Module['callText'](qtutorRequest('steps', item, {})));
};
Module['practice'] = function (sections, difficulty, seed) {
  const members = {sections: sections, difficulty: difficulty, seed: typeof seed === 'bigint' ? seed.toString() : seed};
  return JSON.parse(Module['callText'](qtutorRequest('practice', undefined, members)));
};
