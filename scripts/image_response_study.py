#!/usr/bin/env python3
"""Image minus geometric repose angle: exact cones, rough synthetic mounds, simulated heaps.

The study behind docs/IMAGE_RESPONSE.md (issue 34). Pure Python 3 (no packages), plus a built
`repose` for the renders (`--repose`, default build/tools/repose). Renders run one at a time.

  scripts/image_response_study.py cones    [--repose R]            # exact cones of spheres
  scripts/image_response_study.py mounds   [--repose R]            # rough synthetic mounds
  scripts/image_response_study.py heaps    DIR... [--repose R]     # simulated heaps (result.json + final_state.csv)
  scripts/image_response_study.py decompose DIR...                 # where the gap comes from (no renders)
  scripts/image_response_study.py slabs    DIR... [--repose R]     # thin slabs through the axis, rendered
  scripts/image_response_study.py check    DIR...                  # this script's geometric angle vs result.json

Each prints a Markdown table. `geometric()` below re-implements tools/heap/heap_angle.cpp
(measureHeapAngle) line for line; `check` compares it with the `geometric` section that
`repose simulate` wrote (agreement to 1e-8 deg on the study's 18 heaps, the CSV's 9 digits). The image angle is always
`repose render --measure`, sized as `repose simulate` sizes its pictures (heap_run.cpp,
camera_config.cpp: 15 mm beside the farthest sphere, 20 mm above the top, base at 0.8 of the
height), axis and plate at the simulation's (x, y) = (0, 0), z = 0.
"""

import argparse
import csv
import json
import math
import os
import random
import statistics
import subprocess
import sys
import tempfile

# --------------------------------------------------------------------------------------------
# States


def load_state(path):
    """Spheres (x, y, z, r) in metres from a DEM state CSV (x,y,z,radius,...)."""
    with open(path, newline="") as f:
        return [(float(r["x"]), float(r["y"]), float(r["z"]), float(r["radius"])) for r in csv.DictReader(f)]


def write_state(path, spheres):
    with open(path, "w") as f:
        f.write("x,y,z,radius,vx,vy,vz,clump\n")
        for i, (x, y, z, r) in enumerate(spheres):
            f.write(f"{x:.9g},{y:.9g},{z:.9g},{r:.9g},0,0,0,{i}\n")


# --------------------------------------------------------------------------------------------
# Geometric angle: tools/heap/heap_angle.cpp re-implemented


def fit_line(pts):
    """Least squares z = k r + c; returns k (image::fitLeastSquares' slope)."""
    n = len(pts)
    mx = sum(p[0] for p in pts) / n
    my = sum(p[1] for p in pts) / n
    sxx = sum((p[0] - mx) ** 2 for p in pts)
    sxy = sum((p[0] - mx) * (p[1] - my) for p in pts)
    return sxy / sxx


def angle_deg(k):
    return math.degrees(math.atan(abs(k)))


def window(spheres, lo, hi, base=0.0):
    top = max(base, max(z + r for _, _, z, r in spheres))
    h = top - base
    return base + lo * h, base + hi * h


def geometric(spheres, axis=(0.0, 0.0), lo=0.15, hi=0.8, slices=8, bin_width=0.0, base=0.0, side_angles=False):
    """measureHeapAngle: highest sphere top per radial bin in each wedge, line in the window."""
    mean_r = sum(s[3] for s in spheres) / len(spheres)
    b = bin_width if bin_width > 0 else 2 * mean_r
    zlo, zhi = window(spheres, lo, hi, base)
    half = math.pi / (2 * slices)
    polar = []
    for x, y, z, r in spheres:
        dx, dy = x - axis[0], y - axis[1]
        polar.append((math.hypot(dx, dy), math.atan2(dy, dx), z + r))

    def side(phi):
        top = {}
        for rho, a, zt in polar:
            d = math.remainder(a - phi, 2 * math.pi)
            if abs(d) > half and rho > b:
                continue
            k = math.floor(rho / b)
            if zt > top.get(k, -1e300):
                top[k] = zt
        pts = [((k + 0.5) * b, zt) for k, zt in sorted(top.items()) if zlo <= zt <= zhi]
        if len(pts) < 3:
            raise ValueError(f"too few profile points at azimuth {math.degrees(phi):.1f}")
        return angle_deg(fit_line(pts))

    left, right = [], []
    for s in range(slices):
        phi = s * math.pi / slices
        right.append(side(phi))
        left.append(side(phi + math.pi))
    out = {"left_deg": sum(left) / slices, "right_deg": sum(right) / slices}
    out["mean_deg"] = 0.5 * (out["left_deg"] + out["right_deg"])
    if side_angles:
        out["left"], out["right"] = left, right
    return out


