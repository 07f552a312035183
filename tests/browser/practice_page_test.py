#!/usr/bin/env python3
"""The practice page (`qtutor sheet --formats practice`) in a real browser.

Debian's chromium driven by Selenium (chromedriver), the page opened from file://
as the only file in its folder, no HTTP server. For every exercise of a sheet of
every section: the key's exact answer and a decimal form of it are judged
correct; a wrong answer and an unreadable one get the verdict, score, mistake and
text of `qtutor check` for the same item and answer (the native binary, run here);
Hint pressed until the last step shows the steps of `qtutor solve` in order, and
Show solution its whole text; changing the answer clears data-verdict; the Read-as
preview is typeset by KaTeX; a reload restores answers, verdicts and hints from
localStorage. The page must make no request but for itself and data: URIs.

    practice_page_test.py QTUTOR_BINARY

Exit status 77 (skipped) when python3-selenium, chromium or chromedriver is
missing, except in CI (CI set), where that fails: scripts/install-deps --tests.
"""
import json
import os
import re
import shutil
import subprocess
import sys
import time

from browser_support import (By, Keys, WebDriverWait, decimal_answer, fail, requested_urls, run_in_scratch,
                             start_chromium, type_answer, wait_ready, wrong_answer)

QTUTOR = sys.argv[1]


native_seconds = [0.0]


def qtutor(*args):
    """What the native binary prints, whatever its exit status (1: not fully correct, 2: unreadable)."""
    started = time.monotonic()
    out = subprocess.run([QTUTOR, *args], capture_output=True, text=True).stdout
    native_seconds[0] += time.monotonic() - started
    return out


def count_steps(steps):
    return sum(1 + count_steps(s.get("steps", [])) for s in steps)


def run(work):
    sheet = os.path.join(work, "sheet")
    made = subprocess.run([QTUTOR, "sheet", "--sections", "all", "--count", "1", "--seed", "2024", "--difficulty",
                           "medium", "--title", "Practice <b>&</b>", "--formats", "practice,json", "--out", sheet, "-q"],
                          capture_output=True, text=True)
    if made.returncode != 0:
        fail("qtutor sheet --formats practice: " + made.stderr)
        return
    key_path = os.path.join(sheet, "answer-key.json")
    with open(key_path, encoding="utf-8") as f:
        items = json.load(f)["variants"][0]["items"]
    sections = {item["section"] for item in items}
    # The page alone in a folder of its own: it needs no other file.
    alone = os.path.join(work, "alone")
    os.mkdir(alone)
    page = os.path.join(alone, "practice.html")
    shutil.copy(os.path.join(sheet, "practice.html"), page)
    with open(page, encoding="utf-8") as f:
        html = f.read()
    # The markup, the scripts' bodies left out (KaTeX's script names <img> for \includegraphics).
    markup = re.sub(r"(<script\b[^>]*>).*?</script>", r"\1</script>", html, flags=re.DOTALL | re.IGNORECASE)
    if markup.count("<script") != 3 + len(items):
        fail(f"practice.html has {markup.count('<script')} scripts, not KaTeX, the module, its own and one per item")
    for pattern, what in [(r"<script[^>]*\ssrc\s*=", "a script loaded from a file"), (r"<link\b", "a <link>"),
                          (r"<img\b", "an image"), (r"<iframe\b", "a frame"), (r"@import", "an @import"),
                          (r"url\((?!data:)", "a url() that is not data:")]:
        if re.search(pattern, markup, re.IGNORECASE):
            fail(f"practice.html has {what}")
    if "Practice <b>" in html:
        fail("the title is not escaped")

    driver = start_chromium(os.path.join(work, "profile"))
    try:
        started = time.monotonic()
        drive(driver, page, items, key_path)
        print(f"the page driven in {time.monotonic() - started:.1f} s, of which {native_seconds[0]:.1f} s in qtutor check and solve")
        requests = requested_urls(driver)
        # chrome:// is the browser's own (its favicons, new-tab page), no network.
        others = [url for url in requests
                  if url != "file://" + page and not url.startswith("data:") and not url.startswith("chrome://")]
        if others:
            fail("the page made requests: " + ", ".join(sorted(set(others))[:5]))
        if not requests:
            fail("no request seen at all: the network log does not work")
        shot = os.environ.get("QTUTOR_PRACTICE_SCREENSHOT")
        if shot:
            driver.save_screenshot(shot)
    finally:
        driver.quit()
    print(f"{len(items)} exercises of {len(sections)} sections checked in Chromium against qtutor check and solve")


def verdict_of(article):
    return article.find_element(By.CSS_SELECTOR, "[data-role=verdict]").get_attribute("data-verdict")


def check_with_enter(article, field):
    field.send_keys(Keys.ENTER)
    return verdict_of(article)


