"""ptbench: what every part of the benchmark uses (paths, logging, JSON-safe values, names)."""
import hashlib
import json
import math
import os

HERE = os.path.dirname(os.path.abspath(__file__))  # Testing/Benchmark
REPO = os.path.dirname(os.path.dirname(HERE))


def log(msg):
    """One line of the run's log on stdout, flushed (the driver follows workers meanwhile)."""
    print(msg, flush=True)


def clean(value):
    """JSON-safe: NaN/inf -> None."""
    if isinstance(value, float) and (math.isnan(value) or math.isinf(value)):
        return None
    if isinstance(value, dict):
        return {k: clean(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [clean(v) for v in value]
    return value


def human(n):
    """A count of tetrahedra as scene names and tables say it: 10k, 1.0M."""
    return "%.0fk" % (n / 1e3) if n < 1e6 else "%.1fM" % (n / 1e6)


def percentile(values, q):
    """numpy's q-th percentile of values; NaN for none."""
    import numpy as np
    return float(np.percentile(values, q)) if len(values) else float("nan")


def sha(*parts):
    """16 hex digits of SHA-1 over the parts (JSON, keys sorted; bytes as they are): cache keys."""
    h = hashlib.sha1()
    for p in parts:
        h.update(json.dumps(p, sort_keys=True).encode() if not isinstance(p, bytes) else p)
    return h.hexdigest()[:16]
