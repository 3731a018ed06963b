"""The report page of a run (renders/<scene>/index.html) opened in headless Chromium."""
import json
import os
import re
import shutil
import subprocess

from conftest import free_test_run, need, read_png  # noqa: F401 (fixture)

CHROMIUM = ["chromium", "--headless=new", "--no-sandbox", "--disable-gpu", "--hide-scrollbars"]

# A page beside the report that opens it in a frame and writes what it finds into its DOM:
# every image's state, the links, the sections, the errors the frame raised.
PROBE = """<!DOCTYPE html><html><body>
<iframe id="f" src="index.html" width="1000" height="4000"></iframe>
<pre id="result">pending</pre>
<script>
const f = document.getElementById("f");
f.onload = () => {
  const d = f.contentDocument;
  const images = [...d.images].map(i => ({src: i.getAttribute("src"), ok: i.complete && i.naturalWidth > 0,
                                          width: i.naturalWidth}));
  document.getElementById("result").textContent = JSON.stringify({
    images, links: [...d.querySelectorAll("a")].map(a => a.getAttribute("href")),
    sections: [...d.querySelectorAll("h2")].map(h => h.textContent), title: d.title});
};
</script></body></html>"""


def probe(folder):
    with open(os.path.join(folder, "probe.html"), "w") as f:
        f.write(PROBE)
    r = subprocess.run(CHROMIUM + ["--allow-file-access-from-files", "--virtual-time-budget=15000", "--dump-dom",
                                   "file://" + os.path.join(folder, "probe.html")],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr[-2000:]
    m = re.search(r'<pre id="result">(.*?)</pre>', r.stdout, re.S)
    assert m, r.stdout[-2000:]
    text = m.group(1).replace("&quot;", '"').replace("&amp;", "&").replace("&lt;", "<").replace("&gt;", ">")
    assert text != "pending", "the report never finished loading"
    return json.loads(text)


def test_the_report_loads_every_picture_and_links_its_json(free_test_run, tmp_path):
    need("chromium")
    folder = tmp_path / "report"
    shutil.copytree(free_test_run, folder)
    found = probe(str(folder))
    assert found["title"] == "qtree: free_test"
    srcs = {i["src"] for i in found["images"]}
    assert {"keyframes.png", "overview.png", "tree.svg"} <= srcs
    for image in found["images"]:
        assert image["ok"], image
        assert image["width"] > 100, image
    for link in found["links"]:
        assert os.path.isfile(folder / link), link
    assert "plan_result.json" in found["links"]
    for section in ("Plan", "Keyframes", "Overview", "The search", "Motion-layer calls", "Margins", "Robustness", "Timing"):
        assert section in found["sections"]
    # the screenshot: the page drawn, the keyframes' table (light wood) and sky in it
    shot = tmp_path / "page.png"
    r = subprocess.run(CHROMIUM + ["--window-size=1000,1400", "--screenshot=" + str(shot),
                                   "file://" + str(folder / "index.html")], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0 and shot.is_file(), r.stderr[-2000:]
    image = read_png(str(shot))
    white = (image.min(axis=2) > 0.97).mean()
    assert white < 0.9, "the page is blank"
    wood = ((image[:, :, 0] > 0.75) & (image[:, :, 1] > 0.65) & (image[:, :, 2] > 0.5) & (image[:, :, 2] < 0.8)).mean()
    assert wood > 0.02, "no keyframe drawn (the table's colour is missing)"


def test_a_missing_picture_is_seen_by_the_probe(free_test_run, tmp_path):
    """The probe can fail: the same report with its keyframes removed."""
    need("chromium")
    folder = tmp_path / "broken"
    shutil.copytree(free_test_run, folder)
    os.remove(folder / "keyframes.png")
    found = probe(str(folder))
    bad = [i["src"] for i in found["images"] if not i["ok"]]
    assert bad == ["keyframes.png"]
