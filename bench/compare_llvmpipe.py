#!/usr/bin/env python3
"""brougham against Mesa's llvmpipe, side by side, in one run.

    bench/compare_llvmpipe.py [--brougham BUILD/brougham] [--frames 20] [--rounds 3]
                              [--cases bunny,ogre,...] [--scratch DIR] [--no-install]

What it does, all in this one run on this one machine:
  1. builds ../shared/tools/llvmpipe_ref with its build.sh into a scratch folder (installing
     libosmesa6-dev and libegl-dev with apt-get when they are missing, unless --no-install),
     and generates the 1M-triangle grid there with its gen_mesh.py (bench/grid1m.toml is
     copied next to it, since scene paths are relative to the scene file);
  2. per case and thread count (1: LP_NUM_THREADS=0 / --threads 1; 2: LP_NUM_THREADS=2 /
     --threads 2), runs `brougham bench` and `llvmpipe_ref` ALTERNATELY, --rounds times, and
     keeps the median of each side's per-run ms_median (steady-state ms/frame);
  3. times the whole command (process start → PNG on disk) of `brougham render` and
     `llvmpipe_ref --frames 1 --out`, alternately, and the peak RSS of every process
     (os.wait4's ru_maxrss);
  4. prints the table as Markdown (ratio = brougham / llvmpipe: below 1 brougham is faster).
Timings on a shared machine are noisy: only ratios measured in the same run mean anything.
The runs so far, and the targets they are measured against, are in bench/RESULTS.md.
Python 3 standard library only.
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
# What the comparison reads from outside the repository, each from one environment variable:
# the models (the tests' BROUGHAM_MODELS_DIR) and Mesa's llvmpipe harness.
MODELS_DIR = Path(os.environ.get("BROUGHAM_MODELS_DIR", ROOT / ".." / "shared" / "models")).resolve()
LLVMPIPE_DIR = Path(os.environ.get("BROUGHAM_LLVMPIPE_DIR",
                                   ROOT / ".." / "shared" / "tools" / "llvmpipe_ref")).resolve()
MODELS = MODELS_DIR / "common-3d-test-models" / "data"
# How the bench scenes name the models folder (relative to bench/).
SCENE_MODELS_PREFIX = "../../shared/models/"

# name → (scene file, llvmpipe_ref arguments drawing the same mesh, camera and resolution).
# The camera is llvmpipe_ref's default (eye 0,0,3, target 0, fov 45, near 0.1, far 100) in all.
CASES = {
    "bunny": ("bunny.toml", ["--obj", str(MODELS / "stanford-bunny.obj"), "--fit"]),
    "ogre": ("ogre.toml", ["--obj", str(MODELS / "ogre.obj"), "--fit"]),
    "grid1m": ("grid1m.toml", ["--obj", "{scratch}/grid1m.obj", "--scale", "2.2"]),
    "fill8x": ("fill8x.toml", ["--obj", str(HERE / "meshes" / "fill8x.obj")]),
    "bunny_4k": ("bunny_4k.toml", ["--obj", str(MODELS / "stanford-bunny.obj"), "--fit",
                                   "--width", "3840", "--height", "2160"]),
}
WHOLE_COMMAND_CASES = ["bunny", "grid1m"]


def run_measured(cmd, env=None):
    """Runs cmd with os.wait4 so its own peak RSS is known; returns (stdout, seconds, MiB)."""
    with tempfile.TemporaryFile(mode="w+") as out, tempfile.TemporaryFile(mode="w+") as err:
        start = time.perf_counter()
        proc = subprocess.Popen(cmd, stdout=out, stderr=err, env=env)
        _, status, usage = os.wait4(proc.pid, 0)
        wall = time.perf_counter() - start
        proc.returncode = os.waitstatus_to_exitcode(status)
        out.seek(0)
        err.seek(0)
        if proc.returncode != 0:
            sys.exit(f"compare_llvmpipe: {' '.join(map(str, cmd))} failed "
                     f"({proc.returncode}):\n{err.read()}")
        return out.read(), wall, usage.ru_maxrss / 1024.0  # ru_maxrss is KiB on Linux


def last_json(text):
    for line in reversed(text.strip().splitlines()):
        if line.startswith("{"):
            return json.loads(line)
    sys.exit(f"compare_llvmpipe: no JSON line in:\n{text}")


def require_folder(path, variable):
    if not path.is_dir():
        sys.exit(f"compare_llvmpipe: {variable} ({path}) is absent: set {variable} to the folder")


def ensure_llvmpipe(scratch, install):
    require_folder(LLVMPIPE_DIR, "BROUGHAM_LLVMPIPE_DIR")
    if not Path("/usr/include/GL/osmesa.h").exists() or not Path("/usr/include/EGL/egl.h").exists():
        if not install:
            sys.exit("compare_llvmpipe: libosmesa6-dev / libegl-dev missing (drop --no-install)")
        subprocess.run(["apt-get", "install", "-y", "libosmesa6-dev", "libegl-dev"], check=True,
                       stdout=subprocess.DEVNULL)
    exe = scratch / "llvmpipe_ref"
    subprocess.run([str(LLVMPIPE_DIR / "build.sh"), str(exe)], check=True)
    return exe


def copy_scene(scene, scratch):
    """The bench scene copied into scratch, its meshes named by absolute paths: the models
    folder's from MODELS_DIR, the others resolved against bench/ (grid1m.obj stays beside it)."""
    lines = []
    for line in scene.read_text().splitlines():
        key, eq, value = line.partition("=")
        if key.strip() == "mesh" and eq:
            mesh = value.strip().strip('"')
            if mesh.startswith(SCENE_MODELS_PREFIX):
                mesh = str(MODELS_DIR / mesh[len(SCENE_MODELS_PREFIX):])
            elif mesh != "grid1m.obj":
                mesh = str((scene.parent / mesh).resolve())
            line = f'mesh = "{mesh}"'
        lines.append(line)
    copy = scratch / scene.name
    copy.write_text("\n".join(lines) + "\n")
    return copy


