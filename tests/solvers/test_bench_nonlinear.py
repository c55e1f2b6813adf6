"""benchmarks/bench_nonlinear.py runs in its --quick size, and its numbers make sense.

The quick run (0.3 s) meets no contact; it checks the script end to end and the accuracy ordering:
the exact engine against the rtol 1e-12 Radau reference is at that reference's own error (~1e-12 of
the peak, rtol 1e-12 over ~100 steps), Radau at rtol 1e-8 is at ~1e-8 x the steps within a decay time.
"""

import importlib.util
from pathlib import Path

BENCH = Path(__file__).resolve().parents[2] / "benchmarks" / "bench_nonlinear.py"


def test_quick_benchmark_runs(capsys):
    spec = importlib.util.spec_from_file_location("bench_nonlinear", BENCH)
    bench = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(bench)
    out = bench.main(["--quick"])
    text = capsys.readouterr().out
    assert "ratios measured in this run" in text and "input_output_response" in text
    assert out["exact"] > 0 and out["radau"] > 0 and out["iosys"] > 0
    assert out["error_exact"] <= 1e-10  # the reference's own error, with margin
    assert out["error_exact"] <= out["error_radau"]  # equal or better accuracy
