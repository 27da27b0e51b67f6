#!/usr/bin/env python3
"""The viewer in a real browser: solves a scenario with `manipopt solve`, opens its viewer.html in
headless Chromium at #t=0, at #t=3 and at mid-time, and checks that the page references nothing
on the network, reports no error, draws something in its 3-D view, and shows the robot
elsewhere at the later times than at 0. Keeps the screenshot at 3 s as an artefact for review.

Only the standard library: the screenshots are decoded here (Chromium writes 8-bit PNGs)."""

import argparse
import base64
import html
import os
import re
import struct
import subprocess
import sys
import tempfile
import zlib

# What a page must not reference: anything fetched over the network or from another file.
NETWORK = re.compile(
    r"""(?:\b(?:src|href|action|poster|data)\s*=\s*["']?\s*(?:https?:|//|ftp:|ws:|wss:))"""
    r"""|url\(\s*["']?\s*(?:https?:|//)"""
    r"""|\bimport\s*(?:[^'";]*\bfrom\s*)?["'](?:https?:|//|\./|\.\./|/)"""
    r"""|@import|\bfetch\s*\(|XMLHttpRequest|new\s+WebSocket|\bimportScripts\s*\(""",
    re.IGNORECASE)
BACKGROUND = (0xF4, 0xF5, 0xF7)  # the view's clear colour (viewer.js)


