#!/usr/bin/env python3
"""Writes the small VXA/VXD test scenes of tests/io/ into this folder.

The files are committed; run this again only to change them (python3 make_cases.py).
Most scenes are the same 3x2x2 lattice of two materials, so that the ASCII, BASE64 and ZLIB
encodings can be checked against one another; each bad_*.vxa breaks exactly one thing.
"""
import base64
import pathlib
import zlib

HERE = pathlib.Path(__file__).resolve().parent

# 3 x 2 x 2 lattice; index within a layer = x + 3*y.
LAYERS = [[1, 2, 0, 0, 1, 1], [1, 0, 0, 0, 0, 2]]
PHASES = [[0.0, 0.25, 0.0, 0.0, 0.5, -0.125], [0.75, 0.0, 0.0, 0.0, 0.0, 1.0]]

SIMULATOR = """  <Simulator>
    <Integration><Integrator>0</Integrator><DtFrac>0.5</DtFrac></Integration>
    <Damping><BondDampingZ>0.9</BondDampingZ><ColDampingZ>0.7</ColDampingZ><SlowDampingZ>0.002</SlowDampingZ></Damping>
    <AttachDetach><EnableCollision>1</EnableCollision></AttachDetach>
    <StopCondition><StopConditionType>2</StopConditionType><StopConditionValue>0.75</StopConditionValue></StopCondition>
  </Simulator>
"""

ENVIRONMENT = """  <Environment>
    <Gravity><GravEnabled>1</GravEnabled><GravAcc>-9.81</GravAcc><FloorEnabled>0</FloorEnabled></Gravity>
    <Thermal><TempEnabled>1</TempEnabled><VaryTempEnabled>1</VaryTempEnabled><TempBase>25</TempBase><TempAmplitude>5</TempAmplitude><TempPeriod>0.05</TempPeriod></Thermal>
  </Environment>
"""

MATERIAL_A = """      <Material ID="1">
        <MatType>0</MatType><Name>Muscle</Name>
        <Display><Red>1</Red><Green>0</Green><Blue>0</Blue><Alpha>1</Alpha></Display>
        <Mechanical><MatModel>0</MatModel><Elastic_Mod>1e+06</Elastic_Mod><Density>1100</Density><Poissons_Ratio>0</Poissons_Ratio><CTE>0.02</CTE><uStatic>0.6</uStatic><uDynamic>0.5</uDynamic></Mechanical>
      </Material>
"""
MATERIAL_B = """      <Material ID="2">
        <MatType>0</MatType><Name>Bone</Name>
        <Display><Red>0</Red><Green>0</Green><Blue>1</Blue><Alpha>0.5</Alpha></Display>
        <Mechanical><MatModel>0</MatModel><Elastic_Mod>1e7</Elastic_Mod><Density>2000</Density><Poissons_Ratio>0</Poissons_Ratio><CTE>0</CTE><uStatic>0.6</uStatic><uDynamic>0.5</uDynamic><Fixed>1</Fixed></Mechanical>
      </Material>
"""
PALETTE = "    <Palette>\n" + MATERIAL_A + MATERIAL_B + "    </Palette>\n"


def ascii_layer(values):
    return "".join(chr(ord("0") + v) for v in values)


def base64_layer(values):
    return base64.b64encode(bytes(values)).decode()


def zlib_layer(values):
    return base64.b64encode(zlib.compress(bytes(values))).decode()


ENCODERS = {"ASCII_READABLE": ascii_layer, "BASE64": base64_layer, "ZLIB": zlib_layer}


def layers_xml(tag, texts, indent="      "):
    rows = "".join(f"{indent}  <Layer><![CDATA[{t}]]></Layer>\n" for t in texts)
    return f"{indent}<{tag}>\n{rows}{indent}</{tag}>\n"


def phase_texts(phases):
    return [",".join(repr(v) for v in layer) for layer in phases]


