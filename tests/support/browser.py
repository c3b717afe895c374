"""Test support: a headless Chromium driven over the DevTools protocol on a pipe pair
(``--remote-debugging-pipe``: no websocket, no extra package), for the report test."""

from __future__ import annotations

import fcntl
import json
import os
import shutil
import subprocess
import tempfile
import threading
import time
from pathlib import Path

import pytest


def chromium(repo: Path) -> str:
    """The Chromium executable; installs it with scripts/install-report-deps.sh if absent
    and allowed (root); otherwise skips with the reason."""
    for name in ("chromium", "chromium-browser"):
        if shutil.which(name):
            return shutil.which(name)
    script = repo / "scripts" / "install-report-deps.sh"
    if os.geteuid() != 0:
        pytest.skip(f"chromium not installed and not root: run `sudo bash {script}`")
    proc = subprocess.run(["bash", str(script)], capture_output=True, text=True, timeout=900)
    if proc.returncode != 0 or not shutil.which("chromium"):
        pytest.skip(f"chromium cannot be installed here ({script} exit {proc.returncode}):\n"
                    f"{proc.stderr[-2000:]}")
    return shutil.which("chromium")


class HeadlessChromium:
    """A headless Chromium driven through the Chrome DevTools Protocol on a pipe pair:
    the browser reads NUL-terminated JSON commands on fd 3 and writes replies on fd 4."""

    def __init__(self, exe: str, timeout: float = 60.0):
        self.timeout = timeout
        self._profile = tempfile.TemporaryDirectory(prefix="geardyn-chromium-")
        cmd_r, self._cmd_w = os.pipe()
        self._out_r, out_w = os.pipe()

        def child_fds():  # runs in the child before exec: its fds 3 and 4 become the pipes
            a = fcntl.fcntl(cmd_r, fcntl.F_DUPFD, 10)
            b = fcntl.fcntl(out_w, fcntl.F_DUPFD, 10)
            os.dup2(a, 3)
            os.dup2(b, 4)

        self.proc = subprocess.Popen(
            [exe, "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
             "--disable-background-networking", "--disable-component-update", "--disable-sync",
             "--disable-dev-shm-usage", f"--user-data-dir={self._profile.name}",
             "--window-size=1600,1200", "--remote-debugging-pipe", "about:blank"],
            stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
            close_fds=False, preexec_fn=child_fds)
        os.close(cmd_r)
        os.close(out_w)
        self._id = 0
        self._replies: dict[int, dict] = {}
        self._cv = threading.Condition()
        threading.Thread(target=self._read, daemon=True).start()

    def _read(self) -> None:
        buf = b""
        while chunk := os.read(self._out_r, 1 << 16):
            buf += chunk
            *messages, buf = buf.split(b"\0")
            with self._cv:
                for m in messages:
                    reply = json.loads(m)
                    if "id" in reply:  # events (no id) are not needed
                        self._replies[reply["id"]] = reply
                self._cv.notify_all()

    def send(self, method: str, params: dict | None = None, session: str | None = None,
             timeout: float | None = None) -> dict:
        self._id += 1
        msg = {"id": self._id, "method": method, "params": params or {}}
        if session:
            msg["sessionId"] = session
        os.write(self._cmd_w, json.dumps(msg).encode() + b"\0")
        deadline = time.monotonic() + (timeout or self.timeout)
        with self._cv:
            while self._id not in self._replies:
                if time.monotonic() > deadline or self.proc.poll() is not None:
                    raise AssertionError(f"Chromium: no reply to {method} "
                                         f"(exit code {self.proc.poll()})")
                self._cv.wait(0.2)
            reply = self._replies.pop(self._id)
        if "error" in reply:
            raise AssertionError(f"Chromium: {method} failed: {reply['error']}")
        return reply["result"]

    def open(self, url: str) -> str:
        """A new tab at ``url``; returns its session id."""
        target = self.send("Target.createTarget", {"url": "about:blank"})["targetId"]
        session = self.send("Target.attachToTarget", {"targetId": target, "flatten": True})["sessionId"]
        self.send("Page.navigate", {"url": url}, session=session)
        return session

    def evaluate(self, session: str, expression: str, timeout: float = 120.0):
        result = self.send("Runtime.evaluate", {"expression": expression, "awaitPromise": True,
                                                "returnByValue": True}, session=session, timeout=timeout)
        if "exceptionDetails" in result:
            raise AssertionError(f"JavaScript error in the report: {result['exceptionDetails']}")
        return result["result"].get("value")

    def close(self) -> None:
        try:
            self.send("Browser.close", timeout=10)
        except AssertionError:
            pass
        try:
            self.proc.wait(timeout=20)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait()
        os.close(self._cmd_w)
        os.close(self._out_r)
        self._profile.cleanup()