# --------------------------------------------------------------------------------------------
# Side views computed from the spheres (no rendering): the decomposition of the gap


def view_frame(spheres, phi, axis=(0.0, 0.0)):
    """(u, v, z, r) per sphere: u image right at azimuth phi, v depth (towards the camera < 0)."""
    c, s = math.cos(phi), math.sin(phi)
    return [((x - axis[0]) * c + (y - axis[1]) * s, -(x - axis[0]) * s + (y - axis[1]) * c, z, r) for x, y, z, r in spheres]


def column_profile_angle(frame, zlo, zhi, b):
    """Geometric rule on a side view: highest sphere top per bin of |u| (centre), per side."""
    out = []
    for sign in (-1, 1):
        top = {}
        for u, _, z, r in frame:
            if sign * u < 0 and abs(u) > b:
                continue
            k = math.floor(abs(u) / b)
            if z + r > top.get(k, -1e300):
                top[k] = z + r
        pts = [((k + 0.5) * b, zt) for k, zt in sorted(top.items()) if zlo <= zt <= zhi]
        out.append(angle_deg(fit_line(pts)) if len(pts) >= 3 else float("nan"))
    return out  # left, right


def envelope(frame, step):
    """Outline of the spheres seen along v: highest point over the whole depth per column u."""
    u0 = min(u - r for u, _, _, r in frame)
    u1 = max(u + r for u, _, _, r in frame)
    n = int((u1 - u0) / step) + 2
    env = [-1e300] * n
    for u, _, z, r in frame:
        i0 = max(0, int(math.ceil((u - r - u0) / step)))
        i1 = min(n - 1, int(math.floor((u + r - u0) / step)))
        for i in range(i0, i1 + 1):
            du = u0 + i * step - u
            h = r * r - du * du
            if h >= 0:
                zz = z + math.sqrt(h)
                if zz > env[i]:
                    env[i] = zz
    return u0, step, env


def row_profile_angle(frame, zlo, zhi, step):
    """Photo rule on the computed outline: per row, the outermost column at or above the row."""
    u0, du, env = envelope(frame, step)
    rows = []
    z = zlo
    while z <= zhi:
        rows.append(z)
        z += step
    out = []
    for sign in (-1, 1):
        idx = range(len(env) - 1, -1, -1) if sign > 0 else range(len(env))
        pts = []
        for zr in rows:
            for i in idx:
                if env[i] >= zr:
                    pts.append((abs(u0 + i * du), zr))
                    break
        out.append(angle_deg(fit_line(pts)) if len(pts) >= 3 else float("nan"))
    return out


def decompose(spheres, views=8, lo=0.15, hi=0.8, slab=None, step=1.25e-4):
    """Mean over `views` azimuths of: column rule on the full-depth view, row rule on its outline.

    slab: keep only spheres whose centre lies within |v| <= slab of the axis plane of each view.
    """
    mean_r = sum(s[3] for s in spheres) / len(spheres)
    b = 2 * mean_r
    zlo, zhi = window(spheres, lo, hi)
    col, row = [], []
    for k in range(views):
        phi = k * math.pi / views
        f = view_frame(spheres, phi)
        if slab is not None:
            f = [t for t in f if abs(t[1]) <= slab]
        col += column_profile_angle(f, zlo, zhi, b)
        row += row_profile_angle(f, zlo, zhi, step)
    return statistics.fmean(col), statistics.fmean(row)


# --------------------------------------------------------------------------------------------
# Image angle: repose render --measure, sized like repose simulate


def bbox_centre(spheres):
    """The axis `repose render` takes: the centre of the spheres' bounding box in (x, y)."""
    x0 = min(s[0] - s[3] for s in spheres)
    x1 = max(s[0] + s[3] for s in spheres)
    y0 = min(s[1] - s[3] for s in spheres)
    y1 = max(s[1] + s[3] for s in spheres)
    return 0.5 * (x0 + x1), 0.5 * (y0 + y1)


