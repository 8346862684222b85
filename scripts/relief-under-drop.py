#!/usr/bin/python3
"""Where each rough-wall drop of a campaign sits on its relief.

A drop's static angles (static_contact_angle_*) are measured against the wall's mean plane, the
flat wall's surface (scene_state wall_surface). On a relief whose roll-off wavelength is not small
against the drop's base the drop sits in a basin or on a hill of the relief, and its contact line
lies above or below that plane, higher on one side than on the other. This script rebuilds each
rough-wall job's start (`fracsph simulate --stop-after-steps 1` with the job's parameters: the wall
is fixed, so its relief is the one the drop sat on), takes each wall column's top, and prints,
relative to the mean plane: the relief's mean over the drop's final footprint (the series' last
base_radius) and over its contact ring (0.85-1.15 of it), the ring's front (+x, down the slope),
rear, and the two sides, beside the job's angles. A markdown table on standard output.
Needs python3-numpy and python3-h5py (Debian).
  scripts/relief-under-drop.py CAMPAIGN_DIR [FRACSPH]
"""
import json
import os
import sqlite3
import subprocess
import sys
import tempfile

import h5py
import numpy as np


def wall_tops(checkpoint):
    """(x, y, top) of every wall column, and the mean plane's height (the surface of the angles)."""
    with h5py.File(checkpoint) as f:
        fields = f["fields"]
        kind, x, y, z = (fields[k][:] for k in ("kind", "x", "y", "z"))
        names = [n.decode() if isinstance(n, bytes) else n for n in f["scalars/names"][:]]
        scalars = dict(zip(names, f["scalars/values"][:]))
    wall = kind != 0
    x, y, z = x[wall], y[wall], z[wall]
    key = np.round(x * 1000).astype(np.int64) * 10**7 + np.round(y * 1000).astype(np.int64)
    order = np.lexsort((z, key))
    last = np.r_[key[order][1:] != key[order][:-1], True]  # the highest site of each column
    return x[order][last], y[order][last], z[order][last], scalars["wall_surface"]


def main():
    if len(sys.argv) not in (2, 3):
        sys.exit(__doc__.strip().splitlines()[-1])
    campaign = sys.argv[1]
    fracsph = sys.argv[2] if len(sys.argv) == 3 else os.path.join(os.path.dirname(__file__), "..", "build", "fracsph")
    db = sqlite3.connect(os.path.join(campaign, "campaign.db"))
    rows = db.execute("SELECT seq, id, params, state FROM jobs WHERE stage = 'run' ORDER BY seq").fetchall()
    print("| seq | wall.s_fs | seed | start (deg) | base radius (h) | footprint mean (h) | ring mean (h) | ring front"
          " | rear | left | right | advancing | receding | fit | cap |")
    print("|" + "---|" * 15)
    with tempfile.TemporaryDirectory() as tmp:
        scene = os.path.join(tmp, "scene.yaml")
        with open(scene, "w") as f:
            f.write("scene: inclined_wall\n")
        for seq, job, params, state in rows:
            p = json.loads(params)
            if p.get("wall.surface", "flat") == "flat" or state != "done":
                continue
            out = os.path.join(tmp, str(seq))
            sets = []
            for k, v in p.items():
                sets += ["--set", f"{k}={v if isinstance(v, str) else json.dumps(v)}"]
            # Interrupted after its first step (exit code 3), with its checkpoint written.
            subprocess.run([fracsph, "simulate", scene, "--out", out, "--stop-after-steps", "1", "--quiet"] + sets,
                           capture_output=True)
            x, y, top, plane = wall_tops(os.path.join(out, "checkpoint.h5"))
            # The job's stored results, and its last sample's footprint radius and centre (a store
            # without series, an archive: half the base length, the axis at x = 0).
            r = dict(db.execute("SELECT name, value FROM results WHERE job = ?", (job,)).fetchall())
            last = dict(db.execute('SELECT "column", value FROM series WHERE job = ? AND sample = '
                                   '(SELECT MAX(sample) FROM series WHERE job = ?)', (job, job)).fetchall())
            a = last.get("base_radius", 0.5 * r["base_length"])
            cx = last.get("centre_x", 0.0)
            # A column's surface lies half a spacing above its top site, as the mean plane above
            # the mean top (drop_on_wall.cpp); the spacing from the columns' grid.
            xs = np.unique(np.round(x, 6))
            spacing = float(np.median(np.diff(xs)))
            relief = top + 0.5 * spacing - plane
            # About the drop's final axis: x its centre of mass (the series' centre_x), y = 0 (no
            # force across the slope moves it; the edge angles assume it too).
            rr = np.hypot(x - cx, y)
            inside, ring = rr < a, (rr > 0.85 * a) & (rr < 1.15 * a)
            cells = [relief[inside].mean(), relief[ring].mean()] + [
                relief[ring & side].mean() for side in (x > cx, x < cx, y > 0, y < 0)]
            angles = [r.get(k) if r.get(k) is not None else float("nan") for k in ("static_contact_angle_advancing_deg",
                      "static_contact_angle_receding_deg", "static_contact_angle_fit_deg",
                      "static_contact_angle_cap_deg")]
            print(f"| {seq} | {p['wall.s_fs']} | {p.get('wall.roughness_seed', '')} | "
                  f"{p.get('initial.contact_angle_deg', '')} | {a:.2f} | " +
                  " | ".join(f"{c:+.2f}" for c in cells) + " | " + " | ".join(f"{c:.1f}" for c in angles) + " |")


if __name__ == "__main__":
    main()
