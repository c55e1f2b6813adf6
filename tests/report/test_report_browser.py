"""report.html in a real browser: headless Chromium loads every embedded figure, and nothing errors on the console.

The page under test is report.html itself with one probe script put in its ``<head>``: it records every
error event (a script error, a resource that fails) and every ``console.error`` call, and on ``load``
writes each image's ``naturalWidth``/``naturalHeight`` and the errors into the DOM, which
``--dump-dom`` prints.  Chromium's own console log (``--enable-logging=stderr``) is read as well.  The
probe is first run on a page with a broken image and a console error, so the check is seen to catch
both.  A screenshot of the report is written to docs/_build/report/report.png (not committed): the
docs build's artefact.  Skipped, with the reason, where Chromium is not installed (``.ci/run`` installs
it with apt).
"""

import json
import re
import shutil
import subprocess
import warnings
from pathlib import Path

import pytest

from suspension_ss.cli import main
from suspension_ss.report import FIGURE_CAPTIONS

ROOT = Path(__file__).resolve().parents[2]
EXAMPLES = ROOT / "examples" / "scenarios"
SCREENSHOT = ROOT / "docs" / "_build" / "report" / "report.png"
CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")

pytestmark = pytest.mark.skipif(CHROMIUM is None, reason="headless Chromium is not installed (Debian: "
                                "apt-get install -y chromium; .ci/run installs it)")

#: Chromium's flags: headless, no sandbox (root in CI containers), and nothing fetched from the network.
FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync",
         "--disable-default-apps", "--enable-logging=stderr", "--v=0", "--virtual-time-budget=10000"]

PROBE = """<script>
window.__errors = [];
window.addEventListener("error", function (e) {
  window.__errors.push(String(e.message || (e.target && (e.target.src || "").slice(0, 60)) || e));
}, true);
window.addEventListener("unhandledrejection", function (e) { window.__errors.push(String(e.reason)); });
var _ce = console.error;
console.error = function () { window.__errors.push(Array.from(arguments).join(" ")); _ce.apply(console, arguments); };
window.addEventListener("load", function () {
  var imgs = Array.from(document.images).map(function (i) {
    return {alt: i.alt, complete: i.complete, width: i.naturalWidth, height: i.naturalHeight}; });
  var pre = document.createElement("pre"); pre.id = "suspension-ss-check";
  pre.textContent = JSON.stringify({images: imgs, errors: window.__errors});
  document.body.appendChild(pre);
});
</script>"""


def _chromium(tmp_path, *args):
    profile = tmp_path / "chromium-profile"
    return subprocess.run([CHROMIUM, *FLAGS, f"--user-data-dir={profile}", *args], capture_output=True,
                          text=True, timeout=180, check=False)


def _check(tmp_path, page: str) -> tuple[dict, list]:
    """(the probe's findings, Chromium's console lines at error level) for the HTML *page*."""
    probed = tmp_path / "probed.html"
    probed.write_text(page.replace("<head>", "<head>" + PROBE, 1), encoding="utf-8")
    done = _chromium(tmp_path, "--dump-dom", probed.as_uri())
    assert done.returncode == 0, done.stderr[-2000:]
    found = re.search(r'<pre id="suspension-ss-check">(.*?)</pre>', done.stdout, re.S)
    assert found, "the probe wrote nothing: the page did not finish loading\n" + done.stderr[-2000:]
    text = found.group(1).replace("&quot;", '"').replace("&lt;", "<").replace("&gt;", ">").replace("&amp;", "&")
    console = [ln for ln in done.stderr.splitlines() if "CONSOLE" in ln and ("ERROR" in ln or "Uncaught" in ln)]
    return json.loads(text), console


def test_the_probe_sees_a_broken_image_and_a_console_error(tmp_path):
    page = ('<!DOCTYPE html><html><head><meta charset="utf-8"></head><body>'
            '<img src="data:image/png;base64,AAAA" alt="broken"><script>console.error("boom")</script></body></html>')
    found, _ = _check(tmp_path, page)
    assert found["images"] == [{"alt": "broken", "complete": True, "width": 0, "height": 0}]
    assert "boom" in found["errors"]


def test_report_html_renders_in_chromium_with_every_figure(tmp_path, capsys):
    out = tmp_path / "out"
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        assert main(["run", str(EXAMPLES / "mini_baja_paper.toml"), "-o", str(out), "--report"]) == 0
    page = (out / "report.html").read_text(encoding="utf-8")
    found, console = _check(tmp_path, page)
    # modes, simulate and transmissibility were run: mode shapes, time response and transmissibility drawn
    expected = [FIGURE_CAPTIONS[n] for n in ("mode_shapes.png", "time.png", "transmissibility.png")]
    assert [i["alt"] for i in found["images"]] == expected
    for image in found["images"]:
        assert image["complete"] and image["width"] > 0 and image["height"] > 0, image
    assert found["errors"] == [] and console == []
    SCREENSHOT.parent.mkdir(parents=True, exist_ok=True)
    shot = _chromium(tmp_path, f"--screenshot={SCREENSHOT}", "--window-size=1200,5000",
                     (out / "report.html").as_uri())
    assert shot.returncode == 0 and SCREENSHOT.stat().st_size > 10_000, shot.stderr[-2000:]
