"""Where an SPH step's time goes, instruction by instruction: a sampling profile of the JIT code (issue 37).

    .venv/bin/python benchmarks/bench_sph_perf.py [--case still|tank] [--seconds 10] [--freq 4000] [--threads 2]

Needs Linux ``perf`` and ``gdb`` (Debian: ``apt-get install linux-perf gdb``; not part of the project's setup). The
virtual machines these benchmarks run on expose no hardware counters, but the kernel's ``cpu-clock`` timer
samples work: ``perf record -e cpu-clock`` on a process stepping the case gives where the program counter was.
Taichi's kernels are JIT code without symbols, so ``gdb`` attaches to the same process and disassembles the
hottest pages of it. The innermost loops (a backward jump with no loop inside it) are listed with their share of
all samples and named by what their instructions do:

* the distance test (a mask compare of r² and the 0/1 flags it stores),
* the append (each candidate's index stored, the count advanced by its flag),
* the copy of the partners' data (each pair's position and velocity split into the batch's arrays),
* the physics (arithmetic on 8-lane ``ymm`` registers),
* the write-back of j's shares (a 4-vector added to each partner's accumulator),

and any other hot loop by its length (with ``--show``, or above 2 %, its instructions are printed: on the tank the
largest unnamed one, 3–4 %, is the sort's scatter, which moves each particle's six records to its slot).
``--case still`` steps ``bench_sph.py``'s still water (149,940 particles), ``tank`` the validation tank at dp = 0.1
m (238,286) with the settling ramp's damping. The child takes 15 steps to compile and warm up before the samples
start. Printed: the samples by object (the JIT code, the kernel, Python, libc, Taichi's library), the named loops,
the hot JIT code outside them, and one JSON line.
"""

import argparse
import collections
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent

CHILD = """
import sys, time
sys.path.insert(0, {here!r})
from hyparshield.fluid.sph.solver import _ti
_ti.ensure_init("cpu", "f32", {threads})
damping, nbins = 0.0, 0
if {case!r} == "still":
    from bench_sph import still_water
    parts, phys = still_water(0.02, "cpu", 48)
else:
    from bench_sph_ab import validation_tank
    parts, phys, nbins, damping = validation_tank(0.1)
from hyparshield.fluid.sph.solver.wcsph import Solver
sol = Solver(parts, phys, nbins)
for _ in range(15):
    sol.step(damping)
print("ready", parts.n, flush=True)
t0 = time.time()
while time.time() - t0 < {limit}:
    sol.step(damping)
"""

ADDR = re.compile(r"0x([0-9a-f]+)")
JUMP = re.compile(r"\sj[a-z]+\s+0x([0-9a-f]+)")