def structure(compression="ASCII_READABLE", layers=None, size=(3, 2, 2), data_texts=None,
              phases=PHASES, extra="", data=True, attribute=True):
    layers = LAYERS if layers is None else layers
    if data_texts is None:
        data_texts = [ENCODERS[compression](layer) for layer in layers]
    head = f' Compression="{compression}"' if attribute else ""
    xml = f"    <Structure{head}>\n"
    xml += f"      <X_Voxels>{size[0]}</X_Voxels><Y_Voxels>{size[1]}</Y_Voxels><Z_Voxels>{size[2]}</Z_Voxels>\n"
    if data:
        xml += layers_xml("Data", data_texts)
    if phases is not None:
        xml += layers_xml("PhaseOffset", phase_texts(phases))
    xml += extra
    return xml + "    </Structure>\n"


def vxa(simulator=SIMULATOR, environment=ENVIRONMENT, palette=PALETTE, structure_xml=None,
        lattice_dim="0.02", top="", vxc_extra=""):
    structure_xml = structure() if structure_xml is None else structure_xml
    return ('<?xml version="1.0" encoding="UTF-8"?>\n<VXA Version="1.1">\n' + top + simulator +
            environment + '  <VXC Version="0.94">\n' +
            f"    <Lattice><Lattice_Dim>{lattice_dim}</Lattice_Dim></Lattice>\n" + vxc_extra +
            palette + structure_xml + "  </VXC>\n</VXA>\n")


def write(name, text):
    (HERE / name).write_text(text)


