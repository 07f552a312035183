"""What the browser tests share: failing and skipping, Debian's chromium and its
chromedriver through Selenium (headless, a fresh profile, no network of its own),
the requests a page made, and answers written from the key's values.

Importing it skips the test (exit status 77) when python3-selenium, chromium or
chromedriver is missing, except in CI (CI set), where that fails:
scripts/install-deps --tests. It fails when chromium and chromedriver differ in version.
"""
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile

failures = []


def fail(message):
    failures.append(message)
    print("FAIL: " + message, file=sys.stderr)


def skip(message):
    if os.environ.get("CI"):
        print(f"FAIL: {message} in CI (scripts/install-deps --tests)", file=sys.stderr)
        sys.exit(1)
    print("SKIP: " + message)
    sys.exit(77)


try:
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service
    from selenium.webdriver.common.by import By  # noqa: F401 (for the tests)
    from selenium.webdriver.common.keys import Keys  # noqa: F401
    from selenium.webdriver.support.ui import WebDriverWait
except ImportError:
    skip("python3-selenium is not installed")

CHROMIUM = shutil.which("chromium")
DRIVER = shutil.which("chromedriver")
if not CHROMIUM or not DRIVER:
    skip("chromium or chromedriver (chromium-driver) is not installed")


def version(program):
    out = subprocess.run([program, "--version"], capture_output=True, text=True).stdout
    found = re.search(r"\b(\d+\.\d+\.\d+\.\d+)\b", out)
    return found.group(1) if found else None


if version(CHROMIUM) != version(DRIVER):
    print(f"FAIL: chromium {version(CHROMIUM)} and chromedriver {version(DRIVER)} differ "
          "(install both from Debian: chromium, chromium-driver)", file=sys.stderr)
    sys.exit(1)


def start_chromium(profile, prefs=None):
    """Headless chromium with a profile of its own and the performance (network) log."""
    options = webdriver.ChromeOptions()
    options.binary_location = CHROMIUM
    for argument in ["--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
                     "--disable-background-networking", "--disable-component-update", "--disable-sync",
                     "--no-first-run", "--window-size=1100,1400", "--user-data-dir=" + profile]:
        options.add_argument(argument)
    if prefs:
        options.add_experimental_option("prefs", prefs)
    options.set_capability("goog:loggingPrefs", {"performance": "ALL"})
    driver = webdriver.Chrome(service=Service(DRIVER), options=options)
    driver.get_log("performance")  # the browser's own start (its new-tab page), before the pages
    return driver


def requested_urls(driver):
    """The URLs the pages asked for since the last call."""
    urls = []
    for entry in driver.get_log("performance"):
        message = json.loads(entry["message"])["message"]
        if message["method"] == "Network.requestWillBeSent":
            urls.append(message["params"]["request"]["url"])
    return urls


def wait_ready(driver):
    WebDriverWait(driver, 30).until(lambda d: d.find_element(By.TAG_NAME, "body").get_attribute("data-ready") == "true")


def decimal(value):
    text = f"{value:.6f}".rstrip("0")
    return text + "0" if text.endswith(".") else text


def decimal_answer(value, shape):
    """The answer written in decimals, from the key's numeric value."""
    if shape in ("scalar", "angle"):
        return decimal(value)
    if shape == "quaternion":
        return "[" + ", ".join(decimal(v) for v in value) + "]"
    if shape == "vector":
        return "(" + ", ".join(decimal(v) for v in value) + ")"
    if shape == "parts":
        return f"a = {decimal(value['real'])}, v = (" + ", ".join(decimal(v) for v in value["vector"]) + ")"
    if shape == "matrix":
        return "[" + ", ".join("[" + ", ".join(decimal(v) for v in row) + "]" for row in value) + "]"
    raise ValueError("unknown shape " + shape)


def wrong_answer(value, shape):
    """The decimal answer with its first component one more: wrong, or partly right."""
    if shape in ("scalar", "angle"):
        return decimal_answer(value + 1, shape)
    if shape == "parts":
        return decimal_answer({"real": value["real"] + 1, "vector": value["vector"]}, shape)
    if shape == "matrix":
        return decimal_answer([[value[0][0] + 1] + value[0][1:]] + value[1:], shape)
    return decimal_answer([value[0] + 1] + list(value[1:]), shape)


def type_answer(field, text):
    field.send_keys(Keys.CONTROL, "a")
    field.send_keys(Keys.DELETE)
    field.send_keys(text)


def run_in_scratch(prefix, run):
    """run(folder) in a fresh folder, removed afterwards; exit status 1 after any failure."""
    work = tempfile.mkdtemp(prefix=prefix)
    try:
        run(work)
    finally:
        shutil.rmtree(work, ignore_errors=True)
    if failures:
        print(f"{len(failures)} failure(s)", file=sys.stderr)
        sys.exit(1)
