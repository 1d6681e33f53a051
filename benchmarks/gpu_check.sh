#!/usr/bin/env bash
# GPU check of the SPH solver (issue 5): run on a machine with an NVIDIA GPU, from the repository root.
# Installs the package, runs the SPH tests on CUDA and the throughput benchmark with arch=cuda,
# and writes everything to $OUT (default ./gpu_out). Not run on the 2-core CPU machine.
set -euo pipefail
OUT="${OUT:-$PWD/gpu_out}"
mkdir -p "$OUT"
PY="${PY:-.venv/bin/python}"
if [ ! -x "$PY" ]; then
  python3 -m venv .venv && PY=.venv/bin/python
  "$PY" -m pip install -q -e . pytest
fi
nvidia-smi > "$OUT/nvidia-smi.txt" 2>&1 || true
"$PY" - <<'PY' > "$OUT/cuda_visible.txt" 2>&1 || true
from hyparshield.fluid.sph.solver import _ti
print("cuda available:", _ti.cuda_available())
PY
# the GPU-parametrised tests (ti.init is per process: this run initialises Taichi on CUDA); test_probes.py holds
# the device MLS fit against the numpy one (0.17.3)
HYPARSHIELD_TEST_SPH_ARCH=cuda timeout 600 "$PY" -m pytest tests/test_sph.py tests/test_probes.py -q -rs \
  > "$OUT/pytest_cuda.txt" 2>&1 || echo "pytest exit $?" >> "$OUT/pytest_cuda.txt"
# throughput: 1.5e5 particles (the CPU benchmark's size), then 1.04e6 and 7.7e6 (a fluid cube of
# 96 and 192 particles a side; a GPU needs millions of particles to fill)
for n in 48 96 192; do
  timeout 300 "$PY" benchmarks/bench_sph.py throughput --arch cuda --n-side "$n" --steps 200 \
    >> "$OUT/throughput_cuda.jsonl" 2>&1 || echo "throughput n_side=$n exit $?" >> "$OUT/throughput_cuda.jsonl"
done
cat "$OUT/throughput_cuda.jsonl"
# the SPHERIC dam break (issue 37): the case of DualSPHysics' published GPU figures, 1.14 M particles at dp = 0.01 m
timeout 300 "$PY" benchmarks/bench_dambreak.py --arch cuda --dp 0.01 --steps 500 \
  > "$OUT/dambreak_cuda.jsonl" 2>&1 || echo "dambreak exit $?" >> "$OUT/dambreak_cuda.jsonl"
cat "$OUT/dambreak_cuda.jsonl"
# the wave flume (issue 18): generated waves at 10 particles per wave height, the compact case C
timeout 420 "$PY" benchmarks/bench_flume.py generate --case C --per-h 10 --arch cuda --out "$OUT/flume" \
  > "$OUT/flume_generate_cuda.txt" 2>&1 || echo "flume generate exit $?" >> "$OUT/flume_generate_cuda.txt"
cat "$OUT/flume_generate_cuda.txt"
