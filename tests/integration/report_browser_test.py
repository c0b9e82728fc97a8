#!/usr/bin/python3
"""The run report and the sweep report in a real headless browser (Debian's chromium and
chromium-driver, through python3-selenium):

- the default run's report.html is one file under 5 MB that asks for nothing from a network;
- it opens with no console error, and the slider moved to a recorded time draws each robot
  where trajectory.csv puts it on the map (the map's walls and floor where metrics.json
  places the map image; the robots' colours at their centres on the screenshot), and the
  picked robot's returns as diagnostics.jsonl records them;
- play advances time at 1x and 10x, and pause holds it;
- with scripts off the facts and every figure are still shown, and a run recorded without
  diagnostics replays what it has and says what it lacks;
- a sweep with --keep-failures writes summary.html with a row per failed seed, its replay
  command, and a link to a kept report that opens.

Usage: report_browser_test.py HARNESS SOURCE_DIR WORK_DIR. Fails, never skips, when the
browser cannot start."""
import csv
import io
import json
import math
import os
import re
import shutil
import subprocess
import sys
import time

import matplotlib.image as mpimg
from selenium import webdriver
from selenium.webdriver.chrome.service import Service
from selenium.webdriver.support.ui import WebDriverWait

MAX_PAGE_BYTES = 5 * 1024 * 1024
# matplotlib's default colours, as replay.js gives them to robots 0, 1, 2, ...
ROBOT_COLOURS = [(0x1f, 0x77, 0xb4), (0xff, 0x7f, 0x0e), (0x2c, 0xa0, 0x2c), (0xd6, 0x27, 0x28)]

failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
        print("FAIL: " + message)
    return condition


def browser(scripts=True):
    options = webdriver.ChromeOptions()
    for argument in ("--headless=new", "--no-sandbox", "--disable-gpu", "--window-size=1280,1000",
                     "--force-device-scale-factor=1", "--disable-dev-shm-usage", "--no-first-run"):
        options.add_argument(argument)
    options.binary_location = "/usr/bin/chromium"
    options.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    if not scripts:
        options.add_experimental_option("prefs", {"profile.managed_default_content_settings.javascript": 2})
    try:
        driver = webdriver.Chrome(service=Service("/usr/bin/chromedriver"), options=options)
    except Exception as error:  # the test fails, it does not skip, without a browser
        sys.exit("report_browser_test: chromium did not start: %s" % error)
    driver.set_page_load_timeout(60)
    driver.set_script_timeout(30)
    return driver


def console_errors(driver):
    return [e["message"] for e in driver.get_log("browser") if e["level"] == "SEVERE"]


def wait_ready(driver):
    WebDriverWait(driver, 60).until(
        lambda d: d.execute_script("return document.getElementById('replay').dataset.ready === '1'"))


def set_time(driver, t_s):
    driver.execute_script("const s = document.getElementById('replay-time'); s.value = arguments[0];"
                          "s.dispatchEvent(new Event('input'));", str(t_s))


def replay_time(driver):
    return float(driver.execute_script("return document.getElementById('replay').dataset.timeS"))


def screen_point(driver, x_m, y_m):
    """Where the world point (x, y) [m] is on the screen [CSS px], through the world group's transform."""
    return driver.execute_script(
        "const m = document.getElementById('replay-world').getScreenCTM();"
        "return [m.a * arguments[0] + m.c * arguments[1] + m.e, m.b * arguments[0] + m.d * arguments[1] + m.f];",
        x_m, y_m)


def screenshot(driver):
    picture = mpimg.imread(io.BytesIO(driver.get_screenshot_as_png()), format="png")
    return (picture[..., :3] * 255.0).round().astype(int)


def pixel(picture, point):
    col, row = int(round(point[0])), int(round(point[1]))
    if 0 <= row < picture.shape[0] and 0 <= col < picture.shape[1]:
        return tuple(picture[row, col])
    return None


def load_trajectory(run_dir):
    rows = {}
    with open(os.path.join(run_dir, "trajectory.csv")) as f:
        for r in csv.DictReader(f):
            rows.setdefault(r["robot"], []).append(r)
    return rows


