#pragma once

#include <string>

#include "qtutor/core/check/answer_checker.hpp"
#include "qtutor/core/model/answer_shape.hpp"

namespace qtutor {

// How an answer of `shape` is judged under `policy`, in one sentence without a final
// period, from the policy's own numbers: "decimals each within half a unit of the 3rd
// significant figure of the largest component". The answer key states it per item.
std::string tolerance_rule(AnswerShape shape, const CheckPolicy& policy);

// How to answer, for the top of a worksheet and of `qtutor practice`: exact or
// decimal, how many figures, angles in degrees, from the policy's own numbers.
std::string answering_policy(const CheckPolicy& policy);

} // namespace qtutor
