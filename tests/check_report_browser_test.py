#!/usr/bin/env python3
"""The `brougham check` report in a real browser (docs/design.md §5, tests/README.md).

Makes a small check run with one unchanged scene, one deliberately changed scene (the cube's
colour) and one scene without a golden; loads the report page in headless Chromium; asserts
that every <img> decoded (naturalWidth > 0) and that the scenes appear worst first; saves a
screenshot of the page in --out. Exit 0 pass, 1 fail, 77 skip (no chromium).
"""
import argparse
import html
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile

PROBE = """
<script>
window.addEventListener('load', function () {
  var images = Array.from(document.images);
  var undecoded = images.filter(function (i) { return !(i.complete && i.naturalWidth > 0); })
                        .map(function (i) { return i.closest('.scene').dataset.name + ':' + i.alt; });
  var scenes = Array.from(document.querySelectorAll('.scene'));
  var verdict = {
    images: images.length,
    undecoded: undecoded,
    names: scenes.map(function (s) { return s.dataset.name; }),
    severities: scenes.map(function (s) { return +s.dataset.severity; }),
    title: document.title
  };
  // Hovering the new image shows the golden in its place, and leaving restores it.
  var first = document.querySelector('img.new'), golden = first.parentNode.parentNode
      .querySelector('img.golden');
  var own = first.src;
  first.dispatchEvent(new MouseEvent('mouseenter'));
  verdict.hover_flips = first.src === golden.src && own !== golden.src;
  first.dispatchEvent(new MouseEvent('mouseleave'));
  verdict.hover_restores = first.src === own;
  // The filter box hides scenes that do not match.
  var filter = document.getElementById('filter');
  filter.value = 'unchanged';
  filter.dispatchEvent(new Event('input'));
  verdict.shown_by_filter = scenes.filter(function (s) { return !s.classList.contains('hidden'); })
      .map(function (s) { return s.dataset.name; });
  filter.value = '';
  filter.dispatchEvent(new Event('input'));
  var out = document.createElement('pre');
  out.id = 'probe-verdict';
  out.textContent = JSON.stringify(verdict);
  document.body.appendChild(out);
});
</script>
"""


def chromium_command(browser, profile, *arguments):
    return [browser, "--headless", "--no-sandbox", "--disable-gpu",
            "--disable-background-networking", "--disable-component-update", "--disable-sync",
            "--no-first-run", "--hide-scrollbars", "--user-data-dir=" + profile,
            *arguments]


def fail(message):
    print("FAIL: " + message)
    sys.exit(1)