def drive(driver, page, items, key_path):
    started = time.monotonic()
    driver.get("file://" + page)
    wait_ready(driver)
    print(f"practice.html ({os.path.getsize(page)} bytes) ready in {time.monotonic() - started:.2f} s")
    articles = driver.find_elements(By.CSS_SELECTOR, "article[data-id]")
    if [a.get_attribute("data-id") for a in articles] != [item["id"] for item in items]:
        fail("the page's exercises are not the key's")
        return
    region = driver.find_elements(By.CSS_SELECTOR, "[data-role=verdict][aria-live=polite]")
    if len(region) != len(items):
        fail("not every verdict is an aria-live=polite region")
    last = {}
    for item, article in zip(items, articles):
        name = item["id"]
        field = article.find_element(By.CSS_SELECTOR, "input[name=answer]")
        label = driver.find_elements(By.CSS_SELECTOR, f"label[for='{field.get_attribute('id')}']")
        if not label:
            fail(f"{name}: the answer box has no label")
        shape = item["check"]["shape"]
        value = item["answer"]["value"]

        type_answer(field, item["answer"]["ascii"])
        read = article.find_element(By.CSS_SELECTOR, "[data-role=read]")
        try:  # the preview follows once the keys pause
            WebDriverWait(driver, 10).until(lambda d: read.find_elements(By.CSS_SELECTOR, ".katex"))
        except Exception:
            pass
        if not read.text.startswith("Read as:") or not read.find_elements(By.CSS_SELECTOR, ".katex"):
            fail(f"{name}: no Read-as preview typeset by KaTeX for {item['answer']['ascii']!r}: {read.text!r}")
        if check_with_enter(article, field) != "correct":
            fail(f"{name}: the key's answer {item['answer']['ascii']!r} is {verdict_of(article)}")
        field.send_keys(" ")
        if verdict_of(article):
            fail(f"{name}: data-verdict stays {verdict_of(article)!r} after the answer changed")

        answer = decimal_answer(value, shape)
        type_answer(field, answer)
        article.find_element(By.CSS_SELECTOR, "button[data-action=check]").click()
        if verdict_of(article) != "correct":
            fail(f"{name}: the decimal answer {answer!r} is {verdict_of(article)}")

        for answer in ["[1, 2,", wrong_answer(value, shape)]:
            type_answer(field, answer)
            got = check_with_enter(article, field)
            native = json.loads(qtutor("check", "--key", key_path, "--item", name, "--answer", answer, "--format", "json"))
            if got != native["verdict"]:
                fail(f"{name}: {answer!r} is {got} in the page, {native['verdict']} by qtutor check")
            shown = article.find_element(By.CSS_SELECTOR, "[data-role=verdict] pre").get_property("textContent")
            if native["verdict"] != "invalid":
                printed = qtutor("check", "--key", key_path, "--item", name, "--answer", answer)
                if shown != printed:
                    fail(f"{name}: {answer!r}: the page shows\n{shown}\nqtutor check prints\n{printed}")
            score = re.search(r"^Score: .*\(([\d.]+)\)$", shown, re.MULTILINE)
            if native["verdict"] != "invalid" and (not score or abs(float(score.group(1)) - native["score"]) > 0.005):
                fail(f"{name}: {answer!r}: the page's score is not qtutor check's {native['score']}")
            if native["verdict"] == "invalid" and native["message"] not in shown:
                fail(f"{name}: {answer!r}: the page does not say qtutor check's {native['message']!r}")
            if native["mistake"] and native["mistake"]["name"] not in shown:
                fail(f"{name}: {answer!r}: the page does not name the mistake {native['mistake']['name']}")
        last[name] = (answer, got)

        solved = qtutor("solve", item["kind"], *item["parameters"]["operands"])
        solved_json = json.loads(qtutor("solve", "--format", "json", item["kind"], *item["parameters"]["operands"]))
        hint = article.find_element(By.CSS_SELECTOR, "button[data-action=hint]")
        presses = 0
        while hint.get_attribute("aria-disabled") != "true" and presses < 100:
            hint.send_keys(Keys.ENTER)  # the keyboard alone
            presses += 1
        shown = [li.get_property("textContent") for li in article.find_elements(By.CSS_SELECTOR, "[data-role=hints] li")]
        if len(shown) != count_steps(solved_json["steps"]):
            fail(f"{name}: Hint showed {len(shown)} steps, qtutor solve has {count_steps(solved_json['steps'])}")
        at = 0
        for step in shown:
            found = solved.find(step, at)
            if found < 0:
                fail(f"{name}: hint {step!r} is not (in order) in qtutor solve's\n{solved}")
                break
            at = found + len(step)
        article.find_element(By.CSS_SELECTOR, "button[data-action=solution]").click()
        whole = article.find_element(By.CSS_SELECTOR, "[data-role=solution]").get_property("textContent")
        if whole != solved:
            fail(f"{name}: Show solution shows\n{whole}\nqtutor solve prints\n{solved}")
        last[name] = last[name] + (len(shown),)

    driver.refresh()
    wait_ready(driver)
    for article in driver.find_elements(By.CSS_SELECTOR, "article[data-id]"):
        name = article.get_attribute("data-id")
        answer, verdict, hints = last[name]
        field = article.find_element(By.CSS_SELECTOR, "input[name=answer]")
        restored = (field.get_property("value"), verdict_of(article),
                    len(article.find_elements(By.CSS_SELECTOR, "[data-role=hints] li")))
        if restored != (answer, verdict, hints):
            fail(f"{name}: after a reload {restored}, before {(answer, verdict, hints)}")


if __name__ == "__main__":
    run_in_scratch("qtutor-practice-test-", run)
