"""Writes BENCHMARKS.md and docs/bench.png from the JSON lines of `phong-lab bench`."""
import datetime
import json
import os
import platform
import sys

rows = [json.loads(line) for line in open(sys.argv[1]) if line.strip()]
command = sys.argv[2] if len(sys.argv) > 2 else "benches/run.sh"


def find(material, bodies, shading="phong", lights=1, texture=None, kind="point", lighting=True, compare=False):
    for row in rows:
        if (
            row.get("compare", False) == compare and
            (row["material"], row["bodies"], row["lights"]) == (material, bodies, lights)
            and (material == "standard" or row["shading"] == shading)
            and row.get("texture") == texture
            and row.get("light_kind", "point") == kind
            and row.get("lighting", True) == lighting
        ):
            return row
    return None


def cpu():
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"


adapter = rows[0]["adapter"] if rows else "unknown"
size = f'{rows[0]["width"]}×{rows[0]["height"]}' if rows else "?"
lines = [
    "# Benchmarks",
    "",
    f"Stress scene: N UV spheres (16×8) sharing one mesh and one material in a square grid, "
    f"K point lights in front, the same camera for both materials (no MSAA, no tone mapping), "
    f"{size}, {rows[0]['frames'] if rows else '?'} timed frames after the warm-up, each frame "
    f"waited for on the GPU. Median (p95) milliseconds per frame.",
    "",
    f"- machine: {cpu()}, {os.cpu_count()} cores; adapter: {adapter}",
    f"- date: {datetime.date.today().isoformat()}",
    f"- command: `{command}` (each row is `phong-lab bench --bodies N --material M ...`)",
    "",
    "## PhongMaterial against StandardMaterial, one light",
    "",
    "| bodies | PhongMaterial | StandardMaterial + PointLight | ratio |",
    "| --- | --- | --- | --- |",
]
for bodies in (1, 100, 2500, 10000):
    p, s = find("phong", bodies), find("standard", bodies)
    if p and s:
        lines.append(
            f'| {bodies:,} | {p["median_frame_ms"]:.1f} ({p["p95_frame_ms"]:.1f}) | '
            f'{s["median_frame_ms"]:.1f} ({s["p95_frame_ms"]:.1f}) | '
            f'{p["median_frame_ms"] / s["median_frame_ms"]:.2f} |'
        )
lines += [
    "",
    "## PhongMaterial against the floor, one light",
    "",
    "The floor is `--material unlit`: the same mesh path (one mesh, the same grid and camera) with",
    "a material that does no work, the position only and one constant colour. No material can go",
    "below it here; Phong ÷ floor is what the formula costs on top of drawing the spheres at all.",
    "",
    "| bodies | PhongMaterial | floor | Phong ÷ floor | StandardMaterial ÷ floor |",
    "| --- | --- | --- | --- | --- |",
]
for bodies in (1, 100, 2500, 10000):
    p, f, s = find("phong", bodies), find("unlit", bodies), find("standard", bodies)
    if p and f and s:
        lines.append(
            f'| {bodies:,} | {p["median_frame_ms"]:.1f} | {f["median_frame_ms"]:.1f} | '
            f'{p["median_frame_ms"] / f["median_frame_ms"]:.2f} | '
            f'{s["median_frame_ms"] / f["median_frame_ms"]:.2f} |'
        )
p, f, s = find("phong", 10000), find("unlit", 10000), find("standard", 10000)
if p and f and s:
    lines += [
        "",
        f'At N = 10,000 the floor itself takes {f["median_frame_ms"] / s["median_frame_ms"]:.2f} × '
        "StandardMaterial's time: most of a frame there is Bevy's mesh path on lavapipe (the "
        "per-object work every material shares), not the material, so Phong ÷ Standard cannot "
        f'go below that bound; Phong is {p["median_frame_ms"] / f["median_frame_ms"]:.2f} × the floor.',
    ]
lines += [
    "",
    "## Textured PhongMaterial, 100 bodies (the 256 × 256 checker)",
    "",
    "| texture | PhongMaterial | ÷ untextured | ÷ nearest |",
    "| --- | --- | --- | --- |",
]
phong_100 = find("phong", 100)
nearest = find("phong", 100, texture="checker (nearest)")
for label, texture in (
    ("none", None),
    ("nearest", "checker (nearest)"),
    ("linear", "checker (linear)"),
    ("mipmap", "checker (mipmap)"),
):
    r = find("phong", 100, texture=texture)
    if r and phong_100 and nearest:
        lines.append(
            f'| {label} | {r["median_frame_ms"]:.1f} ({r["p95_frame_ms"]:.1f}) | '
            f'{r["median_frame_ms"] / phong_100["median_frame_ms"]:.2f} | '
            f'{r["median_frame_ms"] / nearest["median_frame_ms"]:.2f} |'
        )
