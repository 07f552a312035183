#!/usr/bin/env python3
"""The HTML worksheet as homework (`qtutor sheet --formats html`) in a real browser.

Debian's chromium driven by Selenium (chromedriver), each page opened from file://
alone in a folder of its own, no HTTP server, no network. A roster of two students
(the second's id `=B,"2"` needs quoting and a formula guard in CSV) and a sheet of
several sections: the page source holds none of the key's answers; in the first
student's page each exercise gets, from the keyboard alone, the key's exact answer,
a decimal answer or a wrong one, and the Read-as preview typesets it (KaTeX); the
second student's page, opened in the same browser, starts empty (no answer of the
first) and gets answers of its own, one unreadable; a reload restores each page's
answers; there is no verdict anywhere. Download my answers (a Blob behind
a[download]) saves each student's CSV into Chrome's download folder; the two,
joined under one header as a teacher would, go through `qtutor grade` with the class
answer key, and every row's verdict, score and mistake must be what `qtutor check`
gives for the same student, item and answer.

    homework_page_test.py QTUTOR_BINARY

Exit status 77 (skipped) when python3-selenium, chromium or chromedriver is
missing, except in CI (CI set), where that fails: scripts/install-deps --tests.
"""
import csv
import glob
import html
import io
import json
import os
import re
import shutil
import subprocess
import sys
import time

from browser_support import (By, Keys, WebDriverWait, decimal_answer, fail, requested_urls, run_in_scratch,
                             start_chromium, wait_ready, wrong_answer)

QTUTOR = sys.argv[1]
STUDENTS = [("s01", "Ana Lima"), ('=B,"2"', "Bo Chen")]
SECTIONS = "parts,norm,dot,product,inverse,rotation,angle,matrix,exponential"


def qtutor(*args):
    """What the native binary prints, whatever its exit status (1: not fully correct, 2: unreadable)."""
    return subprocess.run([QTUTOR, *args], capture_output=True, text=True).stdout


def values(value):
    if isinstance(value, (int, float)):
        return [float(value)]
    if isinstance(value, dict):
        value = list(value.values())
    return [x for v in value for x in values(v)]


def run(work):
    started = time.monotonic()
    roster = os.path.join(work, "roster.csv")
    with open(roster, "w", encoding="utf-8", newline="") as f:
        writer = csv.writer(f, lineterminator="\n")
        writer.writerow(["id", "name"])
        writer.writerows(STUDENTS)
    sheet = os.path.join(work, "sheet")
    made = subprocess.run([QTUTOR, "sheet", "--students", roster, "--sections", SECTIONS, "--count", "1", "--seed", "77",
                           "--difficulty", "medium", "--title", "Homework <b>7</b>", "--formats", "html,json",
                           "--out", sheet, "-q"], capture_output=True, text=True)
    if made.returncode != 0:
        fail("qtutor sheet --formats html: " + made.stderr)
        return
    key_path = os.path.join(sheet, "answer-key.json")
    with open(key_path, encoding="utf-8") as f:
        key = json.load(f)
    items_of = {v["student"]["id"]: v["items"] for v in key["variants"]}
    # Each student's page alone in a folder of its own.
    pages = {}
    for found in glob.glob(os.path.join(sheet, "*", "worksheet.html")):
        with open(found, encoding="utf-8") as f:
            source = f.read()
        student = html.unescape(re.search(r'<body [^>]*data-student-id="([^"]*)"', source).group(1))
        alone = os.path.join(work, "alone-" + str(len(pages)))
        os.mkdir(alone)
        pages[student] = os.path.join(alone, "worksheet.html")
        shutil.copy(found, pages[student])
        check_source(student, source, items_of[student])
    if sorted(pages) != sorted(items_of):
        fail(f"worksheets of {sorted(pages)}, the key has {sorted(items_of)}")
        return

    downloads = os.path.join(work, "downloads")
    os.mkdir(downloads)
    driver = start_chromium(os.path.join(work, "profile"), {"download.default_directory": downloads,
                                                            "download.prompt_for_download": False})
    try:
        driver.execute_cdp_cmd("Page.setDownloadBehavior", {"behavior": "allow", "downloadPath": downloads})
        typed = drive(driver, pages, items_of)
        csv_files = {}
        for student, _ in STUDENTS:
            csv_files[student] = download(driver, pages[student], student, downloads, set(csv_files.values()))
        requests = requested_urls(driver)
        others = [url for url in requests if url not in ["file://" + p for p in pages.values()]
                  and not url.startswith(("data:", "blob:", "chrome://"))]
        if others:
            fail("the pages made requests: " + ", ".join(sorted(set(others))[:5]))
        if not requests:
            fail("no request seen at all: the network log does not work")
    finally:
        driver.quit()
    if None in csv_files.values():
        return
    grade(work, key_path, items_of, typed, csv_files)
    print(f"{sum(len(v) for v in items_of.values())} exercises of {len(STUDENTS)} students "
          f"({len(set(i['section'] for i in items_of['s01']))} sections) in {time.monotonic() - started:.1f} s")


