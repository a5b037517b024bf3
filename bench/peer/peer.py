#!/usr/bin/env python3
"""Renders the same RIB scenes with our reyes and with Aqsis 1.8.4, side by side.

For each scene: the median wall time of each renderer over several runs
(run in alternation, reyes then Aqsis, after one warm-up each), the ratio
Aqsis/reyes, the micropolygons each made, the peak memory (maximum resident
set size, from /usr/bin/time -v) of each, and the RMS error of each image
against a converged reference rendered by reyes (ShadingRate 0.0625,
PixelSamples 16x16). Images are float TIFFs, compared with imgdiff.
See README.md beside this file.
"""

import argparse
import json
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))

# name: (shading rate, pixel samples, displaced)
SCENES = {
    "sphere-sr1-ps2": (1.0, 2, False),
    "sphere-sr0.25-ps4": (0.25, 4, False),
    "sphere-sr0.25-ps8": (0.25, 8, False),
    "displaced-sr0.25-ps8": (0.25, 8, True),
}
REFERENCE = (0.0625, 16)  # shading rate, pixel samples
DISPLACEMENT = 'Attribute "displacementbound" "sphere" [0.06]\n    Displacement "bumps" "float Km" [0.05]'


def Fill(template, fields):
    text = template
    for key, value in fields.items():
        text = text.replace("@" + key + "@", str(value))
    left = re.findall(r"@[A-Z]+@", text)
    if left:
        sys.exit("peer: template fields left unfilled: " + " ".join(sorted(set(left))))
    return text


def WriteScene(path, output, width, height, rate, samples, displaced, statistics_line):
    with open(os.path.join(HERE, "scene.rib.in")) as f:
        template = f.read()
    with open(path, "w") as f:
        f.write(Fill(template, {
            "STATISTICS": statistics_line,
            "OUTPUT": output,
            "DISPLAY": "tiff",
            "WIDTH": width,
            "HEIGHT": height,
            "SAMPLES": samples,
            "SHADINGRATE": rate,
            "DISPLACEMENT": DISPLACEMENT if displaced else "",
        }))


def Run(command, log):
    """Runs command under /usr/bin/time -v; returns (wall seconds, peak KiB, output)."""
    timing = log + ".time"
    start = time.monotonic()
    with open(log, "w") as out:
        rc = subprocess.call(["/usr/bin/time", "-v", "-o", timing] + command, stdout=out, stderr=subprocess.STDOUT)
    wall = time.monotonic() - start
    with open(log) as f:
        text = f.read()
    if rc != 0:
        sys.exit("peer: %s exited %d:\n%s" % (" ".join(command), rc, text[-2000:]))
    peak = 0
    with open(timing) as f:
        for line in f:
            if "Maximum resident set size" in line:
                peak = int(line.split(":")[-1])
    return wall, peak, text


def ReyesMicropolygons(text):
    m = re.search(r"^\s*micropolygons\s+(\d+)", text, re.M)
    return int(m.group(1)) if m else None


def AqsisMicropolygons(text):
    m = re.search(r"Micropolygons:\s*\n\s*(\d+) created", text)
    return int(m.group(1)) if m else None


def Rms(imgdiff, reference, image):
    out = subprocess.run([imgdiff, "--json", reference, image], capture_output=True, text=True)
    if out.returncode not in (0, 1):
        sys.exit("peer: imgdiff %s %s: %s" % (reference, image, out.stdout + out.stderr))
    return json.loads(out.stdout)["overall"]["rms"]