def check_run_report(harness, source_dir, work):
    run_dir = os.path.join(work, "run")
    scenario = os.path.join(source_dir, "maps/demo/narrowing_corridor.scenario.yaml")
    subprocess.run([harness, "run", scenario, "--out", run_dir, "--force"], check=True, cwd=source_dir,
                   stdout=subprocess.DEVNULL, timeout=600)
    page = os.path.join(run_dir, "report.html")
    size = os.path.getsize(page)
    check(size < MAX_PAGE_BYTES, "report.html is %d bytes, over 5 MB" % size)
    text = open(page).read()
    check(not re.search(r"""(src|href)\s*=\s*['"]?(https?:)?//""", text), "report.html refers to a network address")

    metrics = json.load(open(os.path.join(source_dir, run_dir, "metrics.json")))
    rows = load_trajectory(run_dir)
    names = list(rows)
    diagnostics = [json.loads(line) for line in open(os.path.join(run_dir, "diagnostics.jsonl"))]

    driver = browser()
    try:
        driver.get("file://" + os.path.abspath(page))
        wait_ready(driver)
        resources = driver.execute_script("return performance.getEntriesByType('resource').map(e => e.name)")
        check(all(r.startswith(("data:", "file:", "blob:")) for r in resources), "the page loaded %s" % resources)
        driver.execute_script("document.getElementById('replay').scrollIntoView()")
        # The replay's map must lie where metrics.json places the map image.
        check_map_placement(driver, metrics, rows)
        count = len(rows[names[0]])
        for fraction in (0.25, 0.5, 0.9):
            i = int(count * fraction)
            t_s = float(rows[names[0]][i]["time_s"])
            set_time(driver, t_s)
            check(abs(replay_time(driver) - t_s) < 1e-6, "slider at %.3f s shows %.3f s" % (t_s, replay_time(driver)))
            picture = screenshot(driver)
            for k, name in enumerate(names):
                sample = rows[name][i]
                x, y, heading = float(sample["x_m"]), float(sample["y_m"]), float(sample["theta_rad"])
                expected = screen_point(driver, x, y)
                drawn = driver.execute_script(
                    "const m = document.getElementById('replay-robot-' + arguments[0]).getScreenCTM();"
                    "return [m.e, m.f, Math.atan2(-m.b, m.a)];", k)
                check(math.hypot(drawn[0] - expected[0], drawn[1] - expected[1]) < 0.5,
                      "%s at t = %.1f s drawn at %s, trajectory.csv puts it at %s" % (name, t_s, drawn[:2], expected))
                turn = math.atan2(math.sin(drawn[2] - heading), math.cos(drawn[2] - heading))
                check(abs(turn) < 2e-3, "%s at t = %.1f s drawn heading %.4f rad, recorded %.4f" % (name, t_s, drawn[2], heading))
                colour = pixel(picture, expected)
                want = ROBOT_COLOURS[k]
                check(colour is not None and max(abs(a - b) for a, b in zip(colour, want)) <= 12,
                      "%s at t = %.1f s: the screen shows %s at its centre, not its colour %s" % (name, t_s, colour, want))
            check_picked_robot(driver, diagnostics, names, t_s)
        check(not console_errors(driver), "console errors: %s" % console_errors(driver))
        check_play(driver)
        check(not console_errors(driver), "console errors while playing: %s" % console_errors(driver))
    finally:
        driver.quit()

    driver = browser(scripts=False)
    try:
        driver.get("file://" + os.path.abspath(page))
        figures = driver.execute_script(
            "return Array.from(document.images).map(i => i.complete && i.naturalWidth > 0)")
        check(len(figures) == 4 and all(figures), "with scripts off the figures show: %s" % figures)
        check(not driver.find_element("id", "replay").is_displayed(), "with scripts off the empty replay is shown")
        check("collision-free" in driver.find_element("tag name", "table").text, "with scripts off the verdict is missing")
    finally:
        driver.quit()