def simulate_size(spheres, ppm, distance=None):
    """Picture size as repose simulate sizes it (reach about the render's axis)."""
    cx, cy = bbox_centre(spheres)
    reach = max(math.hypot(x - cx, y - cy) + r for x, y, _, r in spheres) * 1e3
    top = max(z + r for _, _, z, r in spheres) * 1e3
    k = distance / (distance - reach) if distance else 1.0
    return math.ceil(2 * (k * reach + 15) * ppm), math.ceil((k * top + 20) * ppm / 0.8)


def image(repose, spheres, views=8, ppm=8.0, distance=None, camera_height=0.0, azimuths=None, fit=None):
    """Image angle over the views (repose render --measure --json): the CLI's image object.

    The CLI's axis is the bounding-box centre of the spheres, repose simulate's (0, 0): on the
    study's heaps a few tenths of a millimetre apart (same angles to 0.001 deg orthographic).
    fit: (from, to) another fit window: the views are rendered, then measured by repose measure.
    """
    az = azimuths if azimuths is not None else [180.0 * k / views for k in range(views)]
    w, h = simulate_size(spheres, ppm, distance)
    with tempfile.TemporaryDirectory() as d:
        state = os.path.join(d, "state.csv")
        write_state(state, spheres)
        cmd = [repose, "render", state, "--views", ",".join(f"{a:g}" for a in az), "--px-per-mm", f"{ppm:g}",
               "--width", str(w), "--height", str(h), "-o", os.path.join(d, "v.png"), "--measure", "--json"]
        if distance:
            cmd += ["--perspective-distance-mm", f"{distance:g}", "--camera-height-mm", f"{camera_height:g}"]
        res = subprocess.run(cmd, capture_output=True, text=True)
        if res.returncode != 0:
            raise RuntimeError(res.stderr.strip())
        im = json.loads(res.stdout)["image"]
        if fit is None:
            return im
        pngs = [os.path.join(d, f["file"]) if not os.path.isabs(f["file"]) else f["file"]
                for f in json.loads(res.stdout)["files"]]
        res = subprocess.run([repose, "measure", *pngs, "--fit-from", f"{fit[0]:g}", "--fit-to", f"{fit[1]:g}", "--json"],
                             capture_output=True, text=True)
        if res.returncode != 0:
            raise RuntimeError(res.stderr.strip())
        views = json.loads(res.stdout)["results"]
        return {"mean_deg": statistics.fmean(v["mean_deg"] for v in views), "views": views}


# --------------------------------------------------------------------------------------------
# Synthetic heaps


def cone_shell(angle, height=0.035, radius=1e-3, spacing=5e-4):
    """libimage's coneHeapSpheres (cone_heap.cpp), equal halves, unfilled: the ground truth."""
    out = []
    for psi0 in (math.pi / 2, -math.pi / 2):
        t = math.radians(angle)
        apex = height - radius / math.cos(t)
        drop = apex - radius
        rings = max(1, math.ceil(drop / (spacing * math.sin(t))))
        for i in range(rings + 1):
            z = apex - drop * i / rings
            rho = (apex - z) / math.tan(t)
            n = max(1, math.ceil(math.pi * rho / spacing))
            for j in range(n + 1):
                if rho == 0 and j > 0:
                    break
                psi = psi0 + math.pi * j / n
                out.append((rho * math.cos(psi), rho * math.sin(psi), z, radius))
    return out


def mound_profile(angle, height, cap, toe):
    """z(rho) and its slope angle: a cone of `angle` and `height`, its top `cap` and bottom `toe`
    fractions of the height replaced by parabolas tangent to the flank (IMAGE.md's synthetic
    photos' rounded cap and toe)."""
    t = math.tan(math.radians(angle))
    foot = height / t
    rc = cap * height / t
    d = toe * height / t

    def z(rho):
        if rho < rc:
            return height - rc * t / 2 - t * rho * rho / (2 * rc)
        if d > 0 and rho > foot - d:
            return t * max(0.0, foot + d - rho) ** 2 / (4 * d) if rho < foot + d else 0.0
        return height - rho * t

    def slope(rho):
        if rho < rc:
            return math.atan(t * rho / rc)
        if d > 0 and rho > foot - d:
            return math.atan(t * max(0.0, foot + d - rho) / (2 * d))
        return math.atan(t)

    return z, slope, foot + d