def main():
    # The same scene in each encoding.
    for compression, name in [("ASCII_READABLE", "ascii"), ("BASE64", "base64"), ("ZLIB", "zlib")]:
        write(f"{name}.vxa", vxa(structure_xml=structure(compression)))

    # More than 9 materials: ASCII characters beyond '9' (':' = 10, ';' = 11).
    many = "    <Palette>\n" + "".join(
        f"      <Material><Name>m{i}</Name><Mechanical><Elastic_Mod>{i}e6</Elastic_Mod></Mechanical></Material>\n"
        for i in range(1, 12)) + "    </Palette>\n"
    write("ascii_many_materials.vxa",
          vxa(palette=many, structure_xml=structure(layers=[[11, 10, 9]], size=(3, 1, 1), phases=None)))

    # Legacy TempAmp (= TempBase + amplitude), VoxCAD's Collisions/SelfColEnabled, evosoro's
    # trailing commas in PhaseOffset, and no Compression attribute.
    legacy_sim = SIMULATOR.replace("<AttachDetach><EnableCollision>1</EnableCollision></AttachDetach>",
                                   "<Collisions><SelfColEnabled>1</SelfColEnabled><ColSystem>3</ColSystem></Collisions>")
    legacy_env = ENVIRONMENT.replace("<TempAmplitude>5</TempAmplitude>", "<TempAmp>39</TempAmp>")
    trailing = [", ".join(repr(v) for v in layer) + ", " for layer in PHASES]
    legacy_structure = structure(attribute=False, phases=None,
                                 extra=layers_xml("PhaseOffset", trailing))
    write("legacy.vxa", vxa(simulator=legacy_sim, environment=legacy_env, structure_xml=legacy_structure))

    # A constant temperature, contraction only.
    constant_env = ENVIRONMENT.replace("<VaryTempEnabled>1</VaryTempEnabled>", "<VaryTempEnabled>0</VaryTempEnabled>") \
                              .replace("<TempAmplitude>5</TempAmplitude>", "<TempAmplitude>-3</TempAmplitude>")
    constant_sim = SIMULATOR.replace("  </Simulator>", "    <EnableExpansion>0</EnableExpansion>\n  </Simulator>")
    write("constant_temperature.vxa", vxa(simulator=constant_sim, environment=constant_env))

    # voxcraft: stop formula only, and tags that are recognised and ignored.
    voxcraft_sim = """  <Simulator>
    <Integration><DtFrac>0.9</DtFrac></Integration>
    <AttachDetach><EnableCollision>0</EnableCollision><EnableAttach>0</EnableAttach><EnableDetach>0</EnableDetach><watchDistance>1</watchDistance><SafetyGuard>500</SafetyGuard></AttachDetach>
    <StopCondition><StopConditionFormula><mtSUB><mtVAR>t</mtVAR><mtCONST>2.5</mtCONST></mtSUB></StopConditionFormula></StopCondition>
    <RecordHistory><RecordStepSize>100</RecordStepSize><RecordVoxel>1</RecordVoxel><RecordLink>0</RecordLink></RecordHistory>
    <FitnessFunction><mtVAR>x</mtVAR></FitnessFunction>
    <EnableCilia>0</EnableCilia><EnableSignals>0</EnableSignals><EnableExpansion>1</EnableExpansion>
    <SavePositionOfAllVoxels>0</SavePositionOfAllVoxels><MaxDistInVoxelLengthsToCountAsPair>0</MaxDistInVoxelLengthsToCountAsPair>
  </Simulator>
"""
    write("voxcraft.vxa", vxa(simulator=voxcraft_sim, top="  <GPU><HeapSize>0.5</HeapSize></GPU>\n"))

    # Our fluid settings; evosoro's FluidEnvironment flag.
    fluid_env = ENVIRONMENT.replace("  </Environment>",
                                    "    <Fluid><Enabled>1</Enabled><Density>995</Density><DragCoefficient>1.2</DragCoefficient><DragMode>one-sided</DragMode></Fluid>\n  </Environment>")
    write("fluid.vxa", vxa(environment=fluid_env))
    evosoro_env = ENVIRONMENT.replace("  <Environment>\n",
                                      "  <Environment>\n    <FluidEnvironment>1</FluidEnvironment>\n    <AggregateDragCoefficient>750.0</AggregateDragCoefficient>\n"
                                      "    <Fixed_Regions><NumFixed>0</NumFixed></Fixed_Regions>\n")
    write("evosoro_fluid.vxa", vxa(environment=evosoro_env))

    # Unknown elements (one warning per path, though Foo appears twice) and features that are
    # not modelled (Sticky = 1 warns, Cilia = 0 does not).
    unknown_sim = SIMULATOR.replace("  </Simulator>", "    <Foo>1</Foo>\n    <Foo>2</Foo>\n  </Simulator>")
    unknown_palette = PALETTE.replace("<Fixed>1</Fixed>", "<Fixed>1</Fixed><Sticky>1</Sticky><Cilia>0</Cilia><Colour>3</Colour>")
    write("unknown_tags.vxa", vxa(simulator=unknown_sim, palette=unknown_palette,
                                  top="  <Bar><Baz>1</Baz></Bar>\n",
                                  structure_xml=structure(extra="      <Stiffness><Layer>1</Layer></Stiffness>\n")))

    # VXD overlays on ascii.vxa.
    write("overlay_settings.vxd", """<?xml version="1.0"?>
<VXD>
  <DtFrac replace="VXA.Simulator.Integration.DtFrac">0.25</DtFrac>
  <GravAcc replace="VXA/Environment/Gravity/GravAcc">-1.62</GravAcc>
  <Fluid replace="VXA.Environment.Fluid"><Density>1.2</Density></Fluid>
  <Stop replace="VXA.Simulator.StopCondition"><StopConditionFormula><mtSUB><mtVAR>t</mtVAR><mtCONST>3</mtCONST></mtSUB></StopConditionFormula></Stop>
</VXD>
""")
    write("overlay_dtfrac.vxd", """<VXD>
  <Nested><DtFrac replace="VXA.Simulator.Integration.DtFrac">0.125</DtFrac></Nested>
  <NoReplace>1</NoReplace>
</VXD>
""")
    write("overlay_structure.vxd", "<VXD>\n" + structure(layers=[[2, 1]], size=(2, 1, 1), phases=None)
          .replace("<Structure ", '<Structure replace="VXA.VXC.Structure" ') + "</VXD>\n")
    write("overlay_bad_layer.vxd", "<VXD>\n" + structure(data_texts=["12001", "100002"], phases=None)
          .replace("<Structure ", '<Structure replace="VXA.VXC.Structure" ') + "</VXD>\n")
    write("overlay_bad_path.vxd", '<VXD>\n  <DtFrac replace="Simulator.Integration.DtFrac">0.5</DtFrac>\n</VXD>\n')
    write("overlay_bad_root.vxd", '<VXA>\n  <DtFrac replace="VXA.Simulator.Integration.DtFrac">0.5</DtFrac>\n</VXA>\n')

    # Bad input: each breaks one thing.
    write("bad_missing_structure.vxa", vxa(structure_xml=""))
    write("bad_missing_data.vxa", vxa(structure_xml=structure(data=False)))
    write("bad_missing_layer.vxa", vxa(structure_xml=structure(data_texts=["120011"])))
    write("bad_extra_layer.vxa", vxa(structure_xml=structure(data_texts=["120011", "100002", "000000"])))
    write("bad_layer_length.vxa", vxa(structure_xml=structure(data_texts=["120011", "10000"])))
    write("bad_layer_character.vxa", vxa(structure_xml=structure(data_texts=["120011", "1000-2"])))
    write("bad_material_index.vxa", vxa(structure_xml=structure(data_texts=["120011", "100003"])))
    write("bad_matmodel.vxa", vxa(palette=PALETTE.replace("<Mechanical><MatModel>0</MatModel><Elastic_Mod>1e7",
                                                          "<Mechanical><MatModel>1</MatModel><Elastic_Mod>1e7")))
    write("bad_poisson.vxa", vxa(palette=PALETTE.replace("<Poissons_Ratio>0</Poissons_Ratio><CTE>0</CTE>",
                                                         "<Poissons_Ratio>0.35</Poissons_Ratio><CTE>0</CTE>")))
    write("bad_number.vxa", vxa(simulator=SIMULATOR.replace("<DtFrac>0.5</DtFrac>", "<DtFrac>fast</DtFrac>")))
    write("bad_negative.vxa", vxa(lattice_dim="-0.01"))
    write("bad_base64.vxa", vxa(structure_xml=structure("BASE64", data_texts=["AQIAAAEB", "AQ*AAAAC"])))
    write("bad_zlib.vxa", vxa(structure_xml=structure("ZLIB", data_texts=[zlib_layer(LAYERS[0]), base64_layer([120, 156, 1, 2, 3])])))
    write("bad_zlib_length.vxa", vxa(structure_xml=structure("ZLIB", data_texts=[zlib_layer(LAYERS[0]), zlib_layer([1, 2, 0])])))
    write("bad_compression.vxa", vxa(structure_xml=structure("RAW", data_texts=["120011", "100002"])))
    write("bad_dimension.vxa", vxa(structure_xml=structure(size=(3, 0, 2))))
    write("bad_phase_count.vxa", vxa(structure_xml=structure(phases=[PHASES[0], PHASES[1][:5]])))
    write("bad_phase_value.vxa", vxa(structure_xml=structure(phases=None,
                                                             extra=layers_xml("PhaseOffset", ["0,0,0,0,0,0", "0,0,x,0,0,0"]))))
    write("bad_stop_formula.vxa", vxa(simulator=SIMULATOR.replace(
        "<StopCondition><StopConditionType>2</StopConditionType><StopConditionValue>0.75</StopConditionValue></StopCondition>",
        "<StopCondition><StopConditionFormula><mtADD><mtVAR>t</mtVAR><mtCONST>1</mtCONST></mtADD></StopConditionFormula></StopCondition>")))
    write("bad_stop_type.vxa", vxa(simulator=SIMULATOR.replace("<StopConditionType>2</StopConditionType>",
                                                               "<StopConditionType>5</StopConditionType>")))
    write("bad_drag_mode.vxa", vxa(environment=ENVIRONMENT.replace(
        "  </Environment>", "    <Fluid><DragMode>sideways</DragMode></Fluid>\n  </Environment>")))
    write("bad_root.vxa", '<?xml version="1.0"?>\n<VXD><Simulator/></VXD>\n')
    write("malformed.vxa", vxa().replace("</Damping>", "</Dampin>"))


if __name__ == "__main__":
    main()
