#!/usr/bin/python3
"""Drives `icub-twin rehearse` through a pseudo-terminal as a teacher would (name two objects,
where, point, push, a mistyped command and name, a point off the table, Tab completion, save),
then replays the saved scenario with `icub-twin run` and checks that it gives the same answers
and action results.

usage: rehearse_pty_test.py ICUB_TWIN WORK_DIR
"""
import json
import os
import pty
import re
import select
import shutil
import subprocess
import sys
import time

exe, work = sys.argv[1], sys.argv[2]
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
saved = os.path.join(work, "session.yaml")

pid, fd = pty.fork()
if pid == 0:
    os.chdir(work)
    # libedit needs to know the terminal; CI may run without TERM.
    os.execve(exe, [exe, "rehearse", "--speed", "0", "--seed", "3"], dict(os.environ, TERM="xterm"))

transcript = ""


def read_until(pattern, timeout=300):
    """Reads the terminal until `pattern` (a regex) has appeared since the last call."""
    global transcript
    start = len(transcript)
    deadline = time.time() + timeout
    while not re.search(pattern, transcript[start:]):
        if time.time() > deadline:
            sys.exit("timed out waiting for %r; the terminal showed:\n%s" % (pattern, transcript[start:]))
        ready, _, _ = select.select([fd], [], [], 1.0)
        if ready:
            try:
                chunk = os.read(fd, 65536).decode("utf-8", "replace")
            except OSError:
                sys.exit("rehearse ended early; the terminal showed:\n" + transcript[start:])
            transcript += chunk
    return transcript[start:]


def command(text, expect):
    os.write(fd, (text + "\r").encode())
    return read_until(expect + r"[\s\S]*rehearse> ")


def fail(message):
    sys.exit(message + "\n--- terminal ---\n" + transcript)


read_until("rehearse> ")
command("name bottle", r"learn: bottle")
command("name can", r"learn: can")
command("nmae can", r"unknown command 'nmae' — did you mean 'name'\?")
command("where botle", r"'botle' was never named — did you mean 'bottle'\?")
command("place can at 3 3", r"\(3, 3\) is off the table")
command("where bottle", r"answer: where bottle")
# Tab completes a command word: "poi" + Tab is "point".
os.write(fd, b"poi\t")
read_until(r"poi[\s\S]{0,16}nt")  # libedit may ring the bell and redraw the line
command(" bottle", r"action: point bottle")
command("push can", r"action: push can")
command("save session.yaml", r"saved \d+ commands to session.yaml")
os.write(fd, b"quit\r")
_, status = os.waitpid(pid, 0)
if os.waitstatus_to_exitcode(status) != 0:
    fail("rehearse exited with %d" % os.waitstatus_to_exitcode(status))

# What the rehearsal printed: the answers and the action results, in order.
said = re.findall(r"\] (answer|action): ([^\r\n]+)", transcript)
if len(said) != 3:
    fail("expected 1 answer and 2 action results, got %r" % said)

report = os.path.join(work, "replay")
replay = subprocess.run([exe, "run", saved, "--report", report], capture_output=True, text=True)
with open(os.path.join(report, "report.json")) as f:
    result = json.load(f)
replayed = [(e["kind"], e["text"]) for e in result["timeline"] if e["kind"] in ("answer", "action")]
if replayed != said:
    fail("the replay said\n  %r\nwhere the rehearsal said\n  %r" % (replayed, said))
if replay.returncode != 0:
    fail("the replay failed (%d):\n%s%s" % (replay.returncode, replay.stdout, replay.stderr))
if result["metrics"].get("outcomes_matched") != 3:
    fail("outcomes_matched is %r, not 3" % result["metrics"].get("outcomes_matched"))
print("rehearsal and replay agree:", said)
