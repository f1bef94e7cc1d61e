"""Markdown tables from the benchmark JSON files, for docs/benchmark.md.

    python -m molstyle.bench.markdown bench/results/fps.json bench/results/peers.json ...
"""
import json
import sys
from pathlib import Path


def fps_table(result: dict) -> str:
    rows = ["| molecule | atoms | style | frames | FPS median | FPS mean | FPS q1–q3 | min–max "
            "| × frame time of `default` | mean FPS vs `default` |",
            "|---|---:|---|---:|---:|---:|---:|---:|---:|---:|"]
    for c in result["cases"]:
        f = c["fps"]
        rows.append(f"| {c['molecule']} | {c['atoms']} | {c['style']} | {c['frames']} | {f['median']:.2f} "
                    f"| {f['mean']:.2f} | {f['q1']:.2f}–{f['q3']:.2f} | {f['min']:.2f}–{f['max']:.2f} "
                    f"| {c['ratio_to_reference']:.2f} | {100 * (c['fps_mean_ratio'] - 1):+.0f} % |")
    for e in result.get("errors", []):
        rows.append(f"| {e['molecule']} | | {e['style']} | failed: {e['error']} | | | | | | |")
    return "\n".join(rows)


def style_summary(result: dict) -> str:
    """Per style: the median over molecules of the per-molecule frame-time ratio."""
    import statistics
    styles = list(dict.fromkeys(c["style"] for c in result["cases"]))
    rows = ["| style | × `default` frame time, per molecule | median over molecules |",
            "|---|---|---:|"]
    for style in styles:
        cases = [c for c in result["cases"] if c["style"] == style]
        each = ", ".join(f"{c['molecule']} {c['ratio_to_reference']:.2f}" for c in cases)
        rows.append(f"| {style} | {each} | {statistics.median(c['ratio_to_reference'] for c in cases):.2f} |")
    return "\n".join(rows)


def peers_table(result: dict) -> str:
    rows = ["| representation | SSAO | molstyle ms (median, q1–q3) | VTK ms (median, q1–q3) "
            "| ours / VTK | coverage ours / VTK |", "|---|---|---:|---:|---:|---:|"]
    for p in result["pairings"]:
        m, v = p["molstyle_ms"], p["vtk_ms"]
        rows.append(f"| {p['representation']} | {'yes' if p['ssao'] else 'no'} "
                    f"| {m['median']:.0f} ({m['q1']:.0f}–{m['q3']:.0f}) | {v['median']:.0f} ({v['q1']:.0f}–{v['q3']:.0f}) "
                    f"| {p['ratio_molstyle_to_vtk']:.2f} | {p['coverage']['molstyle']:.3f} / {p['coverage']['vtk']:.3f} |")
    return "\n".join(rows)


def scaling_table(result: dict) -> str:
    rows = ["| geometry | atoms | frames | ms/frame median (q1–q3) | FPS | renderer setup s |",
            "|---|---:|---:|---:|---:|---:|"]
    for c in result["cases"]:
        f = c["frame_ms"]
        rows.append(f"| {c['geometry']} | {c['atoms']} | {c['frames']} | {f['median']:.0f} ({f['q1']:.0f}–{f['q3']:.0f}) "
                    f"| {c['fps_median']:.2f} | {c['setup_s']:.1f} |")
    for s in result.get("skipped", []):
        rows.append(f"| {s['geometry']} | {s['atoms']} | skipped: {s['why']} | | | |")
    return "\n".join(rows)


def main(argv=None) -> int:
    for path in (argv or sys.argv[1:]):
        result = json.loads(Path(path).read_text())
        kind = result.get("benchmark")
        print(f"<!-- {path} -->")
        if kind == "fps":
            print(style_summary(result) + "\n\n" + fps_table(result))
        elif kind == "peers":
            print(peers_table(result))
        elif kind == "scaling":
            print(scaling_table(result))
        print()
    return 0


if __name__ == "__main__":
    sys.exit(main())