def rough_mound(angle=20.0, height=0.030, radius=2.5e-3, amplitude=0.0, cap=0.0, toe=0.0, skirt=0.0, seed=1,
                spacing=0.8):
    """Spheres of `radius` at random places on the mound's surface, tangent to it from inside, each
    sunk by U(0, amplitude) along the normal: the upper envelope is the mound, the mean surface lies
    amplitude/2 lower, parallel, so the true angle is `angle` whatever the roughness. One layer:
    what either angle sees. `skirt`: a monolayer of seeds on the plate, this far beyond the foot
    (seeds rolled out of a simulated heap). Horizontal density one centre per (spacing r)^2."""
    rng = random.Random(seed)
    z_of, slope_of, reach = mound_profile(angle, height, cap, toe)
    out = []
    n = int(math.pi * reach * reach / (spacing * radius) ** 2)
    for _ in range(n):
        rho = reach * math.sqrt(rng.random())
        psi = 2 * math.pi * rng.random()
        zs, a = z_of(rho), slope_of(rho)
        sink = radius + amplitude * rng.random()
        rc, zc = rho - sink * math.sin(a), zs - sink * math.cos(a)
        zc = max(zc, radius)
        out.append((rc * math.cos(psi), rc * math.sin(psi), zc, radius))
    if skirt > 0:
        area = math.pi * ((reach + skirt) ** 2 - reach ** 2)
        for _ in range(int(0.25 * area / (2 * radius) ** 2)):  # a quarter covered
            rho = math.sqrt(reach ** 2 + rng.random() * ((reach + skirt) ** 2 - reach ** 2))
            psi = 2 * math.pi * rng.random()
            out.append((rho * math.cos(psi), rho * math.sin(psi), radius, radius))
    return out


# --------------------------------------------------------------------------------------------
# Commands


def fmt(v, nd=2):
    return "—" if v is None or (isinstance(v, float) and math.isnan(v)) else f"{v:+.{nd}f}" if v < 0 or nd < 0 else f"{v:.{nd}f}"


def msd(xs):
    return f"{statistics.fmean(xs):.2f} ± {statistics.stdev(xs):.2f}" if len(xs) > 1 else f"{xs[0]:.2f}"


def cmd_cones(a):
    print("| cone | camera | px/mm | image | geometric | image − geometric |")
    print("|---|---|---|---|---|---|")
    for angle in (15, 20, 25, 30, 35):
        sp = cone_shell(angle)
        g = geometric(sp)["mean_deg"]
        for dist, ppm in ((None, 4), (None, 8), (1000, 8), (500, 8)):
            im = image(a.repose, sp, views=4, ppm=ppm, distance=dist)["mean_deg"]
            cam = "orthographic" if dist is None else f"perspective {dist} mm"
            print(f"| {angle}° | {cam} | {ppm} | {im:.2f} | {g:.2f} | {im - g:+.2f} |", flush=True)


def cmd_mounds(a):
    print("| roughness / r | cap, toe | skirt | seed | image | geometric | image − true | geometric − true | image − geometric |")
    print("|---|---|---|---|---|---|---|---|---|")
    r = 2.5e-3
    cases = [(amp, cap, toe, sk) for amp in (0, 0.5, 1, 2, 4) for cap, toe in ((0, 0), (0.3, 0.1)) for sk in (0,)]
    cases += [(1, 0, 0, 0.03), (1, 0.3, 0.1, 0.03)]
    for amp, cap, toe, sk in cases:
        for seed in (1, 2):
            sp = rough_mound(angle=a.angle, amplitude=amp * r, radius=r, cap=cap, toe=toe, skirt=sk, seed=seed)
            g = geometric(sp)["mean_deg"]
            im = image(a.repose, sp, views=8, ppm=8)["mean_deg"]
            print(f"| {amp:g} | {cap:g}, {toe:g} | {sk * 1e3:g} mm | {seed} | {im:.2f} | {g:.2f} | {im - a.angle:+.2f} | "
                  f"{g - a.angle:+.2f} | {im - g:+.2f} |", flush=True)