def Main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--runs", type=int, default=5, help="timed runs of each renderer per scene (default 5)")
    parser.add_argument("--threads", type=int, default=2, help="reyes worker threads (default 2; Aqsis has one)")
    parser.add_argument("--scenes", default=",".join(SCENES),
                        help="comma-separated scene names or numbers 1-%d (default all)" % len(SCENES))
    parser.add_argument("--quick", action="store_true", help="a smoke check: 80x60 instead of 640x480")
    parser.add_argument("--build", default=os.path.join(ROOT, "build"), help="our build tree (default ROOT/build)")
    parser.add_argument("--aqsis", default="/opt/aqsis-1.8.4", help="Aqsis prefix (default /opt/aqsis-1.8.4)")
    parser.add_argument("--keep", help="work in this directory and keep it (default: a temporary one, removed)")
    args = parser.parse_args()

    names = list(SCENES)
    chosen = []
    for item in args.scenes.split(","):
        item = item.strip()
        if item.isdigit() and 1 <= int(item) <= len(names):
            item = names[int(item) - 1]
        if item not in SCENES:
            sys.exit("peer: unknown scene %r (scenes: %s)" % (item, ", ".join(names)))
        chosen.append(item)
    width, height = (80, 60) if args.quick else (640, 480)
    bin_dir = os.path.join(args.build, "bin")
    reyes, slc, imgdiff = (os.path.join(bin_dir, n) for n in ("reyes", "slc", "imgdiff"))
    aqsis, aqsl = (os.path.join(args.aqsis, "bin", n) for n in ("aqsis", "aqsl"))
    for tool in (reyes, slc, imgdiff, aqsis, aqsl, "/usr/bin/time"):
        if not os.access(tool, os.X_OK):
            sys.exit("peer: %s is missing (build the tree; install Aqsis; apt-get install time)" % tool)

    work = args.keep or tempfile.mkdtemp(prefix="peer-")
    os.makedirs(work, exist_ok=True)
    try:
        # The displacement, compiled by each renderer's own compiler.
        ours, theirs = os.path.join(work, "reyes-shaders"), os.path.join(work, "aqsis-shaders")
        os.makedirs(ours, exist_ok=True)
        os.makedirs(theirs, exist_ok=True)
        source = os.path.join(HERE, "shaders", "bumps.sl")
        subprocess.check_call([slc, "-o", os.path.join(ours, "bumps.slo"), source])
        subprocess.check_call([aqsl, "-o", os.path.join(theirs, "bumps.slx"), source], stdout=subprocess.DEVNULL)
        aqsis_shaders = ":".join([theirs] + [os.path.join(args.aqsis, "share/aqsis/shaders", kind)
                                             for kind in ("surface", "light", "displacement")])
        reyes_cmd = [reyes, "--quiet", "--threads", str(args.threads), "--shaderpath", ours]
        aqsis_cmd = [aqsis, "-shaders=" + aqsis_shaders]

        print("peer: %dx%d, %d run(s) each after one warm-up, reyes --threads %d, Aqsis 1 thread; work in %s"
              % (width, height, args.runs, args.threads, work))
        references = {}
        rows = []
        for name in chosen:
            rate, samples, displaced = SCENES[name]
            d = os.path.join(work, name)
            os.makedirs(d, exist_ok=True)
            if displaced not in references:
                # Each renderer's own converged image too: the two standard
                # plastic shaders differ, so Aqsis against the reyes reference
                # measures the shaders, not the sampling.
                for who, cmd in (("reyes", reyes_cmd), ("aqsis", aqsis_cmd)):
                    ref = os.path.join(work, "reference-%s-%s.tif" % (who, "displaced" if displaced else "plain"))
                    rib = ref[:-4] + ".rib"
                    WriteScene(rib, ref, width, height, REFERENCE[0], REFERENCE[1], displaced, "")
                    Run(cmd + [rib], rib + ".log")
                    references[(who, displaced)] = ref
                references[displaced] = references[("reyes", displaced)]
            r_img, a_img = os.path.join(d, "reyes.tif"), os.path.join(d, "aqsis.tif")
            r_rib, a_rib = os.path.join(d, "reyes.rib"), os.path.join(d, "aqsis.rib")
            WriteScene(r_rib, r_img, width, height, rate, samples, displaced, "")
            WriteScene(a_rib, a_img, width, height, rate, samples, displaced, "")
            # Counts from one more run each, with the statistics on.
            r_stats, a_stats = os.path.join(d, "reyes-stats.rib"), os.path.join(d, "aqsis-stats.rib")
            WriteScene(r_stats, os.path.join(d, "reyes-stats.tif"), width, height, rate, samples, displaced, "")
            WriteScene(a_stats, os.path.join(d, "aqsis-stats.tif"), width, height, rate, samples, displaced,
                       'Option "statistics" "endofframe" [3]')
            r_mp = ReyesMicropolygons(Run(reyes_cmd + ["--stats", r_stats], r_stats + ".log")[2])
            a_mp = AqsisMicropolygons(Run(aqsis_cmd + [a_stats], a_stats + ".log")[2])
            times = {"reyes": [], "aqsis": []}
            peaks = {"reyes": [], "aqsis": []}
            for i in range(args.runs + 1):  # run 0 is the warm-up
                for who, cmd in (("reyes", reyes_cmd + [r_rib]), ("aqsis", aqsis_cmd + [a_rib])):
                    wall, peak, _ = Run(cmd, os.path.join(d, "%s-%d.log" % (who, i)))
                    if i:
                        times[who].append(wall)
                        peaks[who].append(peak)
            ratios = [a / r for a, r in zip(times["aqsis"], times["reyes"])]
            row = {
                "scene": name,
                "reyes_s": statistics.median(times["reyes"]),
                "aqsis_s": statistics.median(times["aqsis"]),
                "ratio": statistics.median(ratios),
                "reyes_mp": r_mp,
                "aqsis_mp": a_mp,
                "reyes_mib": statistics.median(peaks["reyes"]) / 1024.0,
                "aqsis_mib": statistics.median(peaks["aqsis"]) / 1024.0,
                "reyes_rms": Rms(imgdiff, references[displaced], r_img),
                "aqsis_rms": Rms(imgdiff, references[displaced], a_img),
                "aqsis_own_rms": Rms(imgdiff, references[("aqsis", displaced)], a_img),
            }
            rows.append(row)
            print("  %-22s done" % name, flush=True)

        header = ("scene", "reyes s", "aqsis s", "aqsis/reyes", "reyes MP", "aqsis MP", "reyes MiB", "aqsis MiB",
                  "reyes RMS", "aqsis RMS", "aqsis RMS own")
        print("\n" + " | ".join(header))
        print(" | ".join("-" * len(h) for h in header))
        for r in rows:
            print(" | ".join([
                r["scene"], "%.3f" % r["reyes_s"], "%.3f" % r["aqsis_s"], "%.2f" % r["ratio"],
                str(r["reyes_mp"]), str(r["aqsis_mp"]), "%.1f" % r["reyes_mib"], "%.1f" % r["aqsis_mib"],
                "%.5f" % r["reyes_rms"], "%.5f" % r["aqsis_rms"], "%.5f" % r["aqsis_own_rms"]]))
        print("\ntimes: medians of the wall time; aqsis/reyes: median of the run-by-run ratios; MP: micropolygons"
              " (reyes --stats, Aqsis endofframe statistics); MiB: median peak resident memory; RMS: against the"
              " reyes reference at ShadingRate %g, PixelSamples %dx%d (imgdiff, all channels); aqsis RMS own: against"
              " Aqsis's own image at those settings" %
              (REFERENCE[0], REFERENCE[1], REFERENCE[1]))
    finally:
        if not args.keep:
            shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    Main()
