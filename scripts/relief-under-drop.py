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


def start_of(checkpoint):
    """The built start: every resolved parameter, the lower wall's column tops (x, y, top) about
    the mean plane (the surface the angles are measured against), the spacing and the period."""
    with h5py.File(checkpoint) as f:
        fields = f["fields"]
        kind, ident, x, y, z = (fields[k][:] for k in ("kind", "id", "x", "y", "z"))
        names = [n.decode() if isinstance(n, bytes) else n for n in f["scalars/names"][:]]
        scalars = dict(zip(names, f["scalars/values"][:]))
        texts = {(n.decode() if isinstance(n, bytes) else n): (v.decode() if isinstance(v, bytes) else v)
                 for n, v in zip(f["texts/names"][:], f["texts/values"][:])}
    prm = dict(kv.split("=", 1) for kv in texts["parameters"].split(";") if kv)
    spacing = float(prm["fluid.number_density"]) ** (-1.0 / 3.0)
    wall = kind != 0
    if "upper_wall_first_id" in scalars:  # a fracture: its lower wall only
        wall &= ident < scalars["upper_wall_first_id"]
    x, y, z = x[wall], y[wall], z[wall]
    # Each site's column by its lattice index: sites at the cell centres of a grid from the period's
    # start along x (a periodic wall) or from a whole number of spacings (the footprint's edges);
    # a jittered site stays within half a spacing of its centre.
    x0 = scalars["box.lo0"] if scalars.get("box.periodic0", 0) else 0.0
    key = np.floor((x - x0) / spacing).astype(np.int64) * 10**7 + np.floor(y / spacing).astype(np.int64)
    order = np.lexsort((z, key))
    last = np.r_[key[order][1:] != key[order][:-1], True]  # the highest site of each column
    x, y, top = x[order][last], y[order][last], z[order][last]
    # A column's surface half a spacing above its top site, as the mean plane lies half a spacing
    # above the mean top (drop_on_wall.cpp).
    relief = top + 0.5 * spacing - scalars["wall_surface"]
    period = scalars["box.length0"] if scalars.get("box.periodic0", 0) else None
    return prm, x, y, relief, period


def main():
    if len(sys.argv) not in (2, 3):
        sys.exit(__doc__.strip().splitlines()[-1])
    campaign = sys.argv[1]
    fracsph = sys.argv[2] if len(sys.argv) == 3 else os.path.join(os.path.dirname(__file__), "..", "build", "fracsph")
    db = sqlite3.connect(os.path.join(campaign, "campaign.db"))
    staged = any(c[1] == "stage" for c in db.execute("PRAGMA table_info(jobs)"))
    rows = db.execute("SELECT seq, id, scene, params, state FROM jobs" + (" WHERE stage = 'run'" if staged else "") +
                      " ORDER BY seq").fetchall()
    print("| seq | wall.s_fs | seed | start (deg) | base radius (h) | footprint mean (h) | ring mean (h) | ring front"
          " | rear | left | right | advancing | receding | fit | cap |")
    print("|" + "---|" * 15)
    with tempfile.TemporaryDirectory() as tmp:
        for seq, job, scene_name, params, state in rows:
            p = json.loads(params)
            if p.get("wall.surface", "flat") == "flat" or state != "done":
                continue
            scene = os.path.join(tmp, "scene.yaml")
            with open(scene, "w") as f:
                f.write(f"scene: {scene_name}\n")
            out = os.path.join(tmp, str(seq))
            sets = []
            for k, v in p.items():
                sets += ["--set", f"{k}={v if isinstance(v, str) else json.dumps(v)}"]
            # Interrupted after its first step (exit code 3), with its checkpoint written.
            run = subprocess.run([fracsph, "simulate", scene, "--out", out, "--stop-after-steps", "1", "--quiet"] +
                                 sets, capture_output=True, text=True)
            if run.returncode != 3:
                sys.exit(f"relief-under-drop: job {seq}: fracsph simulate ended with {run.returncode}:\n{run.stderr}")
            prm, x, y, relief, period = start_of(os.path.join(out, "checkpoint.h5"))
            # The job's stored results, and its last sample's footprint radius and centre (a store
            # without series, an archive: half the base length, the axis at x = 0).
            r = {k: v for k, v in db.execute("SELECT name, value FROM results WHERE job = ?", (job,)) if v is not None}
            last = {k: v for k, v in db.execute(
                'SELECT "column", value FROM series WHERE job = ? AND sample = '
                '(SELECT MAX(sample) FROM series WHERE job = ?)', (job, job)) if v is not None}
            a = last["base_radius"] if "base_radius" in last else 0.5 * r.get("base_length", float("nan"))
            cx = last.get("centre_x", 0.0)
            # About the drop's final axis: x its centre of mass (the series' centre_x, unwrapped:
            # taken back into the wall's period), y = 0 (no force across the slope moves it; the
            # edge angles assume it too).
            dx = x - cx
            if period:
                dx = np.remainder(dx + 0.5 * period, period) - 0.5 * period
            rr = np.hypot(dx, y)
            inside, ring = rr < a, (rr > 0.85 * a) & (rr < 1.15 * a)
            cells = [relief[inside].mean(), relief[ring].mean()] + [
                relief[ring & side].mean() for side in (dx > 0, dx < 0, y > 0, y < 0)]
            angles = [r.get(k, float("nan")) for k in (
                "static_contact_angle_advancing_deg", "static_contact_angle_receding_deg",
                "static_contact_angle_fit_deg", "static_contact_angle_cap_deg")]
            print(f"| {seq} | {prm['wall.s_fs']} | {prm['wall.roughness_seed']} | {prm['initial.contact_angle_deg']}"
                  f" | {a:.2f} | " + " | ".join(f"{c:+.2f}" for c in cells) + " | " +
                  " | ".join(f"{c:.1f}" for c in angles) + " |")


if __name__ == "__main__":
    main()
