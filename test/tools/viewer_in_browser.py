#!/usr/bin/env python3
"""The replay viewer (tmprl replay --html) in a real browser: Debian's chromium, headless,
driven through chromium-driver by selenium, with networking off.

viewer_in_browser.py RECORDING PAGE SCREENSHOT: loads PAGE, moves the timeline slider to
recorded times, reads the robot's drawn position from the page and checks it against the
RECORDING within 1 cm, checks that every cylinder obstacle of the recording is drawn (the
canvas at its centre is the walls' colour), that the page logged no errors, and saves a
screenshot.
"""
import gzip
import json
import sys

from selenium import webdriver
from selenium.webdriver.chrome.options import Options
from selenium.webdriver.chrome.service import Service
from selenium.webdriver.common.by import By


def main(recording, page, screenshot):
    lines = list(map(json.loads, gzip.open(recording, 'rt')))
    frames = [j for j in lines if "pose" in j]
    cylinders = lines[0].get("cylinders", [])
    assert len(frames) > 10, f"{recording}: only {len(frames)} frames"
    text = open(page).read()
    assert "http://" not in text and "https://" not in text, "the page refers to the network"

    options = Options()
    options.binary_location = "/usr/bin/chromium"
    for arg in ("--headless=new", "--no-sandbox", "--disable-gpu", "--window-size=1250,800"):
        options.add_argument(arg)
    options.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    driver = webdriver.Chrome(service=Service("/usr/bin/chromedriver"), options=options)
    try:
        driver.set_network_conditions(offline=True, latency=0, download_throughput=0, upload_throughput=0)
        driver.get("file://" + page)
        slider = driver.find_element(By.ID, "time")
        robot = driver.find_element(By.ID, "robot")
        assert float(slider.get_attribute("max")) >= frames[-1]["t"], "the timeline is shorter than the drive"
        drawn = []
        # Three recorded times: early, the middle, late. The slider is moved as a person would
        # (its value, then an input event), and the page draws the robot there.
        for f in (frames[len(frames) // 10], frames[len(frames) // 2], frames[-len(frames) // 10]):
            driver.execute_script(
                "const s = arguments[0]; s.value = arguments[1]; s.dispatchEvent(new Event('input'));",
                slider, str(f["t"]))
            t = float(robot.get_attribute("data-t"))
            x, y = float(robot.get_attribute("data-x")), float(robot.get_attribute("data-y"))
            assert abs(t - f["t"]) < 1e-9, f"slider at {f['t']}, the page drew t = {t}"
            # And the robot is on the canvas there: half its radius behind its centre (away from
            # the heading line) the pixel is its orange.
            rgba = driver.execute_script(
                "const c = document.getElementById('view'), d = document.getElementById('robot').dataset;"
                "const yaw = Number(d.yaw), h = Number(d.pr) / 2;"
                "const x = Math.round(Number(d.px) - h * Math.cos(yaw)), y = Math.round(Number(d.py) + h * Math.sin(yaw));"
                "return Array.from(c.getContext('2d').getImageData(x, y, 1, 1).data);")
            assert abs(rgba[0] - 255) < 40 and abs(rgba[1] - 127) < 40 and rgba[2] < 60, f"no robot drawn there: {rgba}"
            err = ((x - f["pose"][0]) ** 2 + (y - f["pose"][1]) ** 2) ** 0.5
            assert err <= 0.01, f"at t = {f['t']} the robot is drawn at ({x}, {y}), recorded at {f['pose'][:2]}"
            drawn.append((x, y, float(robot.get_attribute("data-px")), float(robot.get_attribute("data-py"))))
            print(f"t = {f['t']:.2f} s: drawn at ({x:.4f}, {y:.4f}), recorded {f['pose'][:2]}, {err * 1000:.2f} mm off")
        # The map is drawn as seen from above, north up: x to the right, y up, one scale.
        (x0, y0, u0, v0), (x1, y1, u1, v1) = drawn[0], drawn[-1]
        assert (u1 - u0) * (x1 - x0) > 0 and (v1 - v0) * (y1 - y0) < 0, f"the map is flipped: {drawn}"
        sx, sy = abs(u1 - u0) / abs(x1 - x0), abs(v1 - v0) / abs(y1 - y0)
        assert abs(sx - sy) < 0.02 * sx, f"x and y drawn at different scales: {sx} and {sy} px/m"
        # Every obstacle kind is drawn: at each cylinder's centre, the walls' dark grey.
        for c in cylinders:
            rgba = driver.execute_script(
                "const p = window.tmprlReplay.toCanvas(arguments[0], arguments[1]);"
                "return Array.from(document.getElementById('view').getContext('2d')"
                ".getImageData(Math.round(p[0]), Math.round(p[1]), 1, 1).data);", c[0], c[1])
            assert all(abs(v - 60) < 20 for v in rgba[:3]), f"the cylinder at {c[:2]} is not drawn: {rgba}"
            print(f"cylinder at ({c[0]}, {c[1]}), r = {c[2]}: drawn {rgba[:3]}")
        clock = driver.find_element(By.ID, "clock").text
        assert clock.startswith("t = "), clock
        errors = [e for e in driver.get_log("browser") if e["level"] in ("SEVERE", "ERROR")]
        assert not errors, f"the page logged errors: {errors}"
        driver.save_screenshot(screenshot)
        print(f"ok: the viewer replays {len(frames)} frames offline; screenshot {screenshot}")
    finally:
        driver.quit()


if __name__ == "__main__":
    main(*sys.argv[1:4])