def make_scene(source, text, path, recolour=False):
    meshes = os.path.join(os.path.abspath(source), "scenes", "meshes") + "/"
    text = text.replace('mesh = "meshes/', 'mesh = "' + meshes)
    if recolour:
        changed = text.replace("color = [0.8, 0.3, 0.3]", "color = [0.3, 0.8, 0.3]")
        if changed == text:
            fail("could not change the cube's colour in scenes/showcase.toml")
        text = changed
    with open(path, "w") as f:
        f.write(text)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--brougham", required=True)
    parser.add_argument("--source", required=True)
    parser.add_argument("--out", required=True)
    args = parser.parse_args()

    browser = shutil.which("chromium") or shutil.which("chromium-browser")
    if not browser:
        print("SKIP: chromium is not installed (.ci/install-deps --test installs it)")
        return 77

    os.makedirs(args.out, exist_ok=True)
    with tempfile.TemporaryDirectory(prefix="brougham-report-") as work:
        scenes = os.path.join(work, "scenes")
        golden = os.path.join(work, "golden")
        os.makedirs(scenes)
        os.makedirs(golden)
        with open(os.path.join(args.source, "scenes", "showcase.toml")) as f:
            showcase = f.read()
        # Goldens made by the brougham under test (independent of golden_images/), then one
        # scene changed.
        # "a_unchanged" sorts first by name: the report must still put the failures first.
        make_scene(args.source, showcase, os.path.join(scenes, "a_unchanged.toml"))
        make_scene(args.source, showcase, os.path.join(scenes, "recoloured_cube.toml"))
        environment = {k: v for k, v in os.environ.items() if k != "CI"}
        update = subprocess.run([args.brougham, "check", scenes, "--golden", golden, "--update",
                                 "--report", os.path.join(work, "update-report")],
                                capture_output=True, text=True, env=environment)
        if update.returncode != 0:
            fail("check --update exited %d:\n%s%s" % (update.returncode, update.stdout,
                                                       update.stderr))
        make_scene(args.source, showcase, os.path.join(scenes, "recoloured_cube.toml"), True)
        make_scene(args.source, showcase, os.path.join(scenes, "without_golden.toml"))

        report = os.path.join(args.out, "report")
        shutil.rmtree(report, ignore_errors=True)
        run = subprocess.run([args.brougham, "check", scenes, "--golden", golden,
                              "--report", report], capture_output=True, text=True)
        print(run.stdout, end="")
        print(run.stderr, end="", file=sys.stderr)
        if run.returncode != 2:
            fail("brougham check exited %d, expected 2 (FAILURE)" % run.returncode)

        page = os.path.join(report, "index.html")
        with open(page) as f:
            text = f.read()
        probe = os.path.join(work, "probe.html")
        with open(probe, "w") as f:
            f.write(text.replace("</body>", PROBE + "</body>"))

        profile = os.path.join(work, "profile")
        dom = subprocess.run(chromium_command(browser, profile, "--virtual-time-budget=10000",
                                              "--dump-dom", "file://" + probe),
                             capture_output=True, text=True, timeout=120)
        match = re.search(r'<pre id="probe-verdict">(.*?)</pre>', dom.stdout, re.S)
        if not match:
            fail("no verdict in the DOM Chromium dumped; stderr:\n" + dom.stderr[-2000:])
        verdict = json.loads(html.unescape(match.group(1)))
        print("browser verdict:", json.dumps(verdict))

        screenshot = os.path.join(args.out, "report-screenshot.png")
        shot = subprocess.run(chromium_command(browser, os.path.join(work, "profile2"),
                                               "--window-size=1400,1500",
                                               "--screenshot=" + screenshot, "file://" + page),
                              capture_output=True, text=True, timeout=120)
        if shot.returncode != 0 or not os.path.getsize(screenshot):
            fail("Chromium wrote no screenshot; stderr:\n" + shot.stderr[-2000:])
        print("screenshot:", screenshot)

    # Two images per failing scene with a golden (new, golden, diff), one for the missing
    # golden's scene (new), three for the passing one.
    if verdict["images"] < 7:
        fail("expected at least 7 images in the page, found %d" % verdict["images"])
    if verdict["undecoded"]:
        fail("images that did not decode: " + ", ".join(verdict["undecoded"]))
    severities = verdict["severities"]
    if severities != sorted(severities, reverse=True):
        fail("scenes are not worst first: %s %s" % (verdict["names"], severities))
    if set(verdict["names"][:2]) != {"recoloured_cube", "without_golden"}:
        fail("the two failing scenes do not come first: %s" % verdict["names"])
    if verdict["names"][-1] != "a_unchanged" or severities[-1] != 0:
        fail("the passing scene is not last: %s" % verdict["names"])
    if not (verdict["hover_flips"] and verdict["hover_restores"]):
        fail("hovering the new image does not flip to the golden and back: %s" % verdict)
    if verdict["shown_by_filter"] != ["a_unchanged"]:
        fail("the filter box shows %s for 'unchanged'" % verdict["shown_by_filter"])
    print("PASS: %d images decoded, failures first, hover flips, filter filters"
          % verdict["images"])
    return 0


if __name__ == "__main__":
    sys.exit(main())
