#!/usr/bin/env python3
"""Opens a report's index.html in a real browser (headless Chromium), from a
copy of the report folder in another place with the original removed, as a
user who was sent the folder would:

  report_browser_test.py PNEUMAP [SCREENSHOT.png]

- every link and image source in index.html is relative and names a file in
  the copy;
- in the browser every image has loaded (drawn, with a width), and the table
  of runs has one row per run of the database;
- a screenshot of the page (kept at SCREENSHOT.png, default
  report-browser-screenshot.png in the working folder) is a drawn page, not
  a blank one.

Exit 0 passed, 1 failed, 77 skipped (no chromium: said so, and counted
skipped by ctest)."""
import json, os, re, shutil, subprocess, sys, tempfile, zlib

pneumap = os.path.abspath(sys.argv[1])
screenshot = os.path.abspath(sys.argv[2] if len(sys.argv) > 2 else "report-browser-screenshot.png")
browser = next((b for b in ("chromium", "chromium-browser", "google-chrome") if shutil.which(b)), None)
if not browser:
    print("SKIPPED: no headless browser (Debian: chromium)")
    sys.exit(77)

def fail(message):
    sys.exit("FAILED: " + message)

def chromium(*args):
    # As root Chromium needs --no-sandbox; a profile of its own keeps runs apart.
    profile = tempfile.mkdtemp(prefix="pneumap-chromium-")
    try:
        r = subprocess.run([browser, "--headless", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage", "--hide-scrollbars",
                            "--allow-file-access-from-files", f"--user-data-dir={profile}", *args],
                           capture_output=True, text=True, timeout=120)
    finally:
        shutil.rmtree(profile, ignore_errors=True)
    if r.returncode != 0:
        fail(f"{browser} exited {r.returncode}: {r.stderr[-2000:]}")
    return r.stdout

def png_size_and_rows(path):
    """Width, height and the number of distinct rows of a PNG as stored
    (filtered), read with the standard library: a blank page has a few, a
    drawn one hundreds."""
    data = open(path, "rb").read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        fail(f"{path} is not a PNG")
    pos, idat, width, height, depth, kind = 8, b"", 0, 0, 0, 0
    while pos < len(data):
        n = int.from_bytes(data[pos:pos + 4], "big")
        tag, body = data[pos + 4:pos + 8], data[pos + 8:pos + 8 + n]
        if tag == b"IHDR":
            width, height, depth, kind = int.from_bytes(body[:4], "big"), int.from_bytes(body[4:8], "big"), body[8], body[9]
        elif tag == b"IDAT":
            idat += body
        pos += 12 + n
    raw = zlib.decompress(idat)
    stride = 1 + width * {2: 3, 6: 4, 0: 1, 4: 2}[kind] * depth // 8
    # Rows alike in pixels are alike once filtered too, so a page of one
    # colour has next to no distinct rows.
    rows = {raw[k * stride:(k + 1) * stride] for k in range(height)}
    return width, height, len(rows)

work = tempfile.mkdtemp(prefix="pneumap-browser-")
try:
    # A small study of its own: 2 x 2 cases of a short horizontal pipe.
    open(os.path.join(work, "scene.yaml"), "w").write(
        "pipe: {orientation: horizontal, length: 0.2, diameter: 0.04, ends: closed_until_gas}\n"
        "particles: {loading: 0.05, init: random}\n"
        "gas: {velocity: 10.0, start: 0.01, cell: 4.0e-3}\n"
        "time: {duration: 0.04}\noutput: {every: 0.005}\n")
    open(os.path.join(work, "browse.yaml"), "w").write(
        "study: browse\nscene: scene.yaml\nsweep: {gas.velocity: [8.0, 12.0], particles.loading: [0.03, 0.05]}\n"
        "classify: {from: 0.02}\n")
    for args in (["run", "browse.yaml", "--quiet"], ["report", "--db", "results/browse.sqlite", "--out", "made"]):
        subprocess.run([pneumap] + args, cwd=work, check=True)
    runs = int(subprocess.run([pneumap, "query", "--db", "results/browse.sqlite", "SELECT count(*) FROM runs"],
                              cwd=work, check=True, capture_output=True, text=True).stdout.split()[-1])

    # The copy, somewhere else, with the original and the results gone.
    copy = os.path.join(work, "elsewhere", "report copy")
    shutil.copytree(os.path.join(work, "made"), copy)
    shutil.rmtree(os.path.join(work, "made"))
    shutil.rmtree(os.path.join(work, "results"))
    index = os.path.join(copy, "index.html")
    page = open(index).read()

    links = re.findall(r'(?:href|src)="([^"]*)"', page)
    if not links:
        fail("index.html links to nothing")
    for link in links:
        if link.startswith("#"):
            continue
        if re.match(r"^[a-zA-Z][a-zA-Z0-9+.-]*:", link) or link.startswith("/"):
            fail(f"index.html has a link that is not relative: {link}")
        if not os.path.exists(os.path.join(copy, link.replace("&amp;", "&"))):
            fail(f"index.html links to {link}, which is not in the copied report folder")

    # In the browser: a copy of the page with a check that runs once it has
    # loaded, and writes what it saw into the page, which Chromium prints.
    check = os.path.join(copy, "browser-check.html")
    script = """<script>
window.addEventListener('load', () => {
  const images = [...document.images];
  const broken = images.filter(i => !(i.complete && i.naturalWidth > 0)).map(i => i.getAttribute('src'));
  const tables = [...document.querySelectorAll('table.runs')].map(t => t.querySelectorAll('tr').length - 1);
  const out = document.createElement('pre');
  out.id = 'browser-check';
  out.textContent = JSON.stringify({images: images.length, broken: broken, rows: tables});
  document.body.appendChild(out);
});
</script>
"""
    open(check, "w").write(page.replace("</body>", script + "</body>"))
    dom = chromium("--virtual-time-budget=20000", "--dump-dom", "file://" + check)
    found = re.search(r'<pre id="browser-check">(.*?)</pre>', dom, re.S)
    if not found:
        fail("the page's check did not run (no result in the DOM)")
    seen = json.loads(found.group(1).replace("&quot;", '"').replace("&amp;", "&"))
    print(f"browser: {seen['images']} images, {len(seen['broken'])} broken; run tables: {seen['rows']}; {runs} runs")
    figures = len(re.findall(r"<img ", page))
    if seen["images"] != figures or figures < runs + 2:
        fail(f"{seen['images']} images in the browser, {figures} in index.html (a phase diagram, snapshots and a "
             f"series per run make at least {runs + 2})")
    if seen["broken"]:
        fail("images that did not load: " + ", ".join(seen["broken"]))
    if seen["rows"] != [runs]:
        fail(f"the table of runs has {seen['rows']} rows, the database {runs} runs")
    os.remove(check)

    chromium("--window-size=1400,2600", f"--screenshot={screenshot}", "file://" + index)
    width, height, distinct = png_size_and_rows(screenshot)
    print(f"screenshot: {screenshot}, {width} x {height}, {distinct} distinct rows")
    if (width, height) != (1400, 2600) or distinct < 200:
        fail(f"the screenshot looks blank ({distinct} distinct rows)")
    print("PASSED")
finally:
    shutil.rmtree(work, ignore_errors=True)
