#!/usr/bin/env python3
"""The README's measured-BTF figures table, from bendrt_bench's JSON output.

    bench/btf_figures.py BENCH.json README.md   splices the table between the btf-figures markers
    bench/btf_figures.py --benchmarks           the benchmarks it reads, one per line
    bench/btf_figures.py --labels               the table's row labels, one per line

scripts/readme-tables.sh --bench runs the benchmarks and this script; a test
(Docs.BtfFiguresComeFromBenchmarksThatExist) checks that every benchmark named here exists and
that the README's rows are these rows. Timings are not checked by a test: they live in the
benchmark, and this table is what its last run printed.
"""
import json
import os
import sys

# Benchmark names as bendrt_bench --benchmark_list_tests prints them.
INFO = "BM_BtfInfoProcess/iterations:5/manual_time"
LOAD = "BM_BtfLoad/iterations:1/real_time"
NUMPY = "BM_NumpyPeer/iterations:3/manual_time"
NUMPY_EDIT = "BM_NumpyEditPeer/iterations:3/manual_time"
EVAL = ["BM_BtfEval/lights:1", "BM_BtfEval/lights:2", "BM_BtfEval/lights:8"]
SPHERES_DIFFUSE = "BM_BtfSphereRender/material:0/iterations:1/real_time"
SPHERES_BTF = "BM_BtfSphereRender/material:2/iterations:1/real_time"
EDIT = ["BM_BtfEditProcess/basis:0/iterations:2/manual_time", "BM_BtfEditProcess/basis:6/iterations:2/manual_time"]
BEND = "BM_Bend/db:6/planes:228/iterations:1/real_time"
BEND_PORTABLE = "BM_BendPortable/planes:228/iterations:1/real_time"
BENCHMARKS = [INFO, LOAD, NUMPY, NUMPY_EDIT, *EVAL, SPHERES_DIFFUSE, SPHERES_BTF, *EDIT, BEND, BEND_PORTABLE]

LABELS = [
    "`bendrt btf info` (whole process)",
    "load (`DfmfBtf::Load`)",
    "evaluation, random texels and directions",
    "two spheres, 640×360, 16 spp",
    "`bendrt btf edit … bend` end to end, Fourier / db6",
    "`bend` db6 on 228 planes of 400²",
]

UNIT = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}


def rows(results):
    def run(name):
        if name not in results:
            sys.exit(f"btf_figures: {name} is not in the benchmark output")
        return results[name]

    def seconds(name):
        r = run(name)
        return r["real_time"] * UNIT[r["time_unit"]]

    load = run(LOAD)
    evals = [run(n)["evals/s"] / 1e6 for n in EVAL]
    kernels = run(EVAL[0]).get("label", "")
    diffuse, btf = seconds(SPHERES_DIFFUSE), seconds(SPHERES_BTF)
    cells = [
        (f"{seconds(INFO) * 1e3:.0f} ms", "≤ 50 ms"),
        (f"{seconds(LOAD):.2f} s (the factors copied, channels interleaved), resident "
         f"{load['resident_over_file']:.2f}× the file after"
         + (f", peak {load['peak_over_file']:.2f}× during" if "peak_over_file" in load else ""),
         f"numpy `fromfile` + `astype(float32)`: {seconds(NUMPY):.2f} s; peak ≤ 1.3×"),
        (" / ".join(f"{e:.2f}" for e in evals) + " M/s per core at 1 / 2 / 8 lights per shading point"
         + (f" ({kernels} kernels)" if kernels else ""), "≥ 2 M/s"),
        (f"{btf / diffuse:.2f}× the time with `diffuse` ({btf:.2f} s / {diffuse:.2f} s; equal ray counts)", "≤ 1.5×"),
        (" / ".join(f"{seconds(n):.2f} s" for n in EDIT),
         f"numpy read + convert + convert back + write: {seconds(NUMPY_EDIT):.2f} s; ≤ 1.2× of it"),
        (f"{seconds(BEND):.2f} s ({run(BEND).get('label', '?')} kernels; portable ones {seconds(BEND_PORTABLE):.2f} s)",
         "≤ 0.4 s"),
    ]
    return ["| | bendrt | peer / target |", "|---|---|---|"] + [
        f"| {label} | {a} | {b} |" for label, (a, b) in zip(LABELS, cells)]


def main():
    if sys.argv[1:] == ["--benchmarks"]:
        print("\n".join(BENCHMARKS))
        return
    if sys.argv[1:] == ["--labels"]:
        print("\n".join(LABELS))
        return
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    out = json.load(open(sys.argv[1]))
    # With --benchmark_repetitions, each benchmark's median (run_name is then the plain name);
    # else its one run. A single run of a process-level timing varies by ~10%.
    results = {b["name"]: b for b in out["benchmarks"] if b.get("run_type", "iteration") == "iteration"}
    for b in out["benchmarks"]:
        if b.get("run_type") == "aggregate" and b.get("aggregate_name") == "median":
            results[b["run_name"]] = b
    ctx = out.get("context", {})
    table = rows(results)
    table.insert(0, f"Measured {ctx.get('date', '?')[:10]} on {ctx.get('num_cpus', '?')} CPUs "
                    f"({ctx.get('mhz_per_cpu', '?')} MHz):")
    table.insert(1, "")
    readme = sys.argv[2]
    text = open(readme).read()
    begin = text.index("<!-- btf-figures:begin")
    i = text.index("\n", begin) + 1
    j = text.index("<!-- btf-figures:end -->")
    text = text[:i] + "\n".join(table) + "\n" + text[j:]
    open(readme + ".tmp", "w").write(text)
    os.replace(readme + ".tmp", readme)
    print(f"btf_figures: {len(LABELS)} rows written to {readme}")


if __name__ == "__main__":
    main()
