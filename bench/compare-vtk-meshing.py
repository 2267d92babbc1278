#!/usr/bin/python3
"""Marching cubes of one label file, VTK against Osteon, side by side in one run.

    bench/compare-vtk-meshing.py [LABELS.seg.nrrd] [--threads 2] [--repeats 15]

Without a file it writes the default knee phantom's truth labels (osteon
phantom) to a temporary folder. VTK: vtkDiscreteFlyingEdges3D per label, on the
label's box with a one-voxel margin (cropped beforehand, untimed), its SMP
backend on --threads threads. Osteon: build/bench/mesh_bench on the same file
(meshLabels: the boxes, then each label on its own, labels over --threads
workers). They take turns, --rounds times --repeats runs each (this machine's
speed drifts from minute to minute); each reports the median of all its runs and
its triangle count; the ratio printed is VTK's time over Osteon's (above 1:
Osteon is faster).

Needs python3-vtk9 and python3-numpy (Debian, for /usr/bin/python3; only for this script: VTK is kept out of the build
and the tests) and a Release build in build/.
"""
import argparse
import gzip
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time

try:
    import numpy as np
except ImportError:
    sys.exit("compare-vtk-meshing: numpy is missing: apt-get install python3-vtk9 python3-numpy")

try:
    from vtkmodules.vtkCommonCore import vtkSMPTools
    from vtkmodules.vtkCommonDataModel import vtkImageData
    from vtkmodules.vtkFiltersGeneral import vtkDiscreteFlyingEdges3D
    from vtkmodules.util.numpy_support import numpy_to_vtk
except ImportError:
    sys.exit("compare-vtk-meshing: VTK's Python module is missing: apt-get install python3-vtk9 python3-numpy")

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def read_nrrd_labels(path):
    """A 3-D uint8 NRRD (raw or gzip, as Osteon and 3D Slicer write them) as a z, y, x array."""
    with open(path, "rb") as f:
        data = f.read()
    end = data.find(b"\n\n")
    if not data.startswith(b"NRRD") or end < 0:
        sys.exit(f"compare-vtk-meshing: {path}: not a NRRD file")
    fields = {}
    for line in data[:end].decode("latin-1").splitlines()[1:]:
        if line.startswith("#") or ":" not in line:
            continue
        key, value = line.split(":", 1)
        fields[key.strip().lower()] = value.lstrip("=").strip()
    sizes = [int(s) for s in fields["sizes"].split()]
    if len(sizes) != 3 or fields.get("type") not in ("uchar", "unsigned char", "uint8", "uint8_t"):
        sys.exit(f"compare-vtk-meshing: {path}: expected a 3-D unsigned char label volume")
    payload = data[end + 2:]
    if fields.get("encoding") in ("gzip", "gz"):
        payload = gzip.decompress(payload)
    elif fields.get("encoding") != "raw":
        sys.exit(f"compare-vtk-meshing: {path}: encoding {fields.get('encoding')} is not raw or gzip")
    return np.frombuffer(payload, dtype=np.uint8, count=sizes[0] * sizes[1] * sizes[2]).reshape(sizes[::-1])


def cropped_label_images(labels):
    """Per label value: its box with one voxel of margin, as vtkImageData (0 outside the volume)."""
    images = []
    for value in np.unique(labels):
        if value == 0:
            continue
        zs, ys, xs = np.nonzero(labels == value)
        lo = [zs.min(), ys.min(), xs.min()]
        hi = [zs.max(), ys.max(), xs.max()]
        box = np.zeros([h - l + 3 for l, h in zip(lo, hi)], dtype=np.uint8)
        box[1:-1, 1:-1, 1:-1] = labels[lo[0]:hi[0] + 1, lo[1]:hi[1] + 1, lo[2]:hi[2] + 1]
        image = vtkImageData()
        image.SetDimensions(box.shape[2], box.shape[1], box.shape[0])
        array = numpy_to_vtk(box.ravel(), deep=True)
        image.GetPointData().SetScalars(array)
        images.append((int(value), image))
    return images


def time_vtk(images, repeats):
    """Every run's time in ms and the triangle count."""
    filters = []
    for value, image in images:
        f = vtkDiscreteFlyingEdges3D()
        f.SetInputData(image)
        f.SetValue(0, value)
        f.ComputeNormalsOff()
        f.ComputeGradientsOff()
        f.ComputeScalarsOff()
        filters.append(f)
    times, triangles = [], 0
    for _ in range(repeats):
        start = time.perf_counter()
        for f in filters:
            f.Modified()
            f.Update()
        times.append(time.perf_counter() - start)
        triangles = sum(f.GetOutput().GetNumberOfPolys() for f in filters)
    return [t * 1000 for t in times], triangles


def time_osteon(labels_path, threads, repeats, benchmark="mesh label file"):
    bench = os.path.join(ROOT, "build", "bench", "mesh_bench")
    if not os.access(bench, os.X_OK):
        sys.exit(f"compare-vtk-meshing: {bench} is missing: run scripts/build.sh first")
    with tempfile.NamedTemporaryFile(suffix=".json") as out:
        subprocess.run([bench, f"--labels={labels_path}", f"--benchmark_filter=^{benchmark}/threads/{threads}/",
                        f"--benchmark_repetitions={repeats}",
                        f"--benchmark_out={out.name}", "--benchmark_out_format=json"],
                       check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        report = json.load(open(out.name))
    runs = [b for b in report["benchmarks"] if b.get("run_type") == "iteration"]
    if not runs:
        sys.exit(f"compare-vtk-meshing: {bench} ran no '{benchmark}' benchmark for {threads} threads")
    return [b["real_time"] for b in runs], int(runs[0].get("triangles", 0))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("labels", nargs="?", help="a .seg.nrrd / .nrrd label volume (default: the phantom's truth)")
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--repeats", type=int, default=10)
    parser.add_argument("--rounds", type=int, default=5)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        path = args.labels
        if path is None:
            osteon = os.path.join(ROOT, "build", "app", "osteon")
            subprocess.run([osteon, "phantom", "-o", tmp, "--name", "knee"], check=True, stdout=subprocess.DEVNULL)
            path = os.path.join(tmp, "knee-truth.seg.nrrd")
        labels = read_nrrd_labels(path)
        vtkSMPTools.Initialize(args.threads)
        images = cropped_label_images(labels)
        vtk_runs, osteon_runs = [], []
        for _ in range(args.rounds):
            runs, vtk_triangles = time_vtk(images, args.repeats)
            vtk_runs += runs
            runs, osteon_triangles = time_osteon(path, args.threads, args.repeats)
            osteon_runs += runs
        vtk_ms, osteon_ms = statistics.median(vtk_runs), statistics.median(osteon_runs)
        boxes_ms = statistics.median(time_osteon(path, args.threads, args.repeats, "label boxes of the label file")[0])
    print(f"labels: {path} ({labels.shape[2]}x{labels.shape[1]}x{labels.shape[0]}, {len(images)} labels), "
          f"{args.threads} threads, median of {args.rounds} x {args.repeats} runs each, taking turns")
    print(f"VTK {vtkSMPTools.GetBackend()} vtkDiscreteFlyingEdges3D: {vtk_ms:7.2f} ms, {vtk_triangles} triangles")
    print(f"Osteon meshLabels:                      {osteon_ms:7.2f} ms, {osteon_triangles} triangles")
    print(f"ratio VTK / Osteon: {vtk_ms / osteon_ms:.2f}")
    print(f"(the labels' boxes, found beforehand on both sides and in neither time: Osteon's pass {boxes_ms:.2f} ms)")


if __name__ == "__main__":
    main()