def heap_dirs(dirs):
    out = []
    for d in dirs:
        try:
            with open(os.path.join(d, "result.json")) as f:
                res = json.load(f)
        except (OSError, ValueError):
            continue
        if res.get("complete") and os.path.exists(os.path.join(d, "final_state.csv")):
            out.append((d, res))
    return out


def cmd_check(a):
    print("| heap | geometric (result.json) | this script | difference |")
    print("|---|---|---|---|")
    for d, res in heap_dirs(a.dirs):
        m = res["config"].get("measure", {})
        g = geometric(load_state(os.path.join(d, "final_state.csv")), lo=m.get("window_low", 0.15),
                      hi=m.get("window_high", 0.8), slices=m.get("azimuth_slices", 8))["mean_deg"]
        ref = res["geometric"]["mean_deg"]
        print(f"| {os.path.basename(d)} | {ref:.6f} | {g:.6f} | {g - ref:.1e} |")


def seeds_of(res):
    return res.get("seeds") if isinstance(res.get("seeds"), int) else res["config"]["fill"]["count"]


def summary(rows, keys, label):
    """Mean ± SD of image − geometric per seed count, for each condition in keys."""
    print(f"\n{label}\n")
    print("| seeds | heaps | " + " | ".join(keys) + " |")
    print("|---|---|" + "---|" * len(keys))
    for n in sorted({r["seeds"] for r in rows}) + ["all"]:
        sel = [r for r in rows if n == "all" or r["seeds"] == n]
        print(f"| {n} | {len(sel)} | " + " | ".join(msd([r[k] for r in sel]) for k in keys) + " |")