def read_png(path):
    """(width, height, rows of (r, g, b) tuples) of an 8-bit, non-interlaced RGB or RGBA PNG."""
    with open(path, "rb") as f:
        blob = f.read()
    if blob[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError(f"{path}: not a PNG")
    pos, idat, header = 8, b"", None
    while pos < len(blob):
        length, kind = struct.unpack(">I4s", blob[pos:pos + 8])
        body = blob[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    width, height, depth, colour, _, _, interlace = header
    if depth != 8 or colour not in (2, 6) or interlace:
        raise ValueError(f"{path}: PNG depth {depth} colour type {colour} interlace {interlace}")
    channels = 3 if colour == 2 else 4
    raw = zlib.decompress(idat)
    stride = width * channels
    rows, previous = [], bytearray(stride)
    for y in range(height):
        kind = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            left = line[i - channels] if i >= channels else 0
            up = previous[i]
            corner = previous[i - channels] if i >= channels else 0
            if kind == 1:
                line[i] = (line[i] + left) & 255
            elif kind == 2:
                line[i] = (line[i] + up) & 255
            elif kind == 3:
                line[i] = (line[i] + (left + up) // 2) & 255
            elif kind == 4:
                p = left + up - corner
                pa, pb, pc = abs(p - left), abs(p - up), abs(p - corner)
                line[i] = (line[i] + (left if pa <= pb and pa <= pc else up if pb <= pc else corner)) & 255
        rows.append([tuple(line[x * channels:x * channels + 3]) for x in range(width)])
        previous = line
    return width, height, rows


def chromium(binary, url, *extra):
    # A profile of its own per run (two of these tests may run at once, and a second Chromium on
    # one profile would hand its page to the first), and no reliance on a large /dev/shm.
    with tempfile.TemporaryDirectory() as profile:
        command = [binary, "--headless", "--no-sandbox", "--disable-gpu-sandbox",
                   "--disable-dev-shm-usage", f"--user-data-dir={profile}",
                   "--enable-unsafe-swiftshader", "--use-angle=swiftshader", "--hide-scrollbars",
                   "--window-size=1280,900", "--enable-logging=stderr", "--v=0",
                   "--virtual-time-budget=8000", *extra, url]
        run = subprocess.run(command, capture_output=True, text=True, timeout=180)
    if run.returncode != 0:
        sys.exit(f"chromium failed ({run.returncode}): {run.stderr[-2000:]}")
    return run


def console_errors(stderr):
    """The page's console errors and uncaught exceptions in Chromium's log."""
    errors = []
    for line in stderr.splitlines():
        if ":CONSOLE" not in line:
            continue
        message = line.split("] ", 1)[-1]
        if "ERROR:CONSOLE" in line or re.search(r'^"(Uncaught|\w*Error\b)', message):
            errors.append(message)
    return errors


def rect(attributes, name):
    match = re.search(r'\b' + name + r'="([0-9.,-]+)"', attributes)
    if not match:
        sys.exit(f"the page set no {name} (did its script run?)")
    return [int(float(v)) for v in match.group(1).split(",")]


def drawn(pixel):
    return max(abs(a - b) for a, b in zip(pixel, BACKGROUND)) > 12


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--manipopt", required=True)
    parser.add_argument("--chromium", required=True)
    parser.add_argument("--config", required=True)
    parser.add_argument("--out", required=True)
    parser.add_argument("--artifact", help="where to keep the screenshot at 3 s")
    parser.add_argument("--three", help="another three.js ES module to inline in place of the "
                        "built-in one (e.g. Debian's libjs-three, the fallback)")
    args = parser.parse_args()

    solve = subprocess.run([args.manipopt, "solve", args.config, "--out", args.out, "--quiet"],
                           capture_output=True, text=True, timeout=600)
    if solve.returncode not in (0, 1):
        sys.exit(f"manipopt solve exited {solve.returncode}: {solve.stderr}")
    page = os.path.join(os.path.abspath(args.out), "viewer.html")
    with open(page, encoding="utf-8") as f:
        text = f.read()
    found = NETWORK.findall(text)
    assert not found, f"viewer.html references the network or other files: {found[:5]}"
    if args.three:
        with open(args.three, "rb") as f:
            module = base64.b64encode(f.read()).decode()
        text, count = re.subn(r'("three":"data:text/javascript;base64,)[A-Za-z0-9+/=]+"',
                              lambda m: m.group(1) + module + '"', text)
        assert count == 1, "no three.js import map in viewer.html"
        page = page[:-len(".html")] + "_other_three.html"
        with open(page, "w", encoding="utf-8") as f:
            f.write(text)

    with open(os.path.join(args.out, "trajectory.csv")) as f:
        duration = float(f.read().strip().splitlines()[-1].split(",")[0])
    times = (0.0, 3.0, round(duration / 2, 3))
    shots = {}
    with tempfile.TemporaryDirectory() as scratch:
        for t in times:
            url = "file://" + page + f"#t={t:g}"
            dom = chromium(args.chromium, url, "--dump-dom")
            opening = re.search(r"<html[^>]*>", dom.stdout)
            assert opening, "no <html> in the dumped page"
            attributes = html.unescape(opening.group(0))
            assert 'data-status="ready"' in attributes, f"the page did not finish: {attributes}"
            assert "data-errors" not in attributes, f"the page reported errors: {attributes}"
            assert f'data-time="{t:g}"' in attributes or t > 0, attributes
            errors = console_errors(dom.stderr)
            shot_path = os.path.join(scratch, f"t{t:g}.png")
            shot = chromium(args.chromium, url, f"--screenshot={shot_path}")
            errors += console_errors(shot.stderr)
            assert not errors, f"console errors at t={t:g}: {errors}"
            shots[t] = (read_png(shot_path), rect(attributes, "data-view-rect"),
                        rect(attributes, "data-robot-rect"))
            if t == 3.0 and args.artifact:
                os.makedirs(os.path.dirname(os.path.abspath(args.artifact)), exist_ok=True)
                with open(shot_path, "rb") as src, open(args.artifact, "wb") as dst:
                    dst.write(src.read())

    first, view, robot_first = shots[0.0]
    x, y, w, h = view
    region = [(i, j) for j in range(y, min(y + h, first[1])) for i in range(x, min(x + w, first[0]))]
    assert region, f"empty view rectangle {view}"
    for t, (png, _, _) in shots.items():
        share = sum(drawn(png[2][j][i]) for i, j in region) / len(region)
        print(f"t={t:g}: {100 * share:.1f} % of the 3-D view drawn")
        assert share >= 0.02, f"t={t:g}: only {100 * share:.2f} % of the view is drawn"
    # Where the robot is at either time, the two pictures must differ.
    for t in times[1:]:
        later, _, robot_later = shots[t]
        x0 = min(robot_first[0], robot_later[0])
        y0 = min(robot_first[1], robot_later[1])
        x1 = max(robot_first[2], robot_later[2])
        y1 = max(robot_first[3], robot_later[3])
        box = [(i, j) for j in range(y0, y1) for i in range(x0, x1)]
        assert box, f"the robot has no extent on the page ({robot_first}, {robot_later})"
        changed = sum(max(abs(a - b) for a, b in zip(first[2][j][i], later[2][j][i])) > 24
                      for i, j in box) / len(box)
        print(f"t=0 against t={t:g}: {100 * changed:.1f} % of the robot's box changed")
        assert changed >= 0.02, f"the robot did not move by t={t:g} ({100 * changed:.2f} %)"
    print("viewer ok")


if __name__ == "__main__":
    main()
