#!/usr/bin/python3
"""Opens the live view of `icub-twin rehearse --serve` in headless Chromium (Selenium and
chromium-driver from Debian): both eye images must update, a command typed into the page's box
must come back with its answer in the page's log, only the page's own origin may connect, the
rehearsal must go on after the browser has gone, and the watched session must replay to the same
outcomes. Saves a screenshot of the page.

usage: live_view_browser_test.py ICUB_TWIN WORK_DIR [SCREENSHOT.png]
"""
import os
import re
import socket
import shutil
import subprocess
import sys
import time

from selenium import webdriver
from selenium.webdriver.chrome.service import Service
from selenium.webdriver.common.by import By
from selenium.webdriver.common.keys import Keys

exe, work = sys.argv[1], sys.argv[2]
screenshot = sys.argv[3] if len(sys.argv) > 3 else os.path.join(work, "live-view.png")
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)

# stdin stays open (a pipe nobody writes to) so the rehearsal waits for commands.
twin = subprocess.Popen([exe, "rehearse", "--serve", "127.0.0.1:0", "--seed", "3"],
                        stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                        text=True, cwd=work)
output = []


def read_line_matching(pattern, timeout=300):
    deadline = time.time() + timeout
    while time.time() < deadline:
        line = twin.stdout.readline()
        if not line:
            break
        output.append(line)
        match = re.search(pattern, line)
        if match:
            return match
    fail("rehearse never printed %r" % pattern)


def fail(message):
    twin.kill()
    sys.exit(message + "\n--- rehearse printed ---\n" + "".join(output))


url = read_line_matching(r"live view: (http://127\.0\.0\.1:\d+/)").group(1)
host = url[len("http://"):-1]


def handshake_status(origin):
    """The status line the server answers a WebSocket upgrade from `origin` with."""
    with socket.create_connection(host.split(":"), timeout=10) as s:
        s.sendall(("GET /live HTTP/1.1\r\nHost: %s\r\nUpgrade: websocket\r\n"
                   "Connection: Upgrade\r\nSec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\n"
                   "Sec-WebSocket-Version: 13\r\nOrigin: %s\r\n\r\n" % (host, origin)).encode())
        return s.recv(4096).decode("latin-1").split("\r\n")[0]


# Another site's page may not drive the twin (a command can write files); our own page may.
if " 101 " in handshake_status("http://evil.example"):
    fail("a WebSocket from another origin was accepted")
if " 101 " not in handshake_status("http://" + host):
    fail("a WebSocket from the page's own origin was refused")

options = webdriver.ChromeOptions()
for argument in ("--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
                 "--window-size=1200,900", "--user-data-dir=" + os.path.join(work, "chromium")):
    options.add_argument(argument)
browser = webdriver.Chrome(service=Service("/usr/bin/chromedriver"), options=options)
try:
    browser.set_page_load_timeout(60)
    browser.get(url)

    def wait_for(condition, what, timeout=120):
        deadline = time.time() + timeout
        while time.time() < deadline:
            if condition():
                return
            time.sleep(0.2)
        fail("the page never showed " + what + "; its log:\n" +
             browser.find_element(By.ID, "log").text)

    def frames(eye):
        return int(browser.find_element(By.ID, eye + "-count").text)

    wait_for(lambda: frames("left") >= 3 and frames("right") >= 3, "3 frames of each eye")
    first = browser.find_element(By.ID, "left").get_attribute("src")
    wait_for(lambda: browser.find_element(By.ID, "left").get_attribute("src") != first,
             "a new left-eye frame")

    box = browser.find_element(By.ID, "command")
    box.send_keys("name bottle", Keys.ENTER)
    wait_for(lambda: "learn: bottle" in browser.find_element(By.ID, "log").text,
             "the answer to 'name bottle'")
    box.send_keys("name can", Keys.ENTER)
    wait_for(lambda: "learn: can" in browser.find_element(By.ID, "log").text,
             "the answer to 'name can'")
    box.send_keys("where bottle", Keys.ENTER)
    wait_for(lambda: "answer: where bottle → candidate" in browser.find_element(By.ID, "log").text,
             "the answer to 'where bottle'")
    box.send_keys("nmae can", Keys.ENTER)
    wait_for(lambda: "did you mean 'name'" in browser.find_element(By.ID, "log").text,
             "the refusal of a mistyped command")
    time.sleep(1.0)  # one more frame with the candidates labelled
    browser.save_screenshot(screenshot)
finally:
    browser.quit()

# The browser is gone: the twin goes on and answers the terminal.
twin.stdin.write("where bottle\n")
twin.stdin.flush()
read_line_matching(r"answer: where bottle")
twin.stdin.write("save session.yaml\nquit\n")
twin.stdin.flush()
read_line_matching(r"saved \d+ commands")
if twin.wait(timeout=120) != 0:
    fail("rehearse exited with %d" % twin.returncode)
# Watching changes nothing: the session, live view, real-time idling and all, replays to the
# same outcomes (the saved criteria hold them).
replay = subprocess.run([exe, "run", os.path.join(work, "session.yaml")], capture_output=True,
                        text=True)
if replay.returncode != 0:
    fail("the watched session did not replay:\n" + replay.stdout + replay.stderr)
print("live view updated, answered from the page, the twin outlived the browser, and the "
      "session replays")
