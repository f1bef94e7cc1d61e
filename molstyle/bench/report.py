"""The FPS benchmark's outputs: JSON (machine-readable), CSV, a text table, a box plot."""
import csv
import json
from pathlib import Path
from typing import Dict

SUMMARY_FIELDS = ("median", "mean", "q1", "q3", "min", "max")


def write_json(result: Dict, path: Path) -> None:
    Path(path).write_text(json.dumps(result, indent=1) + "\n")


def write_csv(result: Dict, path: Path) -> None:
    cases = result["cases"]
    header = (["molecule", "atoms", "style", "frames"] + [f"fps_{f}" for f in SUMMARY_FIELDS]
              + ["frame_ms_median", "ratio_to_reference", "fps_mean_ratio"])
    with open(path, "w", newline="") as stream:
        writer = csv.writer(stream)
        writer.writerow(header)
        for case in cases:
            row = [case["molecule"], case["atoms"], case["style"], case["frames"]]
            row += [f"{case['fps'][f]:.3f}" for f in SUMMARY_FIELDS]
            row += [f"{case['frame_ms']['median']:.3f}", f"{case['ratio_to_reference']:.4f}",
                    f"{case['fps_mean_ratio']:.4f}"]
            writer.writerow(row)


def variant_lines(times: Dict, reference: str = "frame", width: int = 8):
    """One line per variant of interleaved frame times (ms lists of equal length, the
    same rounds): median ms, FPS, and the median per-round ratio to `reference`."""
    import statistics
    for name, samples in times.items():
        median = statistics.median(samples)
        ratio = statistics.median([a / b for a, b in zip(samples, times[reference])])
        yield (f"  {name:{width}s} {median:6.2f} ms/frame {1000.0 / median:6.1f} FPS  "
               f"x{ratio:.2f} of the {reference}, same rounds")


def table(result: Dict) -> str:
    """A plain-text table: one line per case."""
    lines = [f"renderer: {result['renderer']}; {result['size'][0]}x{result['size'][1]}; "
             f"{result['frames']} frames after {result['warmup']} warm-up; "
             f"ratios against '{result['reference_style']}' in the same run",
             f"{'molecule':12s} {'atoms':>7s} {'style':14s} {'FPS med':>8s} {'mean':>7s} "
             f"{'q1-q3':>13s} {'x frame time':>12s}"]
    for case in result["cases"]:
        fps = case["fps"]
        lines.append(f"{case['molecule']:12s} {case['atoms']:7d} {case['style']:14s} "
                     f"{fps['median']:8.2f} {fps['mean']:7.2f} "
                     f"{fps['q1']:6.2f}-{fps['q3']:<6.2f} {case['ratio_to_reference']:11.2f}x")
    for error in result.get("errors", []):
        lines.append(f"{error['molecule']:12s} {'':7s} {error['style']:14s} FAILED: {error['error']}")
    return "\n".join(lines)


def box_plot(result: Dict, path: Path) -> None:
    """FPS per style, one panel per molecule (each its own scale), box and whiskers."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    molecules = list(dict.fromkeys(c["molecule"] for c in result["cases"]))
    styles = list(dict.fromkeys(c["style"] for c in result["cases"]))
    colors = dict(zip(styles, plt.get_cmap("tab10").colors))
    columns = min(3, max(1, len(molecules)))
    rows = (len(molecules) + columns - 1) // columns
    figure, axes = plt.subplots(rows, columns, figsize=(4.2 * columns, 3.4 * rows), squeeze=False)
    for axis, molecule in zip(axes.flat, molecules):
        cases = [c for c in result["cases"] if c["molecule"] == molecule]
        data = [[1000.0 / ms for ms in c["frame_ms_samples"]] for c in cases]
        boxes = axis.boxplot(data, patch_artist=True, widths=0.6, showfliers=True,
                             medianprops={"color": "black"})
        for patch, case in zip(boxes["boxes"], cases):
            patch.set_facecolor(colors[case["style"]])
            patch.set_alpha(0.75)
        top = max(max(d) for d in data)
        for x, case in enumerate(cases, start=1):  # frame time relative to the reference
            axis.text(x, top * 1.04, f"{case['ratio_to_reference']:.2f}x", ha="center", fontsize=8)
        axis.set_ylim(0, top * 1.15)
        axis.set_xticks(range(1, len(cases) + 1), [c["style"] for c in cases], rotation=20)
        axis.set_title(f"{molecule} ({cases[0]['atoms']} atoms)", fontsize=10)
        axis.set_ylabel("FPS")
        axis.grid(axis="y", alpha=0.3)
    for axis in list(axes.flat)[len(molecules):]:
        axis.axis("off")
    figure.suptitle(f"FPS per style, {result['size'][0]}x{result['size'][1]}, "
                    f"{result['renderer'].split(' / ')[0]}", fontsize=11)
    figure.tight_layout()
    figure.savefig(path, dpi=90)
    plt.close(figure)
