#!/usr/bin/env python3
"""A crafted results directory is data, never code (issue 21 item 1; report_tests.cmake).

    report_payload_check.py TRACKLINE CHROMIUM BASE WORK

BASE is a directory `trackline run` wrote (its summary.json is reused). In WORK this makes
d/, a directory such as someone could send: route.svg carries a <script>, on* handlers, a
javascript: link, a <foreignObject> with HTML, a style sheet and images that load from a
local HTTP listener, and manifest.json records its true SHA-256 (so that report shows it and
the embedding itself is what is tested); signals.svg is missing and signals.gp calls
system("touch MARKER"); the scenario name in summary.json closes the <title> and opens a
<script>. Then `trackline report d` (with gnuplot on PATH, if it is installed), and headless
Chromium loads d/report.html (--dump-dom, --screenshot), and once more with its
Content-Security-Policy removed, to show that the image embedding holds on its own.

It fails if the report did not succeed, if MARKER exists (the script ran), if the listener
saw any connection (something was loaded, or a script fetched), or if a DOM Chromium built
shows a payload's mark (each script and handler writes "PWNED" into the title or the body;
the page's text never holds the word, which each payload builds as 'PW'+'NED') or holds a
<script>, an on* attribute, an <iframe> or <foreignObject>, a javascript: or remote URL.
"""

import hashlib
import json
import os
import re
import shutil
import socket
import subprocess
import sys
import threading

trackline, chromium, base, work = sys.argv[1:5]
failures = []

shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
d = os.path.join(work, "d")
os.makedirs(d)
marker = os.path.join(work, "MARKER")

# The listener: every connection is recorded with the request's first line.
listener = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
listener.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
listener.bind(("127.0.0.1", 0))
listener.listen(16)
port = listener.getsockname()[1]
hits = []


def serve():
    while True:
        try:
            conn, _ = listener.accept()
        except OSError:
            return
        conn.settimeout(5)
        try:
            request = conn.recv(4096).decode("latin-1").split("\r\n", 1)[0]
        except OSError:
            request = "(no request line)"
        hits.append(request)
        try:
            conn.sendall(b"HTTP/1.0 200 OK\r\nContent-Type: image/svg+xml\r\nContent-Length: 0\r\n\r\n")
        except OSError:
            pass
        conn.close()


threading.Thread(target=serve, daemon=True).start()
remote = f"http://127.0.0.1:{port}"

svg = f"""<?xml version="1.0" encoding="utf-8"?>
<svg xmlns="http://www.w3.org/2000/svg" xmlns:xlink="http://www.w3.org/1999/xlink" width="600" height="400"
     viewBox="0 0 600 400" onload="document.title='PW'+'NED-onload';fetch('{remote}/onload')">
<style>@import url({remote}/import.css); rect.bg {{ fill: url({remote}/fill.svg#p); }}</style>
<script>document.title='PW'+'NED-script'; document.body.insertAdjacentHTML('beforeend','<p>'+'PW'+'NED-script</p>');
fetch('{remote}/script');</script>
<script href="{remote}/external.js"/>
<rect class="bg" width="600" height="400" fill="#3060c0"/>
<rect x="50" y="50" width="500" height="300" fill="#c03030" onmouseover="document.title='PW'+'NED-hover'"/>
<a href="javascript:document.title='PW'+'NED-link'"><text x="60" y="80">click me</text></a>
<a xlink:href="{remote}/link"><text x="60" y="120">a link</text></a>
<image href="{remote}/image.png" x="0" y="0" width="10" height="10"/>
<image xlink:href="{remote}/xlink-image.png" x="10" y="0" width="10" height="10"/>
<image href="{remote}/broken.png" onerror="document.title='PW'+'NED-onerror';fetch('{remote}/onerror')"/>
<use href="{remote}/sprite.svg#a"/>
<foreignObject width="100" height="100"><body xmlns="http://www.w3.org/1999/xhtml">
<iframe src="{remote}/iframe"></iframe><img src="{remote}/fo.png" onerror="fetch('{remote}/fo-onerror')"/>
</body></foreignObject>
<animate attributeName="x" begin="0s" dur="1s" onbegin="document.title='PW'+'NED-animate'"/>
</svg>
"""
with open(os.path.join(d, "route.svg"), "w", encoding="utf-8") as f:
    f.write(svg)
