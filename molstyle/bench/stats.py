"""Summaries of frame-time samples: FPS median, mean, quartiles, extremes; ratios."""
import statistics
from typing import Dict, Sequence

import numpy as np

from molstyle.bench.sampler import StyleSamples, round_ratios


def spread(values: Sequence[float]) -> Dict[str, float]:
    """median, mean, q1, q3, min, max of a non-empty sample."""
    data = np.asarray(values, np.float64)
    q1, median, q3 = np.percentile(data, [25, 50, 75])
    return {"median": float(median), "mean": float(data.mean()), "q1": float(q1),
            "q3": float(q3), "min": float(data.min()), "max": float(data.max())}


def fps_spread(frame_ms: Sequence[float]) -> Dict[str, float]:
    """The same statistics on frames per second (so the mean is the mean FPS)."""
    return spread([1000.0 / ms for ms in frame_ms])


def summarize(samples: StyleSamples, reference: StyleSamples) -> Dict[str, object]:
    """One (molecule, style) case as the JSON reports it."""
    fps = fps_spread(samples.frame_ms)
    ratios = round_ratios(samples, reference)
    reference_fps = statistics.fmean(1000.0 / ms for ms in reference.frame_ms)
    return {
        "frames": len(samples.frame_ms),
        "fps": fps,
        "frame_ms": spread(samples.frame_ms),
        # median over rounds of (this style's frame time / the reference's, same view)
        "ratio_to_reference": float(np.median(ratios)),
        # mean FPS relative to the reference's, as the reference app reported it
        "fps_mean_ratio": fps["mean"] / reference_fps,
        "frame_ms_samples": [round(ms, 3) for ms in samples.frame_ms],
    }