def check_source(student, source, items):
    """The page carries no key: no exact answer, no value of one, no verdict."""
    markup = re.sub(r"(<(script|style)\b[^>]*>).*?</\2>", r"\1</\2>", source, flags=re.DOTALL | re.IGNORECASE)
    if "Homework <b>" in source:
        fail("the title is not escaped")
    for item in items:
        answer = item["answer"]
        for form in ("ascii", "text", "latex"):
            if len(answer[form]) >= 6 and answer[form] in source:
                fail(f"{student}/{item['id']}: the page holds the key's answer {answer[form]!r}")
        for v in values(answer["value"]):
            if abs(v - round(v)) < 1e-9:
                continue  # an integer: digits any page has
            if len(json.dumps(v)) >= 8 and json.dumps(v) in source:  # "0.5" stands in KaTeX's code
                fail(f"{student}/{item['id']}: the page holds the answer's value {json.dumps(v)}")
            for text in (f"{v:.4f}", f"{v:.3f}"):
                if text in markup:
                    fail(f"{student}/{item['id']}: the page's markup holds the answer's decimals {text}")
    for attribute in ("data-verdict", "data-role=\"verdict\"", "data-action=\"check\"", "application/json"):
        if attribute in source:
            fail(f"{student}: the page has {attribute}")


def answers_shown(driver):
    return {a.get_attribute("data-id"): a.find_element(By.CSS_SELECTOR, "input[name=answer]").get_property("value")
            for a in driver.find_elements(By.CSS_SELECTOR, "article[data-id]")}


def type_into(driver, article, text, want):
    """Types into the exercise's box from the keyboard and waits for its preview."""
    field = article.find_element(By.CSS_SELECTOR, "input[name=answer]")
    field.send_keys(text)
    read = article.find_element(By.CSS_SELECTOR, "[data-role=read]")
    try:
        WebDriverWait(driver, 10).until(lambda d: read.text.startswith(want))
    except Exception:
        pass
    return read


def drive(driver, pages, items_of):
    """Types every answer; returns {student: {item: answer}}."""
    typed = {}
    first, second = STUDENTS[0][0], STUDENTS[1][0]
    # The first student: exact, decimal or wrong, in turn.
    started = time.monotonic()
    driver.get("file://" + pages[first])
    wait_ready(driver)
    print(f"worksheet.html ({os.path.getsize(pages[first])} bytes) ready in {time.monotonic() - started:.2f} s")
    articles = driver.find_elements(By.CSS_SELECTOR, "article[data-id]")
    if [a.get_attribute("data-id") for a in articles] != [i["id"] for i in items_of[first]]:
        fail("the page's exercises are not the key's")
        return {}
    typed[first] = {}
    for n, (item, article) in enumerate(zip(items_of[first], articles)):
        field = article.find_element(By.CSS_SELECTOR, "input[name=answer]")
        if not driver.find_elements(By.CSS_SELECTOR, f"label[for='{field.get_attribute('id')}']"):
            fail(f"{item['id']}: the answer box has no label")
        shape, value = item["check"]["shape"], item["answer"]["value"]
        answer = [item["answer"]["ascii"], decimal_answer(value, shape), wrong_answer(value, shape)][n % 3]
        read = type_into(driver, article, answer, "Read as:")
        if not read.text.startswith("Read as:") or not read.find_elements(By.CSS_SELECTOR, ".katex"):
            fail(f"{item['id']}: no Read-as preview typeset by KaTeX for {answer!r}: {read.text!r}")
        typed[first][item["id"]] = answer
    if driver.find_elements(By.CSS_SELECTOR, "[data-verdict], [data-role=verdict]"):
        fail("the homework page shows a verdict")

    # The second student's page in the same browser: nothing of the first's.
    driver.get("file://" + pages[second])
    wait_ready(driver)
    if any(answers_shown(driver).values()):
        fail(f"{second}'s page opens with answers: {answers_shown(driver)}")
    typed[second] = {}
    articles = driver.find_elements(By.CSS_SELECTOR, "article[data-id]")
    for n, (item, article) in enumerate(zip(items_of[second], articles)):
        if n == 2:
            answer, want = "=1+2, [1, 2,", "Cannot be read yet:"  # unreadable, and a formula in a spreadsheet
        elif n == 4:
            continue  # left unanswered
        else:
            answer, want = decimal_answer(item["answer"]["value"], item["check"]["shape"]), "Read as:"
        read = type_into(driver, article, answer, want)
        if not read.text.startswith(want):
            fail(f"{second}/{item['id']}: the preview of {answer!r} is {read.text!r}, not {want}…")
        typed[second][item["id"]] = answer

    # Reloaded, each page has its own answers back.
    for student in (second, first):
        driver.get("file://" + pages[student])
        wait_ready(driver)
        shown = answers_shown(driver)
        expected = {i["id"]: typed[student].get(i["id"], "") for i in items_of[student]}
        if shown != expected:
            fail(f"{student}: after a reload the boxes hold {shown}, typed {expected}")
        previews = [r.text for r in driver.find_elements(By.CSS_SELECTOR, "[data-role=read]") if r.text]
        if len(previews) != len(typed[student]):
            fail(f"{student}: {len(previews)} previews after a reload for {len(typed[student])} answers")
    return typed


