#pragma once

#include <string>
#include <string_view>

namespace qtutor::web {

// The whole API of the WebAssembly module, as one function: a JSON request in,
// a JSON response out, so that one string crosses between JavaScript and C++
// each way (qtutor_api.js wraps each call). The same function is compiled
// natively, which is how the tests hold the module to the native program.
//
// Requests ("item" is an item of the JSON answer key `qtutor sheet --formats json`
// writes, as it is there; each is read back and solved as `qtutor check` does):
//   {"call": "read",  "item": ITEM, "answer": TEXT}
//       → {"read": {shape, text, ascii, latex, value}} as `qtutor check` reads the
//         answer ("Read as: …"), or {"read": null, "message", "position"} when it
//         cannot be read
//   {"call": "read_answer", "kind": KIND, "answer": TEXT}
//       → the same, with no key: read in the shape of KIND's answers ("product": a
//         quaternion) and unlabelled ("[4, 3, 4, 7]", not "q₁q₂ = …"), for the
//         homework worksheets, which carry no answers; an answer of another shape
//         cannot be read (check reads one that a named mistake has)
//   {"call": "check", "item": ITEM, "answer": TEXT}
//       → what `qtutor check --format json` prints (student null), and "text",
//         what it prints without --format json
//   {"call": "steps", "item": ITEM}
//       → {"steps": […], "text", "solution"}: the steps one at a time, the whole
//         text and the JSON of `qtutor solve KIND OPERANDS` for the item's operands
//   {"call": "practice", "sections": "norm,product", "difficulty": "easy", "seed": 7}
//       → {"exercises": [{"item": ITEM, "prompt", "prompt_latex"}]}: one new exercise
//         per section (sections, chapter numbers or kinds, as `qtutor practice
//         --sections` reads them), its item as the key writes it; a seed above
//         2⁵³ may be given as a decimal string
// Anything refused (a request that is not JSON, an unknown call or kind, an item that is
// not one qtutor wrote, an unknown section) gives {"error": "one line"}; nothing throws.
std::string call(std::string_view request);

} // namespace qtutor::web
