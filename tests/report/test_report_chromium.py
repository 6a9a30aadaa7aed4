"""report.html in headless Chromium (Debian's ``chromium``, installed by scripts/setup.sh): the page,
its figures and its interactive parts (3D mesh view, frame slider) load without a script error and
without fetching anything from the network. The page checks itself after loading and writes the
result into ``<pre id="report-status">`` (echofusion.report.interactive.status_script)."""

import json
import os
import re
import shutil
import subprocess

import pytest

from echofusion.io.sequence import read_sequence
from echofusion.pipeline import PipelineConfig, make_segmenter, run_pipeline

FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--no-first-run", "--disable-background-networking",
         "--disable-component-update", "--disable-sync",
         "--enable-unsafe-swiftshader",  # software WebGL for the 3D view (the page is a trusted local file)
         "--host-resolver-rules=MAP * ~NOTFOUND"]  # no name resolves: nothing could be fetched


@pytest.fixture(scope="module")
def report(tmp_path_factory):
    from echofusion.simulate import SimulationConfig, simulate_sequence

    root = tmp_path_factory.mktemp("chromium")
    seq_dir = simulate_sequence(SimulationConfig(preset="fetal-head", frames=5, seed=3, size=48, spacing_mm=2.0),
                                root / "seq", progress=False)
    sequence = read_sequence(seq_dir)
    config = PipelineConfig(image_size_px=64, progress=False)
    run_pipeline(sequence, root / "run", config, make_segmenter("oracle", sequence))
    return root / "run" / "report.html"


def _chromium():
    path = shutil.which("chromium")
    if path is None:
        if os.environ.get("CI"):
            pytest.fail("chromium is not installed (scripts/setup.sh installs it)")
        pytest.skip("chromium is not installed (apt-get install chromium)")
    return path


def test_report_has_no_network_references(report):
    page = report.read_text(encoding="utf-8")
    assert page.count("<script") >= 2 and "Plotly" in page  # plotly.js embedded, not referenced
    markup = re.sub(r"<script>.*?</script>", "", page, flags=re.S)  # the page itself, without the JS library
    assert "<link" not in markup and "<script src" not in markup
    assert not re.search(r"""\b(src|href)\s*=\s*["']?(https?:)?//""", markup)


def test_report_loads_in_headless_chromium(report, tmp_path):
    chromium = _chromium()
    result = subprocess.run([chromium, *FLAGS, f"--user-data-dir={tmp_path / 'profile'}", "--virtual-time-budget=30000",
                             "--dump-dom", report.as_uri()], capture_output=True, encoding="utf-8", errors="replace",
                            timeout=300)
    assert result.returncode == 0, result.stderr[-2000:]
    match = re.search(r'<pre id="report-status">(.*?)</pre>', result.stdout, re.S)
    assert match, "the page's status block is missing"
    status = json.loads(match.group(1))
    assert status["plotly"] is True
    assert status["figures"] == {"mesh-view": True, "frame-slider": True}
    assert status["slider_steps"] == 5 and status["slider_works"] is True
    assert status["errors"] == [] and status["network"] == []
    assert status["ok"] is True
    # every PNG figure decoded: the browser reports their natural sizes
    assert result.stdout.count("data:image/png;base64,") >= 6