def download(driver, page, student, folder, before):
    """Presses Download my answers (keyboard) and returns the CSV file it saved."""
    if driver.current_url != "file://" + page:
        driver.get("file://" + page)
        wait_ready(driver)
    button = driver.find_element(By.CSS_SELECTOR, "button[data-action=download]")
    button.send_keys(Keys.ENTER)
    deadline = time.monotonic() + 20
    while time.monotonic() < deadline:
        done = [f for f in glob.glob(os.path.join(folder, "*.csv")) if f not in before]
        if done and not glob.glob(os.path.join(folder, "*.crdownload")):
            status = driver.find_element(By.CSS_SELECTOR, "[data-role=hand-in-status]").text
            if os.path.basename(done[0]) not in status:
                fail(f"{student}: the page says {status!r}, the file is {os.path.basename(done[0])}")
            return done[0]
        time.sleep(0.1)
    fail(f"{student}: Download my answers saved no CSV in {folder}")
    return None


def grade(work, key_path, items_of, typed, csv_files):
    # Each file as `qtutor grade` reads it: the header, then a row per exercise.
    joined = "student_id,item,answer\n"
    for student, path in csv_files.items():
        with open(path, encoding="utf-8", newline="") as f:
            text = f.read()
        rows = list(csv.reader(io.StringIO(text)))
        if rows[0] != ["student_id", "item", "answer"] or not text.endswith("\n"):
            fail(f"{student}: the CSV starts {rows[0]}")
        expected = [i["id"] for i in items_of[student]]
        if [r[1] for r in rows[1:]] != expected:
            fail(f"{student}: the CSV's items are {[r[1] for r in rows[1:]]}, the key's {expected}")
        for row in rows[1:]:
            # A cell a spreadsheet would run as a formula carries a ' that grade takes away.
            want = typed[student].get(row[1], "")
            guarded = "'" + want if want[:1] in ("=", "+", "-", "@") and not re.fullmatch(r"[+-]?(\d+(\.\d*)?|\.\d+)", want) else want
            if row != [("'" + student if student.startswith("=") else student), row[1], guarded]:
                fail(f"{student}: the CSV row {row}, typed {want!r}")
        joined += text.split("\n", 1)[1]
    answers = os.path.join(work, "answers.csv")
    with open(answers, "w", encoding="utf-8", newline="") as f:
        f.write(joined)
    grades_path = os.path.join(work, "grades.csv")
    graded = subprocess.run([QTUTOR, "grade", "--key", key_path, "--answers", answers, "--out", grades_path],
                            capture_output=True, text=True)
    if graded.returncode != 0:
        fail(f"qtutor grade exits {graded.returncode}: {graded.stderr}")
        return
    with open(grades_path, encoding="utf-8", newline="") as f:
        rows = [r for r in csv.DictReader(f) if r["item"] != "TOTAL"]
    compared = 0
    for row in rows:
        student = row["student_id"][1:] if row["student_id"].startswith("'=") else row["student_id"]
        answer = typed[student].get(row["item"], "")
        if not answer:
            if row["verdict"] != "unanswered":
                fail(f"{student}/{row['item']}: unanswered, graded {row['verdict']}")
            continue
        native = json.loads(qtutor("check", "--key", key_path, "--student", student, "--item", row["item"],
                                   "--answer", answer, "--format", "json"))
        mistake = native["mistake"]["key"] if native["mistake"] else ""
        if (row["verdict"], row["mistake"]) != (native["verdict"].replace("_", " "), mistake) or \
                abs(float(row["score"]) - native["score"]) > 0.005:
            fail(f"{student}/{row['item']}: {answer!r} graded {row['verdict']} {row['score']} {row['mistake']!r}, "
                 f"qtutor check gives {native['verdict']} {native['score']} {mistake!r}")
        compared += 1
    verdicts = {r["verdict"] for r in rows}
    for verdict in ("correct", "invalid", "unanswered"):
        if verdict not in verdicts:
            fail(f"no answer graded {verdict}: the test does not cover it")
    if not verdicts & {"incorrect", "partially correct"}:
        fail("no answer graded wrong: the test does not cover it")
    if compared != sum(len(t) for t in typed.values()):
        fail(f"{compared} rows graded, {sum(len(t) for t in typed.values())} answers typed")
    print(f"{compared} answers graded by qtutor grade as qtutor check judges them ({sorted(verdicts)})")


if __name__ == "__main__":
    run_in_scratch("qtutor-homework-test-", run)