def prepare_scenes(scratch):
    require_folder(MODELS_DIR, "BROUGHAM_MODELS_DIR")
    grid = scratch / "grid1m.obj"
    if not grid.exists():
        subprocess.run([sys.executable, str(LLVMPIPE_DIR / "gen_mesh.py"), "grid", str(grid)],
                       check=True, stdout=subprocess.DEVNULL)
    return {name: copy_scene(HERE / scene, scratch) for name, (scene, _) in CASES.items()}


def fmt(x, digits=1):
    return "–" if x is None else f"{x:.{digits}f}"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--brougham", default=str(ROOT / "build-bench" / "brougham"))
    ap.add_argument("--frames", type=int, default=20, help="timed frames per run")
    ap.add_argument("--rounds", type=int, default=3, help="alternations per case and thread count")
    ap.add_argument("--cases", default=",".join(CASES))
    ap.add_argument("--threads", default="1,2")
    ap.add_argument("--scratch", default=None, help="scratch folder (default: a temp dir)")
    ap.add_argument("--no-install", action="store_true")
    ap.add_argument("--json", help="also write every measurement to this file")
    args = ap.parse_args()

    scratch = Path(args.scratch or tempfile.mkdtemp(prefix="brougham-bench-")).resolve()
    scratch.mkdir(parents=True, exist_ok=True)
    llvmpipe = ensure_llvmpipe(scratch, not args.no_install)
    scenes = prepare_scenes(scratch)
    brougham = args.brougham
    cases = [c for c in args.cases.split(",") if c]
    thread_counts = [int(t) for t in args.threads.split(",")]

    def lp_args(name):
        return [a.replace("{scratch}", str(scratch)) for a in CASES[name][1]]

    def lp_env(threads):
        env = dict(os.environ)
        env["LP_NUM_THREADS"] = "0" if threads == 1 else str(threads)
        return env

    rows, record = [], []
    for name in cases:
        for threads in thread_counts:
            b_ms, l_ms, b_rss, l_rss, b_json = [], [], [], [], None
            for _ in range(args.rounds):
                out, _, rss = run_measured([brougham, "bench", str(scenes[name]), "--repeat",
                                            str(args.frames), "--threads", str(threads)])
                b_json = last_json(out)
                b_ms.append(b_json["ms_median"])
                b_rss.append(rss)
                out, _, rss = run_measured(
                    [str(llvmpipe)] + lp_args(name) + ["--shade", "lambert", "--frames",
                                                       str(args.frames + 1)], env=lp_env(threads))
                l_json = last_json(out)
                l_ms.append(l_json["ms_median"])
                l_rss.append(rss)
            b, l = statistics.median(b_ms), statistics.median(l_ms)
            row = dict(case=name, threads=threads, brougham_ms=b, llvmpipe_ms=l, ratio=b / l,
                       brougham_runs=b_ms, llvmpipe_runs=l_ms, brougham_rss=max(b_rss),
                       llvmpipe_rss=max(l_rss), stages=b_json["stages_ms_median"],
                       triangles=b_json["triangles"], mesh_mib=b_json["mesh_bytes"] / 2**20,
                       fb_mib=b_json["framebuffer_bytes"] / 2**20)
            rows.append(row)
            print(f"# {name} t={threads}: brougham {b_ms} ms, llvmpipe {l_ms} ms", file=sys.stderr)

    whole = []
    for name in [c for c in WHOLE_COMMAND_CASES if c in cases]:
        b_s, l_s, b_rss, l_rss = [], [], [], []
        for _ in range(args.rounds):
            _, s, rss = run_measured([brougham, "render", str(scenes[name]), "-o",
                                      str(scratch / f"{name}.brougham.png"), "--threads", "2"])
            b_s.append(s)
            b_rss.append(rss)
            _, s, rss = run_measured([str(llvmpipe)] + lp_args(name) +
                                     ["--shade", "lambert", "--frames", "1", "--out",
                                      str(scratch / f"{name}.llvmpipe.png")], env=lp_env(2))
            l_s.append(s)
            l_rss.append(rss)
        b, l = statistics.median(b_s) * 1e3, statistics.median(l_s) * 1e3
        whole.append(dict(case=name, brougham_ms=b, llvmpipe_ms=l, ratio=b / l,
                          brougham_rss=max(b_rss), llvmpipe_rss=max(l_rss)))

    print(f"Steady state, ms/frame (median of {args.rounds} alternating runs × {args.frames} "
          "frames); ratio = brougham / llvmpipe, < 1 is faster.\n")
    print("| case | tris | thr | brougham ms | llvmpipe ms | ratio | brougham stages ms "
          "(clear/vtx/setup/bin/raster/resolve) | peak RSS MiB b / lp | mesh+fb MiB |")
    print("|---|---:|---:|---:|---:|---:|---|---:|---:|")
    for r in rows:
        st = r["stages"]
        stages = "/".join(fmt(st[k]) for k in
                          ("clear", "vertex", "clip_setup", "binning", "raster", "resolve"))
        print(f"| {r['case']} | {r['triangles']} | {r['threads']} | {fmt(r['brougham_ms'])} | "
              f"{fmt(r['llvmpipe_ms'])} | {fmt(r['ratio'], 2)} | {stages} | "
              f"{fmt(r['brougham_rss'], 0)} / {fmt(r['llvmpipe_rss'], 0)} | "
              f"{fmt(r['mesh_mib'] + r['fb_mib'], 0)} |")
    print("\n2-thread speed-up (ms at 1 thread / ms at 2):\n")
    print("| case | brougham | llvmpipe |")
    print("|---|---:|---:|")
    for name in cases:
        by = {r["threads"]: r for r in rows if r["case"] == name}
        if 1 in by and 2 in by:
            print(f"| {name} | {fmt(by[1]['brougham_ms'] / by[2]['brougham_ms'], 2)} | "
                  f"{fmt(by[1]['llvmpipe_ms'] / by[2]['llvmpipe_ms'], 2)} |")
    if whole:
        print("\nWhole command, process start → PNG on disk (2 threads), ms:\n")
        print("| case | brougham render | llvmpipe_ref --frames 1 | ratio | peak RSS MiB b / lp |")
        print("|---|---:|---:|---:|---:|")
        for w in whole:
            print(f"| {w['case']} | {fmt(w['brougham_ms'], 0)} | {fmt(w['llvmpipe_ms'], 0)} | "
                  f"{fmt(w['ratio'], 2)} | {fmt(w['brougham_rss'], 0)} / "
                  f"{fmt(w['llvmpipe_rss'], 0)} |")
    if args.json:
        Path(args.json).write_text(json.dumps({"steady": rows, "whole": whole}, indent=1))


if __name__ == "__main__":
    main()