def check_report_without_diagnostics(harness, source_dir, work):
    """A run made with --no-diagnostics replays poses, links and plan, and says what is missing."""
    run_dir = os.path.join(work, "plain")
    scenario = os.path.join(source_dir, "maps/demo/narrowing_corridor.scenario.yaml")
    subprocess.run([harness, "run", scenario, "--out", run_dir, "--force", "--no-diagnostics", "--duration", "20"],
                   cwd=source_dir, stdout=subprocess.DEVNULL, timeout=600)
    check(not os.path.exists(os.path.join(run_dir, "diagnostics.jsonl")), "--no-diagnostics wrote diagnostics.jsonl")
    driver = browser()
    try:
        driver.get("file://" + os.path.join(run_dir, "report.html"))
        wait_ready(driver)
        set_time(driver, 10.0)
        check("recorded no diagnostics" in driver.find_element("id", "replay-readout").text,
              "a report without diagnostics does not say so")
        check(not console_errors(driver), "console errors without diagnostics: %s" % console_errors(driver))
    finally:
        driver.quit()


def check_map_placement(driver, metrics, rows):
    """Walls deep inside the map's occupied cells show dark, and open floor away from the
    team's tracks shows light, at the screen points of their world positions."""
    m = metrics["map"]
    image = mpimg.imread(m["image"])
    gray = image if image.ndim == 2 else image[..., 0]
    gray = gray / (255.0 if gray.max() > 1 else 1.0)
    resolution, (x0, y0) = m["resolution_m"], m["origin_m"]
    height, width = gray.shape
    tracks = [(float(s["x_m"]), float(s["y_m"])) for samples in rows.values() for s in samples[::10]]
    set_time(driver, 0.0)
    picture = screenshot(driver)
    walls = floor = 0
    for row in range(3, height - 3, 7):
        for col in range(3, width - 3, 7):
            patch = gray[row - 3:row + 4, col - 3:col + 4]
            x, y = x0 + (col + 0.5) * resolution, y0 + (height - row - 0.5) * resolution
            shown = pixel(picture, screen_point(driver, x, y))
            if shown is None:
                continue
            if patch.max() < 0.2:
                walls += 1
                check(sum(shown) / 3 < 110, "wall at (%.2f, %.2f) shows %s" % (x, y, shown))
            elif patch.min() > 0.8 and min(math.hypot(x - a, y - b) for a, b in tracks) > 1.0:
                floor += 1
                check(sum(shown) / 3 > 200, "floor at (%.2f, %.2f) shows %s" % (x, y, shown))
    check(walls > 20 and floor > 20, "only %d wall and %d floor points were on the screen" % (walls, floor))