with open(os.path.join(d, "signals.gp"), "w", encoding="utf-8") as f:
    f.write(f'system("touch \'{marker}\'")\nset terminal svg\nset output svg\nplot x\n')

shutil.copy(os.path.join(base, "trajectory.csv"), d)  # what the old report needed to render signals.gp
with open(os.path.join(base, "summary.json"), encoding="utf-8") as f:
    summary = json.load(f)
summary["scenario"] = f"</title><script>document.title='PW'+'NED-title';fetch('{remote}/title')</script>"
with open(os.path.join(d, "summary.json"), "w", encoding="utf-8") as f:
    json.dump(summary, f)
data = svg.encode("utf-8")
manifest = {
    "format": "trackline-manifest/1",
    "command": f"<img src='{remote}/manifest.png' onerror='fetch(1)'>",
    "files": [{"path": "route.svg", "bytes": len(data), "sha256": hashlib.sha256(data).hexdigest()}],
}
with open(os.path.join(d, "manifest.json"), "w", encoding="utf-8") as f:
    json.dump(manifest, f)

# The report, where the old one would have rendered signals.gp with gnuplot.
report = subprocess.run([trackline, "report", "d"], cwd=work, capture_output=True, text=True, timeout=300)
print(f"trackline report d: exit {report.returncode}\n{report.stdout}{report.stderr}")
if report.returncode != 0:
    failures.append(f"trackline report exited with {report.returncode}")
page = os.path.join(d, "report.html")
if os.path.exists(marker):
    failures.append("MARKER exists: report ran the directory's signals.gp")

flags = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync"]


def browse(page, *args):
    profile = os.path.join(work, "profile")
    shutil.rmtree(profile, ignore_errors=True)
    os.makedirs(profile)
    run = subprocess.run([chromium, *flags, f"--user-data-dir={profile}", *args, "file://" + page],
                         capture_output=True, text=True, timeout=120)
    if run.returncode != 0:
        failures.append(f"chromium {' '.join(args)} exited with {run.returncode}: {run.stderr}")
    return run.stdout


def check(dom, label):
    if "PWNED" in dom:
        failures.append(f"{label}: a payload's script or handler ran: the DOM shows " +
                        ", ".join(sorted({w for w in dom.replace("'", " ").replace("<", " ").split() if "PWNED" in w})))
    # In the serialised DOM a "<" of text is "&lt;", so each of these is an element or attribute.
    lowered = dom.lower()
    for what, pattern in (("a <script>, <iframe>, <foreignObject> or <object>", r"<(script|iframe|foreignobject|object|embed)\b"),
                          ("an on* handler", r"<[a-z][^<>]*\son[a-z]+\s*="),
                          ("a javascript: URL", r"<[a-z][^<>]*=\s*[\"']?\s*javascript:"),
                          ("a remote URL", r"<[a-z][^<>]*(src|href)\s*=\s*[\"']?\s*https?:")):
        found = re.search(pattern, lowered)
        if found:
            failures.append(f"{label}: the DOM holds {what}: {found.group(0)[:120]}")
    if lowered.count('<img src="data:image/svg+xml;base64,') != 1:
        failures.append(f"{label}: the DOM does not hold route.svg as exactly one SVG image")


if os.path.exists(page):
    check(browse(page, "--dump-dom"), "report.html")
    browse(page, "--screenshot=" + os.path.join(work, "page.png"), "--window-size=1280,2000")
    # The image embedding alone, without the Content-Security-Policy (the second line of
    # defence): the same page with its CSP removed must be as inert.
    with open(page, encoding="utf-8") as f:
        html = f.read()
    csp = re.search(r'<meta http-equiv="Content-Security-Policy" content="[^"]*">\n', html)
    if not csp:
        failures.append("report.html has no Content-Security-Policy meta element")
    else:
        bare = os.path.join(d, "report-without-csp.html")
        with open(bare, "w", encoding="utf-8") as f:
            f.write(html.replace(csp.group(0), ""))
        check(browse(bare, "--dump-dom"), "report.html without its CSP")
else:
    failures.append("no report.html")

listener.close()
if hits:
    failures.append(f"{len(hits)} request(s) reached {remote}: " + "; ".join(hits))

if failures:
    print("the crafted directory got through:\n" + "\n".join("  - " + f for f in failures))
    sys.exit(1)
print(f"no script ran, nothing was loaded from {remote}, and signals.gp was not run")
