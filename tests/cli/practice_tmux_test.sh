#!/usr/bin/env bash
# `qtutor practice` in a real terminal: tmux runs it in an 80x24 pane, send-keys
# types (with a correction made by line editing: Left, then the missing digit),
# recalls a command from the history (Up) and presses Ctrl-C; capture-pane reads
# the screen. The answer typed is not written here: it is read from the same
# session run once through a pipe with `steps`.
#   practice_tmux_test.sh QTUTOR_BINARY
# Exit status 77 (skipped) when tmux is missing, except in CI (CI set), where
# that fails: .ci/run installs tmux (scripts/install-deps --tests).
set -euo pipefail
qtutor=$1

if ! command -v tmux >/dev/null 2>&1; then
  if [[ -n ${CI:-} ]]; then echo "FAIL: tmux is missing in CI" >&2; exit 1; fi
  echo "SKIP: tmux is not installed"
  exit 77
fi

work=$(mktemp -d)
socket="qtutor-practice-$$" # a tmux server of our own, never the user's
cleanup() {
  tmux -L "$socket" kill-server >/dev/null 2>&1 || true
  rm -rf "$work"
}
trap cleanup EXIT

fail() {
  echo "FAIL: $1" >&2
  echo "--- screen ---" >&2
  tmux -L "$socket" capture-pane -p -t practice -S - >&2 || true
  exit 1
}

options=(--sections norm:norm,product --count 2 --seed 3)
# The first exercise's answer, as `steps` shows it: "Answer: N(q) = 38".
answer=$(printf 'steps\nquit\n' | "$qtutor" practice "${options[@]}" | sed -n 's/^Answer: N(q) = \([0-9]*\)$/\1/p' | head -1)
[[ $answer =~ ^[0-9]{2,}$ ]] || { echo "FAIL: no answer of two digits or more found ('$answer')" >&2; exit 1; }

screen() { tmux -L "$socket" capture-pane -p -t practice -S -; }
# Waits (at most 10 s) until the screen shows the text.
wait_for() {
  for _ in $(seq 100); do
    screen | grep -qF -- "$1" && return 0
    sleep 0.1
  done
  fail "the screen never showed '$1'"
}

tmux -L "$socket" -f /dev/null new-session -d -s practice -x 80 -y 24 \
  "HOME='$work' '$qtutor' practice ${options[*]} --log '$work/session.json'; echo \"[exit \$?]\"; sleep 60"
wait_for "answer>"
wait_for "Exercise 1 of 2"

# Type the answer without its first digit, go back with Left and put it in front.
tmux -L "$socket" send-keys -t practice -l "${answer:1}"
for ((i = 1; i < ${#answer}; i++)); do tmux -L "$socket" send-keys -t practice Left; done
tmux -L "$socket" send-keys -t practice -l "${answer:0:1}"
tmux -L "$socket" send-keys -t practice Enter
wait_for "Verdict: correct"
screen | grep -qxF "answer> $answer" || fail "the edited line is not 'answer> $answer'"
wait_for "Exercise 2 of 2"

# hint, then the same command again from the history with Up.
tmux -L "$socket" send-keys -t practice -l "hint"
tmux -L "$socket" send-keys -t practice Enter
wait_for "Hint 1 of "
tmux -L "$socket" send-keys -t practice Up Enter
wait_for "Hint 2 of "

# Ctrl-C ends the session with its summary and the log.
tmux -L "$socket" send-keys -t practice C-c
wait_for "[exit 0]"
screen | grep -qxF "Summary" || fail "no summary after Ctrl-C"
screen | grep -qxF "Score: 1 of 2 exercises right, 1 at the first try without help." || fail "wrong score line"
screen | grep -qxF "Hints used: 2; whole solutions shown: 0." || fail "wrong hints line"
screen | grep -qF "qtutor: wrote $work/session.json" || fail "the log was not written"
grep -qF '"ended_by": "interrupted"' "$work/session.json" || fail "the log does not say the session was interrupted"
echo "PASS: practice under tmux"