def check_picked_robot(driver, diagnostics, names, t_s):
    """Every robot picked in turn shows as many returns and segments as its controller kept at t."""
    for k, name in enumerate(names):
        driver.execute_script("const p = document.getElementById('replay-robot'); p.value = arguments[0];"
                              "p.dispatchEvent(new Event('change'));", str(k))
        record = [r for r in diagnostics if r["record"] == "cycle" and r["robot"] == name and r["t"] <= t_s + 1e-9][-1]
        d = driver.execute_script("return document.querySelector('#replay-scan .returns').getAttribute('d')")
        segments = driver.execute_script("return document.querySelector('#replay-scan .segments').getAttribute('d')")
        check(d.count("M") == len(record["returns_robot_m"]) // 2,
              "%s at t = %.1f s shows %d returns, its controller kept %d" % (name, t_s, d.count("M"), len(record["returns_robot_m"]) // 2))
        check(segments.count("M") == len(record["segments_robot_m"]),
              "%s at t = %.1f s shows %d segments, its controller fitted %d" % (name, t_s, segments.count("M"), len(record["segments_robot_m"])))
        check("braking limit: free ahead" in driver.find_element("id", "replay-readout").text,
              "%s at t = %.1f s: the readout does not show the braking limit's bounds" % (name, t_s))
        visible = driver.execute_script(
            "return document.querySelectorAll('#replay-forces line[visibility=visible]').length")
        check(visible >= 1, "%s at t = %.1f s shows no force arrow" % (name, t_s))


def check_play(driver):
    """Time advances with the wall clock at 1x, ten times as fast at 10x, and stands when paused."""
    def play_for(speed, seconds):
        driver.execute_script("const s = document.getElementById('replay-speed'); s.value = arguments[0];"
                              "s.dispatchEvent(new Event('change'));", str(speed))
        set_time(driver, 0.0)
        started = time.monotonic()
        driver.find_element("id", "replay-play").click()
        time.sleep(seconds)
        driver.find_element("id", "replay-play").click()
        elapsed = time.monotonic() - started
        advanced = replay_time(driver)
        check(driver.execute_script("return document.getElementById('replay').dataset.playing") == "0",
              "pause did not stop the replay")
        return advanced, elapsed

    advanced, elapsed = play_for(1, 2.0)
    check(0.4 * elapsed <= advanced <= elapsed + 0.2,
          "at 1x the replay advanced %.2f s in %.2f s of wall time" % (advanced, elapsed))
    held = replay_time(driver)
    time.sleep(0.5)
    check(replay_time(driver) == held, "paused, the replay still moved")
    advanced, elapsed = play_for(10, 1.5)
    check(4.0 * elapsed <= advanced <= 10.0 * elapsed + 1.0,
          "at 10x the replay advanced %.2f s in %.2f s of wall time" % (advanced, elapsed))


def check_sweep_report(harness, source_dir, work):
    """A sweep too short to reach the goal: every seed fails, is kept, and is linked."""
    folder = os.path.join(work, "short")
    shutil.rmtree(folder, ignore_errors=True)
    shutil.copytree(os.path.join(source_dir, "maps/demo"), folder)
    base = os.path.join(folder, "narrowing_corridor.scenario.yaml")
    text = open(base).read().replace("../../plugin/config/triangle.yaml",
                                     os.path.join(source_dir, "plugin/config/triangle.yaml"))
    open(base, "w").write(text)
    with open(os.path.join(folder, "short.scenario.yaml"), "w") as f:
        f.write("base: narrowing_corridor.scenario.yaml\nname: narrowing-corridor-short\nduration_s: 6.0\n")
    out = os.path.join(work, "sweep")
    subprocess.run([harness, "sweep", os.path.join(folder, "short.scenario.yaml"), "--seeds", "3", "--jobs", "2",
                    "--keep-failures", "--out", out, "--force"], check=True, stdout=subprocess.DEVNULL, timeout=600)
    summary = json.load(open(os.path.join(out, "summary.json")))
    check(len(summary["failed_runs"]) == 3, "the short sweep failed %d seeds, not 3" % len(summary["failed_runs"]))
    driver = browser()
    try:
        driver.get("file://" + os.path.abspath(os.path.join(out, "summary.html")))
        rows = driver.find_elements("css selector", "#failed-runs tr[data-seed]")
        check(len(rows) == len(summary["failed_runs"]), "summary.html lists %d failed seeds" % len(rows))
        for row, failed in zip(rows, summary["failed_runs"]):
            cells = row.find_elements("tag name", "td")
            check(cells[0].text == str(failed["seed"]), "row of seed %s shows %s" % (failed["seed"], cells[0].text))
            check("--seed %d" % failed["seed"] in cells[3].text, "row of seed %d: replay command %s" % (failed["seed"], cells[3].text))
            links = cells[4].find_elements("tag name", "a")
            check(len(links) == 1, "row of seed %d has no link to its kept run" % failed["seed"])
        images = driver.execute_script("return Array.from(document.images).map(i => i.complete && i.naturalWidth > 0)")
        check(len(images) == 3 and all(images), "summary.html's plots: %s" % images)
        check(not console_errors(driver), "summary.html console errors: %s" % console_errors(driver))
        rows[0].find_elements("tag name", "a")[0].click()
        wait_ready(driver)
        check(driver.execute_script("return document.title").startswith("Run report"), "the link opened no run report")
        check(not console_errors(driver), "kept report console errors: %s" % console_errors(driver))
    finally:
        driver.quit()


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    harness, source_dir, work = sys.argv[1], os.path.abspath(sys.argv[2]), os.path.abspath(sys.argv[3])
    os.makedirs(work, exist_ok=True)
    check_run_report(harness, source_dir, work)
    check_report_without_diagnostics(harness, source_dir, work)
    check_sweep_report(harness, source_dir, work)
    if failures:
        sys.exit("report_browser_test: %d checks failed" % len(failures))
    print("report_browser_test: every check holds")


if __name__ == "__main__":
    main()
