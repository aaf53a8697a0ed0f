#!/usr/bin/env python3
"""Writes the phase and amplitude gait scenes of tests/data/voxelyze/gaits/ (see README.md there).

Each is a small actuated body on the floor whose voxels differ in actuation phase or amplitude,
so that it rocks and creeps: the scenes that show whether per-voxel phases and amplitudes reach
the simulation. Run from anywhere: python3 make_scenes.py [OUT_DIR] (default: this folder).
"""
import os
import sys

HEADER = """<?xml version="1.0" encoding="UTF-8"?>
<!-- {comment} -->
<VXA Version="1.1">
  <Simulator>
    <Integration><DtFrac>0.9</DtFrac></Integration>
    <Damping><BondDampingZ>1</BondDampingZ><ColDampingZ>0.8</ColDampingZ><SlowDampingZ>0</SlowDampingZ></Damping>
    <AttachDetach><EnableCollision>0</EnableCollision></AttachDetach>
    <StopCondition><StopConditionType>2</StopConditionType><StopConditionValue>{duration}</StopConditionValue></StopCondition>
  </Simulator>
  <Environment>
    <Gravity><GravEnabled>1</GravEnabled><GravAcc>-9.80665</GravAcc><FloorEnabled>1</FloorEnabled></Gravity>
    <Thermal><TempEnabled>1</TempEnabled><VaryTempEnabled>1</VaryTempEnabled><TempBase>25</TempBase><TempAmplitude>{amplitude}</TempAmplitude><TempPeriod>{period}</TempPeriod></Thermal>
  </Environment>
  <VXC Version="0.94">
    <Lattice><Lattice_Dim>0.01</Lattice_Dim></Lattice>
    <Palette>
      <Material>
        <Name>Muscle</Name>
        <Mechanical><Elastic_Mod>1e+06</Elastic_Mod><Density>1000</Density><Poissons_Ratio>0</Poissons_Ratio><CTE>0.01</CTE><uStatic>0.6</uStatic><uDynamic>0.5</uDynamic></Mechanical>
      </Material>
    </Palette>
    <Structure Compression="ASCII_READABLE">
      <X_Voxels>{X}</X_Voxels><Y_Voxels>{Y}</Y_Voxels><Z_Voxels>{Z}</Z_Voxels>
      <Data>
{data}      </Data>
{extra}    </Structure>
  </VXC>
</VXA>
"""


def layers(X, Y, Z, value):
    """Z layers of X*Y comma-separated numbers, value(x, y, z) each."""
    out = ""
    for z in range(Z):
        row = ",".join(repr(value(x, y, z)) for y in range(Y) for x in range(X))
        out += f"        <Layer>{row}</Layer>\n"
    return out


def scene(comment, X, Y, Z, amplitude=10, period=0.05, duration=1.0, phase=None, amp=None):
    data = "".join(f"        <Layer><![CDATA[{'1' * (X * Y)}]]></Layer>\n" for _ in range(Z))
    extra = ""
    if phase is not None:
        extra += f"      <PhaseOffset>\n{layers(X, Y, Z, phase)}      </PhaseOffset>\n"
    if amp is not None:
        extra += f"      <Amplitude>\n{layers(X, Y, Z, amp)}      </Amplitude>\n"
    return HEADER.format(comment=comment, X=X, Y=Y, Z=Z, amplitude=amplitude, period=period,
                         duration=duration, data=data, extra=extra)


SCENES = {
    "antiphase_block.vxa": scene(
        "4x2x2 muscle block on the floor, 10 C at 10 Hz; the -x half at phase 0, the +x half at 0.5 cycles",
        4, 2, 2, period=0.1, phase=lambda x, y, z: 0.0 if x < 2 else 0.5),
    "wave_bar.vxa": scene(
        "8x2x1 muscle bar on the floor, 10 C at 20 Hz; phase x/8 cycles: a wave travelling along +x",
        8, 2, 1, phase=lambda x, y, z: x / 8),
    "amplitude_block.vxa": scene(
        "4x2x2 muscle block on the floor, 20 Hz, phase 0; amplitude 0, 4, 8, 12 C along +x (Structure/Amplitude)",
        4, 2, 2, amplitude=12, amp=lambda x, y, z: 4.0 * x),
}

if __name__ == "__main__":
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.dirname(os.path.abspath(__file__))
    for name, text in SCENES.items():
        with open(os.path.join(out, name), "w") as f:
            f.write(text)