lines += [
    "",
    "## What reading the texture costs by itself, 100 bodies",
    "",
    "The same spheres with the lighting off (`--no-lighting`: PhongMaterial's pixel is C, the",
    "texel times the colour, and no formula): what each filter's read costs on this adapter with",
    "nothing beside it. The extra time of `mipmap` over `nearest` here is lavapipe's trilinear",
    "sampling (two levels, eight texels, the level of detail from the pixel's quad), which any",
    "material that filters this way pays; compare it with the extra time of the lit rows above.",
    "",
    "| texture | unlit PhongMaterial | ÷ nearest | − nearest (ms) | lit − nearest (ms) |",
    "| --- | --- | --- | --- | --- |",
]
unlit_nearest = find("phong", 100, texture="checker (nearest)", lighting=False)
for label, texture in (
    ("none", None),
    ("nearest", "checker (nearest)"),
    ("linear", "checker (linear)"),
    ("mipmap", "checker (mipmap)"),
):
    r = find("phong", 100, texture=texture, lighting=False)
    lit = find("phong", 100, texture=texture)
    if r and lit and unlit_nearest and nearest:
        lines.append(
            f'| {label} | {r["median_frame_ms"]:.1f} ({r["p95_frame_ms"]:.1f}) | '
            f'{r["median_frame_ms"] / unlit_nearest["median_frame_ms"]:.2f} | '
            f'{r["median_frame_ms"] - unlit_nearest["median_frame_ms"]:+.1f} | '
            f'{lit["median_frame_ms"] - nearest["median_frame_ms"]:+.1f} |'
        )
lines += ["", "## Shading modes, 100 bodies", "", "| shading | PhongMaterial | ratio to Phong shading |", "| --- | --- | --- |"]
phong100 = find("phong", 100)
for shading in ("flat", "gouraud", "phong"):
    r = find("phong", 100, shading)
    if r and phong100:
        lines.append(
            f'| {shading} | {r["median_frame_ms"]:.1f} ({r["p95_frame_ms"]:.1f}) | '
            f'{r["median_frame_ms"] / phong100["median_frame_ms"]:.2f} |'
        )
split = find("phong", 100, compare=True)
if split and phong100:
    lines += [
        "",
        "## The three shading modes side by side (F5, `--compare`), 100 bodies",
        "",
        "The same frame split into flat | Gouraud | Phong views, each a third of the image, one",
        "camera per view (every mesh is drawn three times, each view's pixels a third as many).",
        "",
        "| views | PhongMaterial | ratio to one view |",
        "| --- | --- | --- |",
        f'| one (Phong shading) | {phong100["median_frame_ms"]:.1f} ({phong100["p95_frame_ms"]:.1f}) | 1.00 |',
        f'| three side by side | {split["median_frame_ms"]:.1f} ({split["p95_frame_ms"]:.1f}) | '
        f'{split["median_frame_ms"] / phong100["median_frame_ms"]:.2f} |',
    ]
lines += [
    "",
    "## Lights, 100 bodies",
    "",
    "| lights | PhongMaterial | ratio to 1 light | StandardMaterial | Phong / Standard |",
    "| --- | --- | --- | --- | --- |",
]
for lights in (1, 4, 8):
    p, s = find("phong", 100, lights=lights), find("standard", 100, lights=lights)
    if p and s and phong100:
        lines.append(
            f'| {lights} | {p["median_frame_ms"]:.1f} | {p["median_frame_ms"] / phong100["median_frame_ms"]:.2f} | '
            f'{s["median_frame_ms"]:.1f} | {p["median_frame_ms"] / s["median_frame_ms"]:.2f} |'
        )
lines += [
    "",
    "## Light kinds, 100 bodies, one light",
    "",
    "A directional light (`L = −D`, no `1/d`) and a spot (a point light times its cone factor,",
    "25° / 35°) against the point light; StandardMaterial with Bevy's DirectionalLight and",
    "SpotLight, no shadows.",
    "",
    "| kind | PhongMaterial | ÷ point | StandardMaterial | Phong / Standard |",
    "| --- | --- | --- | --- | --- |",
]
for kind in ("point", "directional", "spot"):
    p, s = find("phong", 100, kind=kind), find("standard", 100, kind=kind)
    if p and s and phong100:
        lines.append(
            f'| {kind} | {p["median_frame_ms"]:.1f} ({p["p95_frame_ms"]:.1f}) | '
            f'{p["median_frame_ms"] / phong100["median_frame_ms"]:.2f} | '
            f'{s["median_frame_ms"]:.1f} | {p["median_frame_ms"] / s["median_frame_ms"]:.2f} |'
        )
lines += ["", "![frame time against N, log-log](docs/bench.png)", ""]
open("BENCHMARKS.md", "w").write("\n".join(lines))

try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    print("matplotlib is missing: BENCHMARKS.md written, docs/bench.png not", file=sys.stderr)
    sys.exit(0)
fig, ax = plt.subplots(figsize=(6, 4), dpi=100)
for material, label in (
    ("phong", "PhongMaterial"),
    ("standard", "StandardMaterial + PointLight"),
    ("unlit", "floor (a material that does no work)"),
):
    points = [(b, find(material, b)) for b in (1, 100, 2500, 10000)]
    points = [(b, r["median_frame_ms"]) for b, r in points if r]
    ax.plot([b for b, _ in points], [t for _, t in points], marker="o", label=label)
ax.set_xscale("log")
ax.set_yscale("log")
ax.set_xlabel("spheres (16×8 UV, one mesh, one material)")
ax.set_ylabel("median frame time (ms)")
ax.set_title(f"{size}, one light, {adapter}", fontsize=9)
ax.grid(True, which="both", alpha=0.3)
ax.legend()
fig.tight_layout()
fig.savefig("docs/bench.png")
print("BENCHMARKS.md and docs/bench.png written", file=sys.stderr)