def name_loop(text: list[str]) -> str:
    """What a loop's instructions (gdb's disassembly lines) do, by their signature."""
    body = "\n".join(text)
    if "vcmpltps" in body and "vpmovm2d" in body:
        return "distance test"
    if "vextractps" in body and "$0x7fffffff" in body:
        return "copy of the partners' data"
    if body.count("ymm") >= 40:
        return "physics (8-lane vectors)"
    if "vinsertps" in body and "$0x7fffffff" in body and "vaddps" in body:
        return "write-back of j's shares"
    if len(text) <= 20 and re.search(r"add\s+0x[0-9a-f]+\(%rsp", body) and re.search(r"mov\s+%e\w+,0x[0-9a-f]+\(%rsp",
                                                                                       body):
        return "append"
    return f"other loop ({len(text)} instructions)"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--case", choices=("still", "tank"), default="still")
    ap.add_argument("--seconds", type=float, default=10.0)
    ap.add_argument("--freq", type=int, default=4000, help="samples a second and a core")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--show", action="store_true", help="print every listed loop's instructions (else only the "
                    "unnamed loops above 2 %)")
    a = ap.parse_args()
    for tool in ("perf", "gdb"):
        if shutil.which(tool) is None:
            sys.exit(f"{tool} is not installed (Debian: apt-get install linux-perf gdb)")
    print(f"machine: {os.cpu_count()} cores, load average {os.getloadavg()[0]:.2f}")
    code = CHILD.format(here=str(HERE), threads=a.threads, case=a.case, limit=a.seconds + 120)
    child = subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE, stderr=subprocess.DEVNULL,
                             text=True)
    try:
        line = child.stdout.readline()
        if not line.startswith("ready"):
            sys.exit("the stepping child did not start")
        particles = int(line.split()[1])
        with tempfile.TemporaryDirectory(prefix="hyparshield-perf-") as tmp:
            data = Path(tmp) / "perf.data"
            subprocess.run(["perf", "record", "-q", "-e", "cpu-clock", "-F", str(a.freq), "-p", str(child.pid),
                            "-o", str(data), "--", "sleep", str(a.seconds)], check=True, capture_output=True)
            script = subprocess.run(["perf", "script", "-i", str(data), "-F", "ip,dso"], check=True,
                                    capture_output=True, text=True).stdout
        by_dso: collections.Counter = collections.Counter()
        jit: collections.Counter = collections.Counter()
        for row in script.splitlines():
            parts = row.split(None, 1)
            if len(parts) < 2:
                continue
            dso = parts[1].strip("() ")
            jitted = dso.startswith("[JIT]") or dso == "[unknown]" or re.fullmatch(r"/tmp/perf-\d+\.map", dso)
            dso = "JIT code" if jitted else Path(dso).name
            by_dso[dso] += 1
            if dso == "JIT code":
                jit[int(parts[0], 16)] += 1
        total = sum(by_dso.values())
        pages: collections.Counter = collections.Counter()
        for adr, n in jit.items():
            pages[adr >> 12] += n
        hot, covered = [], 0
        for page, n in pages.most_common():  # the hottest pages, to 90 % of the JIT samples
            hot.append(page)
            covered += n
            if covered >= 0.9 * sum(jit.values()) or len(hot) >= 24:
                break
        lines: dict[int, str] = {}
        for page in sorted(hot):
            if page in {adr >> 12 for adr in lines}:
                continue
            out = subprocess.run(["gdb", "-p", str(child.pid), "-batch", "-ex", f"x/1400i {page << 12:#x}"],
                                 capture_output=True, text=True, timeout=120).stdout
            for ln in out.splitlines():
                m = ADDR.search(ln)
                if m and (ln.startswith("   0x") or ln.startswith("=> 0x")):
                    lines.setdefault(int(m.group(1), 16), ln.replace("=>", "  ").strip())
    finally:
        child.kill()
        child.wait()
    addrs = sorted(lines)
    loops = []
    for adr in addrs:
        m = JUMP.search(lines[adr])
        if m and adr - 2048 < int(m.group(1), 16) < adr:
            loops.append((int(m.group(1), 16), adr))
    loops = sorted(set(loops))
    # innermost: no other loop inside (an unrolled loop's second jump back to the same start counts as inside)
    inner = [(lo, hi) for lo, hi in loops if not any((lo2, hi2) != (lo, hi) and lo <= lo2 and hi2 <= hi
                                                     for lo2, hi2 in loops)]
    found = []
    for lo, hi in inner:
        share = sum(n for adr, n in jit.items() if lo <= adr <= hi) / total
        if share >= 0.005:
            text = [lines[x] for x in addrs if lo <= x <= hi]
            found.append({"name": name_loop(text), "share": share, "start": hex(lo), "bytes": hi - lo,
                          "instructions": len(text), "text": text})
    found.sort(key=lambda d: -d["share"])
    in_loops = sum(d["share"] for d in found)
    jit_share = sum(jit.values()) / total
    print(f"{a.case}: {particles:,} particles, {total:,} samples in {a.seconds:g} s, {a.threads} threads")
    print("samples by object: " + ", ".join(f"{k} {100 * v / total:.1f} %" for k, v in by_dso.most_common(6)))
    print("the innermost hot loops of the JIT code (share of all samples):")
    totals: collections.Counter = collections.Counter()
    for d in found:
        totals[d["name"]] += d["share"]
        print(f"  {100 * d['share']:5.1f} %  {d['name']:<34} at {d['start']}, {d['instructions']} instructions")
        if (d["name"].startswith("other") and d["share"] >= 0.02) or a.show:
            print("\n".join("             " + t for t in d["text"]))
    print("by kind: " + ", ".join(f"{k} {100 * v:.1f} %" for k, v in totals.most_common()))
    print(f"JIT code outside these loops: {100 * (jit_share - in_loops):.1f} % (the per-particle and per-range code, "
          f"the other kernels)")
    print(json.dumps({"case": a.case, "particles": particles, "samples": total, "seconds": a.seconds,
                      "by_object": {k: v / total for k, v in by_dso.items()},
                      "loops": [{k: v for k, v in d.items() if k != "text"} for d in found],
                      "by_kind": dict(totals), "jit_outside_loops": jit_share - in_loops,
                      "date": time.strftime("%Y-%m-%d %H:%M")}))


if __name__ == "__main__":
    main()