def cmd_heaps(a):
    rows = []
    az16 = [180.0 * k / 16 for k in range(16)]
    print("| heap | seeds | geometric | image 4 | 8 | 16 views | 4 px/mm | 16 px/mm | persp. 1000 mm | persp. 500 mm |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for d, res in heap_dirs(a.dirs):
        sp = load_state(os.path.join(d, "final_state.csv"))
        g = geometric(sp)["mean_deg"]
        v16 = image(a.repose, sp, ppm=8, azimuths=az16)["views"]
        by = {v["azimuth_deg"]: v["mean_deg"] for v in v16}
        im = {"4": statistics.fmean(by[x] for x in (0, 45, 90, 135)),
              "8": statistics.fmean(by[x] for x in az16[::2]), "16": statistics.fmean(by.values())}
        im["ppm4"] = image(a.repose, sp, ppm=4)["mean_deg"]
        im["ppm16"] = image(a.repose, sp, ppm=16)["mean_deg"]
        im["p1000"] = image(a.repose, sp, ppm=8, distance=1000)["mean_deg"]
        im["p500"] = image(a.repose, sp, ppm=8, distance=500)["mean_deg"]
        row = {"seeds": seeds_of(res), "geometric": g, **{k: v - g for k, v in im.items()}}
        rows.append(row)
        print(f"| {os.path.basename(d)} | {row['seeds']} | {g:.2f} | " +
              " | ".join(f"{im[k]:.2f}" for k in ("4", "8", "16", "ppm4", "ppm16", "p1000", "p500")) + " |", flush=True)
    keys = ["geometric", "4", "8", "16", "ppm4", "ppm16", "p1000", "p500"]
    summary(rows, keys, "geometric, then image − geometric (deg), mean ± SD over the heaps; image columns: "
            "4, 8, 16 orthographic views at 8 px/mm; 8 views at 4 and 16 px/mm; 8 perspective views "
            "at 1000 and 500 mm, camera at the plate's height, 8 px/mm on the axis plane")


def cmd_decompose(a):
    """From the geometric rule to the image rule one step at a time, at the window 0.15-0.8 and
    at 0.25-0.8 (above the one-sphere-high foot): the geometric angle (thin wedges through the
    axis), the same rule on the whole depth of each side view (column rule: highest sphere top
    per bin of the horizontal position), the photo's rule on the computed outline of that view
    (row rule: outermost point per row), and the rendered image (8 views, 8 px/mm)."""
    rows = []
    print("| heap | seeds | geometric, slices 2 / 4 / 8 / 16 / 32 | window | geometric (8 slices) | column rule | row rule | image |")
    print("|---|---|---|---|---|---|---|---|")
    for d, res in heap_dirs(a.dirs):
        sp = load_state(os.path.join(d, "final_state.csv"))
        gs = [geometric(sp, slices=n)["mean_deg"] for n in (2, 4, 8, 16, 32)]
        row = {"seeds": seeds_of(res)}
        for n, v in zip((2, 4, 8, 16, 32), gs):
            row[f"g{n}"] = v
        for lo in (0.15, 0.25):
            c, r = decompose(sp, lo=lo)
            g = geometric(sp, lo=lo)["mean_deg"]
            im = image(a.repose, sp, ppm=8, fit=None if lo == 0.15 else (lo, 0.8))["mean_deg"]
            row.update({f"geo{lo}": g, f"col{lo}": c, f"row{lo}": r, f"img{lo}": im})
            print(f"| {os.path.basename(d)} | {row['seeds']} | " + (" / ".join(f"{v:.2f}" for v in gs) if lo == 0.15 else "") +
                  f" | {lo:g}–0.8 | {g:.2f} | {c:.2f} | {r:.2f} | {im:.2f} |", flush=True)
        rows.append(row)
    keys = ["g2", "g4", "g8", "g16", "g32"]
    print("\ngeometric angle against the wedge width (slices over 180 deg), mean ± SD over the heaps\n")
    print("| seeds | heaps | " + " | ".join(k[1:] + " slices" for k in keys) + " |")
    print("|---|---|" + "---|" * len(keys))
    groups = sorted({r["seeds"] for r in rows}) + ["all"]
    for n in groups:
        sel = [r for r in rows if n == "all" or r["seeds"] == n]
        print(f"| {n} | {len(sel)} | " + " | ".join(msd([r[k] for r in sel]) for k in keys) + " |")
    print("\nthe steps, mean ± SD over the heaps (deg)\n")
    print("| seeds | heaps | window | geometric | column rule | row rule | image | column − geometric | row − column | image − row | image − geometric |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for n in groups:
        sel = [r for r in rows if n == "all" or r["seeds"] == n]
        for lo in (0.15, 0.25):
            col = lambda k: [r[f"{k}{lo}"] for r in sel]
            dif = lambda k1, k2: [r[f"{k1}{lo}"] - r[f"{k2}{lo}"] for r in sel]
            print(f"| {n} | {len(sel)} | {lo:g}–0.8 | {msd(col('geo'))} | {msd(col('col'))} | {msd(col('row'))} | "
                  f"{msd(col('img'))} | {msd(dif('col', 'geo'))} | {msd(dif('row', 'col'))} | {msd(dif('img', 'row'))} | "
                  f"{msd(dif('img', 'geo'))} |")


def cmd_slabs(a):
    print("| heap | slab | rendered slab, image rule | row rule (computed) | column rule (computed) | geometric |")
    print("|---|---|---|---|---|---|")
    for d, res in heap_dirs(a.dirs):
        sp = load_state(os.path.join(d, "final_state.csv"))
        g = geometric(sp)["mean_deg"]
        for w in a.slab_mm:
            ims = []
            for k in range(8):
                phi = k * math.pi / 8
                f = view_frame(sp, phi)
                keep = [s for s, t in zip(sp, f) if abs(t[1]) <= w * 1e-3]
                ims.append(image(a.repose, keep, ppm=8, azimuths=[math.degrees(phi)])["mean_deg"])
            col, row = decompose(sp, slab=w * 1e-3)
            print(f"| {os.path.basename(d)} | ±{w:g} mm | {statistics.fmean(ims):.2f} | {row:.2f} | {col:.2f} | {g:.2f} |",
                  flush=True)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("command", choices=["cones", "mounds", "heaps", "decompose", "slabs", "check"])
    p.add_argument("dirs", nargs="*", help="simulation output folders (result.json, final_state.csv)")
    p.add_argument("--repose", default=os.path.join(os.path.dirname(__file__), "..", "build", "tools", "repose"))
    p.add_argument("--angle", type=float, default=20.0, help="mounds: the true flank angle [deg]")
    p.add_argument("--slab-mm", type=float, nargs="+", default=[2.5, 5, 10], help="slabs: half-widths [mm]")
    a = p.parse_args()
    globals()["cmd_" + a.command](a)


if __name__ == "__main__":
    main()
