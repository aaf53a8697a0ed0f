#!/usr/bin/env python3
"""Where the instructions and the floating-point work of `evovox simulate SCENE` go, per voxel-step.

Runs callgrind with per-instruction counts, reads the binary's disassembly (objdump), and prints,
for the hottest functions, the instructions executed and the double-precision arithmetic lane
operations (a 4-wide vaddpd counts 4, a scalar vaddsd 1, an FMA one operation). The ratio says how
close a stage is to pure arithmetic, and the lane operations are a floor no layout can remove.
Needs valgrind and binutils, and a build valgrind can run (no AVX-512):
  cmake -B build-cg -DEVOVOX_NATIVE=OFF -DCMAKE_CXX_FLAGS=-march=x86-64-v3 ...
usage: scripts/fp_ops_per_voxel_step.py BUILD/evovox SCENE.vxa [duration_s]
"""
import collections
import re
import subprocess
import sys
import tempfile

ARITH = re.compile(r"^v?(add|sub|mul|div|sqrt|min|max|fn?m(add|sub)\d*)(pd|sd)$")


def disassembly(binary):
    """Address -> (function, mnemonic, operands)."""
    out = subprocess.run(["objdump", "-d", "--no-show-raw-insn", "-C", binary],
                         check=True, capture_output=True, text=True).stdout
    table, function = {}, None
    for line in out.splitlines():
        m = re.match(r"^([0-9a-f]+) <(.*)>:", line)
        if m:
            function = m.group(2)
            continue
        m = re.match(r"^\s+([0-9a-f]+):\s+(\S+)\s*(.*)", line)
        if m:
            table[int(m.group(1), 16)] = (function, m.group(2), m.group(3))
    return table


def executions(profile, binary):
    """Address -> times executed, for the addresses of `binary` in a callgrind --dump-instr profile."""
    names, counts = {}, collections.Counter()
    in_binary, address, skip_next = False, 0, False
    for line in open(profile):
        m = re.match(r"^(c?ob)=\((\d+)\)\s*(.*)", line)
        if m:
            if m.group(3):
                names[m.group(2)] = m.group(3)
            if m.group(1) == "ob":
                in_binary = names.get(m.group(2), "").endswith(binary.split("/")[-1])
            continue
        if line.startswith("calls="):
            skip_next = True  # the next cost line is the call's inclusive cost
            continue
        if not line or line[0] not in "0123456789+-*":
            continue
        fields = line.split()
        p = fields[0]
        address = (int(p, 16) if p.startswith("0x") else address + int(p[1:]) if p[0] == "+"
                   else address - int(p[1:]) if p[0] == "-" else address)
        if skip_next:
            skip_next = False
        elif in_binary:
            counts[address] += int(fields[-1])
    return counts


def main():
    binary, scene = sys.argv[1], sys.argv[2]
    duration = sys.argv[3] if len(sys.argv) > 3 else "0.03"
    with tempfile.TemporaryDirectory() as tmp:
        log = subprocess.run(["valgrind", "--tool=callgrind", "--dump-instr=yes",
                              f"--callgrind-out-file={tmp}/cg", binary, "simulate", scene,
                              "--duration", duration], check=True, capture_output=True, text=True).stdout
        counts = executions(f"{tmp}/cg", binary)
    steps = int(re.search(r"^steps\s+(\d+)", log, re.M).group(1))
    voxels = int(re.search(r"^voxels\s+(\d+)", log, re.M).group(1))
    table = disassembly(binary)
    instructions, lane_ops = collections.Counter(), collections.Counter()
    for address, n in counts.items():
        if address not in table:
            continue
        function, mnemonic, operands = table[address]
        instructions[function] += n
        m = ARITH.match(mnemonic)
        if m:
            lanes = 1 if m.group(3) == "sd" else 8 if "zmm" in operands else 4 if "ymm" in operands else 2
            lane_ops[function] += n * lanes
    per = float(steps * voxels)  # start-up is included; use a duration of 0.03 s or more
    print(f"{voxels} voxels, {steps} steps: {sum(instructions.values()) / per:.0f} instructions and "
          f"{sum(lane_ops.values()) / per:.0f} double lane operations per voxel-step")
    for function, n in instructions.most_common(10):
        print(f"{n / per:8.0f} instr {lane_ops[function] / per:8.0f} lane-ops  {function[:100]}")


if __name__ == "__main__":
    main()
