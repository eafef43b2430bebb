<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="SlabTrack" guid="{3be99bb7-fc17-501d-ac28-9c8ff15a3623}" description="CRTS III slab track on a frost-heaved subgrade (Gao et al. 2020, Table 2: explicit finite elements; no frost, Model-A, -B, -C) with the wheel-rail contact of four wheelsets evaluated at the fine step; inputs are the wheelsets&apos; kinematics, outputs their contact wrenches" author="frost-heave vehicle-track project" version="0.1.0" generationTool="fmi2-export 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="SlabTrack" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1"><BaseUnit/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="rad"><BaseUnit rad="1"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="m/s2"><BaseUnit m="1" s="-2"/></Unit>
    <Unit name="rad/s"><BaseUnit s="-1" rad="1"/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
    <Unit name="N.m"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="N/m"><BaseUnit kg="1" s="-2"/></Unit>
    <Unit name="N.s/m"><BaseUnit kg="1" s="-1"/></Unit>
    <Unit name="Pa"><BaseUnit kg="1" m="-1" s="-2"/></Unit>
    <Unit name="N/m3"><BaseUnit kg="1" m="-2" s="-2"/></Unit>
    <Unit name="N.s/m3"><BaseUnit kg="1" m="-2" s="-1"/></Unit>
    <Unit name="J"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="1/m"><BaseUnit m="-1"/></Unit>
    <Unit name="kg/m3"><BaseUnit kg="1" m="-3"/></Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusWarning" description="Messages with status fmi2Warning"/>
    <Category name="logStatusDiscard" description="Messages with status fmi2Discard"/>
    <Category name="logStatusError" description="Messages with status fmi2Error (always logged)"/>
    <Category name="logStatusFatal" description="Messages with status fmi2Fatal (always logged)"/>
    <Category name="logCalls" description="Every FMI function call from the master"/>
    <Category name="logInfo" description="Informational messages of the model (e.g. the computed static equilibrium)"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="0.2" stepSize="0.0001"/>
  <ModelVariables>
    <ScalarVariable name="heave.amplitude" valueReference="0" description="Frost-heave amplitude [m] (default 0.010, the paper&apos;s 10 mm case; Eq. 1)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="0.2" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="heave.wavelength" valueReference="1" description="Frost-heave wavelength [m] (default 5, the paper&apos;s 5 m case; Eq. 1)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.5" max="500.0" start="5.0"/>
    </ScalarVariable>
    <ScalarVariable name="heave.crest" valueReference="2" description="Position of the heave crest along the track [m] (default 59.535: the middle of the first slab on the sixth of the default model&apos;s eleven foundation plates, as the paper-class run places it)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="100000.0" start="59.535"/>
    </ScalarVariable>
    <ScalarVariable name="track.length" valueReference="3" description="Model length [m], rounded to whole foundation plates (default 124.74: eleven plates, the paper&apos;s ≈ 120 m)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="11.34" max="10000.0" start="124.74"/>
    </ScalarVariable>
    <ScalarVariable name="rail.young" valueReference="4" description="Rail Young&apos;s modulus [Pa] (default 205e9, Table 2)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" min="1000000.0" max="10000000000000.0" start="205000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="rail.density" valueReference="5" description="Rail density [kg/m³] (default 7830, Table 2)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" min="1.0" max="100000.0" start="7830.0"/>
    </ScalarVariable>
    <ScalarVariable name="slab.width" valueReference="6" description="Track-slab width [m] (default 2.50, Table 2)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="1.6" max="5.0" start="2.5"/>
    </ScalarVariable>
    <ScalarVariable name="slab.depth" valueReference="7" description="Track-slab depth [m] (default 0.21, Table 2)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.02" max="2.0" start="0.21"/>
    </ScalarVariable>
    <ScalarVariable name="slab.poisson" valueReference="8" description="Track-slab Poisson&apos;s ratio [1] (default 0.20, Table 2)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="0.49" start="0.2"/>
    </ScalarVariable>
    <ScalarVariable name="scc.depth" valueReference="9" description="Self-compacting-concrete depth [m] (default 0.10, Table 2)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.02" max="2.0" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="scc.density" valueReference="10" description="Self-compacting-concrete density [kg/m³] (default 2500, Table 2)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" min="1.0" max="100000.0" start="2500.0"/>
    </ScalarVariable>
    <ScalarVariable name="scc.poisson" valueReference="11" description="Self-compacting-concrete Poisson&apos;s ratio [1] (default 0.20, Table 2)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="0.49" start="0.2"/>
    </ScalarVariable>
    <ScalarVariable name="plate.width" valueReference="12" description="Foundation-plate width [m] (default 3.10, Table 2)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="1.6" max="10.0" start="3.1"/>
    </ScalarVariable>
    <ScalarVariable name="plate.density" valueReference="13" description="Foundation-plate density [kg/m³] (default 2500, Table 2)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" min="1.0" max="100000.0" start="2500.0"/>
    </ScalarVariable>
    <ScalarVariable name="plate.poisson" valueReference="14" description="Foundation-plate Poisson&apos;s ratio [1] (default 0.20, Table 2)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="0.49" start="0.2"/>
    </ScalarVariable>
    <ScalarVariable name="groove.length" valueReference="15" description="Concave-groove length along the track [m] (default 0.60, Table 2)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.01" max="5.0" start="0.6"/>
    </ScalarVariable>
    <ScalarVariable name="groove.width" valueReference="16" description="Concave-groove width [m] (default 0.40, Table 2)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.01" max="3.0" start="0.4"/>
    </ScalarVariable>
    <ScalarVariable name="mesh.lateral_size" valueReference="17" description="Lateral element size of a custom mesh (`mesh = 2`) [m] (default 0.4, the coarse mesh&apos;s)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.01" max="2.5" start="0.4"/>
    </ScalarVariable>
    <ScalarVariable name="slab.young" valueReference="18" description="Track-slab Young&apos;s modulus [Pa] (default 36.5e9, C60, Table 2)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" min="1000000.0" max="1000000000000.0" start="36500000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="slab.density" valueReference="19" description="Track-slab density [kg/m³] (default 2500, Table 2)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" min="1.0" max="100000.0" start="2500.0"/>
    </ScalarVariable>
    <ScalarVariable name="scc.young" valueReference="20" description="Self-compacting-concrete Young&apos;s modulus [Pa] (default 32.5e9, C40, Table 2)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" min="1000000.0" max="1000000000000.0" start="32500000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="plate.young" valueReference="21" description="Foundation-plate Young&apos;s modulus [Pa] (default 32.5e9, Table 2)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" min="1000000.0" max="1000000000000.0" start="32500000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="plate.depth" valueReference="22" description="Foundation-plate depth [m] (default 0.10 as Table 2 prints it; real plates are about 0.30 m)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.02" max="2.0" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener.vertical_stiffness" valueReference="23" description="Fastener vertical stiffness [N/m] (default 40e6, WJ-7, railway-data.md §3 [M])." causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1.0" max="10000000000000.0" start="40000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener.vertical_damping" valueReference="24" description="Fastener vertical damping [N·s/m] (default 50e3, railway-data.md §3 [M])." causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="10000000000000.0" start="50000.0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener.lateral_stiffness" valueReference="25" description="Fastener lateral stiffness [N/m] (default 30e6, railway-data.md §3 [M])." causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1.0" max="10000000000000.0" start="30000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener.lateral_damping" valueReference="26" description="Fastener lateral damping [N·s/m] (default 50e3, railway-data.md §3 [M])." causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="10000000000000.0" start="50000.0"/>
    </ScalarVariable>
    <ScalarVariable name="subgrade.stiffness" valueReference="27" description="Subgrade stiffness per area [N/m³] (default 190e6, K30 of the HSR bed surface, railway-data.md §3 [L])." causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m3" min="1.0" max="10000000000000.0" start="190000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="subgrade.damping" valueReference="28" description="Subgrade damping per area [N·s/m³] (default 80e3, railway-data.md §3 [L])." causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m3" min="0.0" max="10000000000000.0" start="80000.0"/>
    </ScalarVariable>
    <ScalarVariable name="subgrade.friction" valueReference="29" description="Plate–subgrade friction coefficient [1] (default 0.5 [L]: the paper gives none)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="10.0" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="isolation.friction" valueReference="30" description="Isolation-layer friction coefficient [1] (default 0.5, paper §2.1)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="10.0" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="groove.stiffness" valueReference="31" description="Groove-cushion stiffness per groove [N/m] (default 250e6, Table 2&apos;s 250 kN/mm)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1.0" max="10000000000000.0" start="250000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="contact.friction" valueReference="32" description="Wheel–rail friction coefficient [1] (default 0.3, dry rail, railway-data.md §4)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="1.0" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="contact.conicity" valueReference="33" description="Equivalent conicity of the linearised contact geometry [1] (default 0.15, engineering estimate [L])." causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="1.0" start="0.15"/>
    </ScalarVariable>
    <ScalarVariable name="contact.contact_angle" valueReference="34" description="Tread contact angle of the linearised geometry [rad] (default 0.025, the 1:40 rail cant [L])." causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1.0" max="1.0" start="0.025"/>
    </ScalarVariable>
    <ScalarVariable name="contact.flange_clearance" valueReference="35" description="Lateral clearance before flange contact [m] (default 0.008 [L])." causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="0.1" start="0.008"/>
    </ScalarVariable>
    <ScalarVariable name="contact.flange_stiffness" valueReference="36" description="Flange contact stiffness [N/m] (default 15e6 [L])." causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0.0" max="10000000000000.0" start="15000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.radius" valueReference="37" description="Nominal wheel rolling radius r0 [m] (default 0.46, Table 1), the reference of the wheelsets&apos; z." causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.05" max="2.0" start="0.46"/>
    </ScalarVariable>
    <ScalarVariable name="irregularity.shortest_wavelength" valueReference="38" description="Shortest wavelength of the track irregularity&apos;s band [m] (default 2: TB/T 3352-2014&apos;s band, railway-data.md §1)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.01" max="100.0" start="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="irregularity.longest_wavelength" valueReference="39" description="Longest wavelength of the band [m] (default 200, TB/T 3352-2014)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.1" max="10000.0" start="200.0"/>
    </ScalarVariable>
    <ScalarVariable name="solver.substep_safety" valueReference="40" description="Largest explicit substep as a share of the stable step 2/omega_max [1] (default 0.9, the margin every explicit run of the solver keeps); lower it for a convergence study in the substep." causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.01" max="0.99" start="0.9"/>
    </ScalarVariable>
    <ScalarVariable name="variant" valueReference="41" description="Model variant: 0 no frost, 1 Model-A (rail irregularity), 2 Model-B (irregularity and contact loss), 3 Model-C (the preloaded track), as the paper defines them (section 2.2)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="3" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="mesh" valueReference="42" description="Mesh: 0 coarse (0.315 m along the track), 1 paper-class (0.105 m), 2 custom (mesh.elements_per_bay, mesh.lateral_size, mesh.slab_layers); a mesh larger than the available memory is refused at initialisation" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="mesh.elements_per_bay" valueReference="43" description="Custom mesh (mesh = 2): concrete elements per 0.63 m fastener bay along the track (2: 0.315 m, 6: 0.105 m)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="63" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="mesh.slab_layers" valueReference="44" description="Custom mesh (mesh = 2): element layers through the slab depth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="16" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="threads" valueReference="45" description="Worker threads of the explicit step (0: one per core)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="256" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="coupling" valueReference="46" description="Coupling: 0 the wheel-rail contact inside the track (wheelset kinematics in, wrenches out), 1 rail state (wheel contact forces and positions in, rail surface position, velocity and slope out: for a vehicle with its own contact law)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="irregularity.spectrum" valueReference="47" description="Track irregularity on both rails: 0 none, 1 the Chinese HSR ballastless-track spectrum (TB/T 3352-2014), 2 German low interference, 3 German high interference; sampled by inverse FFT over the track (irregularity.file, when given, is used instead)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="3" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="irregularity.seed" valueReference="48" description="Seed of the irregularity&apos;s random phases: the same seed, band and track give the same rails, bit for bit" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="2147483647" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="contact.geometry" valueReference="49" description="Contact geometry: 0 linearised (contact.conicity, contact_angle, flange_clearance, flange_stiffness), 1 the S1002 wheel on the UIC60 rail canted 1:40 (Manchester benchmark profiles, tabulated over +-15 mm; the four linearised parameters unused)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="contact.tread" valueReference="50" description="Hertz contact constant: 0 worn tread (the paper&apos;s Eq. 4), 1 conical tread" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="preload.cache" valueReference="51" description="Preload cache directory: the variant&apos;s start state is kept there, keyed by a hash of every parameter it depends on, and reused by the next run with the same track (empty: no cache)" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <ScalarVariable name="irregularity.file" valueReference="52" description="Measured track irregularity CSV (columns x [m], vertical_left [m], vertical_right [m], lateral_left [m], lateral_right [m]; linear between stations, zero outside), used instead of irregularity.spectrum (empty: none)" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <ScalarVariable name="heave.file" valueReference="53" description="Measured frost-heave profile CSV (header row; columns x [m], z [m], upward; linear between stations, the end values held beyond them) used instead of the cosine of heave.amplitude, heave.wavelength and heave.crest; the probes are placed at its highest station (empty: the cosine)" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <ScalarVariable name="wheelset1.x" valueReference="54" description="Wheelset 1 longitudinal position of the centre from the start of the track model (from the vehicle; extrapolated linearly over the step)" causality="input" variability="continuous">
      <Real unit="m" start="25.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset1.vx" valueReference="55" description="Wheelset 1 longitudinal velocity (≥ 0) (from the vehicle; extrapolated linearly over the step)" causality="input" variability="continuous">
      <Real unit="m/s" start="83.33"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset1.y" valueReference="56" description="Wheelset 1 lateral displacement of the centre, +y left (from the vehicle; extrapolated linearly over the step)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset1.z" valueReference="57" description="Wheelset 1 vertical displacement of the centre from r0 above the undeformed rail, +z up (from the vehicle; extrapolated linearly over the step)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset1.roll" valueReference="58" description="Wheelset 1 roll angle (from the vehicle; extrapolated linearly over the step)" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset1.yaw" valueReference="59" description="Wheelset 1 yaw angle (from the vehicle; extrapolated linearly over the step)" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset1.vy" valueReference="60" description="Wheelset 1 lateral velocity (from the vehicle; extrapolated linearly over the step)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset1.vz" valueReference="61" description="Wheelset 1 vertical velocity (from the vehicle; extrapolated linearly over the step)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset1.vroll" valueReference="62" description="Wheelset 1 roll rate (from the vehicle; extrapolated linearly over the step)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset1.vyaw" valueReference="63" description="Wheelset 1 yaw rate (from the vehicle; extrapolated linearly over the step)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset1.omega" valueReference="64" description="Wheelset 1 rolling angular velocity about the axle (from the vehicle; extrapolated linearly over the step)" causality="input" variability="continuous">
      <Real unit="rad/s" start="181.15217391304347"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset2.x" valueReference="65" description="Wheelset 2 longitudinal position of the centre from the start of the track model (from the vehicle; extrapolated linearly over the step)" causality="input" variability="continuous">
      <Real unit="m" start="22.5"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset2.vx" valueReference="66" description="Wheelset 2 longitudinal velocity (≥ 0) (from the vehicle; extrapolated linearly over the step)" causality="input" variability="continuous">
      <Real unit="m/s" start="83.33"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset2.y" valueReference="67" description="Wheelset 2 lateral displacement of the centre, +y left (from the vehicle; extrapolated linearly over the step)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset2.z" valueReference="68" description="Wheelset 2 vertical displacement of the centre from r0 above the undeformed rail, +z up (from the vehicle; extrapolated linearly over the step)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset2.roll" valueReference="69" description="Wheelset 2 roll angle (from the vehicle; extrapolated linearly over the step)" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset2.yaw" valueReference="70" description="Wheelset 2 yaw angle (from the vehicle; extrapolated linearly over the step)" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset2.vy" valueReference="71" description="Wheelset 2 lateral velocity (from the vehicle; extrapolated linearly over the step)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset2.vz" valueReference="72" description="Wheelset 2 vertical velocity (from the vehicle; extrapolated linearly over the step)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset2.vroll" valueReference="73" description="Wheelset 2 roll rate (from the vehicle; extrapolated linearly over the step)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset2.vyaw" valueReference="74" description="Wheelset 2 yaw rate (from the vehicle; extrapolated linearly over the step)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset2.omega" valueReference="75" description="Wheelset 2 rolling angular velocity about the axle (from the vehicle; extrapolated linearly over the step)" causality="input" variability="continuous">
      <Real unit="rad/s" start="181.15217391304347"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset3.x" valueReference="76" description="Wheelset 3 longitudinal position of the centre from the start of the track model (from the vehicle; extrapolated linearly over the step)" causality="input" variability="continuous">
      <Real unit="m" start="7.625"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset3.vx" valueReference="77" description="Wheelset 3 longitudinal velocity (≥ 0) (from the vehicle; extrapolated linearly over the step)" causality="input" variability="continuous">
      <Real unit="m/s" start="83.33"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset3.y" valueReference="78" description="Wheelset 3 lateral displacement of the centre, +y left (from the vehicle; extrapolated linearly over the step)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset3.z" valueReference="79" description="Wheelset 3 vertical displacement of the centre from r0 above the undeformed rail, +z up (from the vehicle; extrapolated linearly over the step)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset3.roll" valueReference="80" description="Wheelset 3 roll angle (from the vehicle; extrapolated linearly over the step)" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset3.yaw" valueReference="81" description="Wheelset 3 yaw angle (from the vehicle; extrapolated linearly over the step)" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset3.vy" valueReference="82" description="Wheelset 3 lateral velocity (from the vehicle; extrapolated linearly over the step)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset3.vz" valueReference="83" description="Wheelset 3 vertical velocity (from the vehicle; extrapolated linearly over the step)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset3.vroll" valueReference="84" description="Wheelset 3 roll rate (from the vehicle; extrapolated linearly over the step)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset3.vyaw" valueReference="85" description="Wheelset 3 yaw rate (from the vehicle; extrapolated linearly over the step)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset3.omega" valueReference="86" description="Wheelset 3 rolling angular velocity about the axle (from the vehicle; extrapolated linearly over the step)" causality="input" variability="continuous">
      <Real unit="rad/s" start="181.15217391304347"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset4.x" valueReference="87" description="Wheelset 4 longitudinal position of the centre from the start of the track model (from the vehicle; extrapolated linearly over the step)" causality="input" variability="continuous">
      <Real unit="m" start="5.125"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset4.vx" valueReference="88" description="Wheelset 4 longitudinal velocity (≥ 0) (from the vehicle; extrapolated linearly over the step)" causality="input" variability="continuous">
      <Real unit="m/s" start="83.33"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset4.y" valueReference="89" description="Wheelset 4 lateral displacement of the centre, +y left (from the vehicle; extrapolated linearly over the step)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset4.z" valueReference="90" description="Wheelset 4 vertical displacement of the centre from r0 above the undeformed rail, +z up (from the vehicle; extrapolated linearly over the step)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset4.roll" valueReference="91" description="Wheelset 4 roll angle (from the vehicle; extrapolated linearly over the step)" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset4.yaw" valueReference="92" description="Wheelset 4 yaw angle (from the vehicle; extrapolated linearly over the step)" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset4.vy" valueReference="93" description="Wheelset 4 lateral velocity (from the vehicle; extrapolated linearly over the step)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset4.vz" valueReference="94" description="Wheelset 4 vertical velocity (from the vehicle; extrapolated linearly over the step)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset4.vroll" valueReference="95" description="Wheelset 4 roll rate (from the vehicle; extrapolated linearly over the step)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset4.vyaw" valueReference="96" description="Wheelset 4 yaw rate (from the vehicle; extrapolated linearly over the step)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset4.omega" valueReference="97" description="Wheelset 4 rolling angular velocity about the axle (from the vehicle; extrapolated linearly over the step)" causality="input" variability="continuous">
      <Real unit="rad/s" start="181.15217391304347"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset1.left.force_x" valueReference="98" description="Rail-state coupling (coupling = 1) only: longitudinal force of the rail on the wheel, left wheel of wheelset 1; held over the step, the position moved on with wheelset1.vx" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset1.left.force_y" valueReference="99" description="Rail-state coupling (coupling = 1) only: lateral force of the rail on the wheel, left wheel of wheelset 1; held over the step, the position moved on with wheelset1.vx" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset1.left.force_z" valueReference="100" description="Rail-state coupling (coupling = 1) only: vertical force of the rail on the wheel (+ up: the wheel load), left wheel of wheelset 1; held over the step, the position moved on with wheelset1.vx" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset1.left.contact_x" valueReference="101" description="Rail-state coupling (coupling = 1) only: position of the wheel&apos;s contact point along the track, left wheel of wheelset 1; held over the step, the position moved on with wheelset1.vx" causality="input" variability="continuous">
      <Real unit="m" start="25.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset1.right.force_x" valueReference="102" description="Rail-state coupling (coupling = 1) only: longitudinal force of the rail on the wheel, right wheel of wheelset 1; held over the step, the position moved on with wheelset1.vx" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset1.right.force_y" valueReference="103" description="Rail-state coupling (coupling = 1) only: lateral force of the rail on the wheel, right wheel of wheelset 1; held over the step, the position moved on with wheelset1.vx" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset1.right.force_z" valueReference="104" description="Rail-state coupling (coupling = 1) only: vertical force of the rail on the wheel (+ up: the wheel load), right wheel of wheelset 1; held over the step, the position moved on with wheelset1.vx" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset1.right.contact_x" valueReference="105" description="Rail-state coupling (coupling = 1) only: position of the wheel&apos;s contact point along the track, right wheel of wheelset 1; held over the step, the position moved on with wheelset1.vx" causality="input" variability="continuous">
      <Real unit="m" start="25.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset2.left.force_x" valueReference="106" description="Rail-state coupling (coupling = 1) only: longitudinal force of the rail on the wheel, left wheel of wheelset 2; held over the step, the position moved on with wheelset2.vx" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset2.left.force_y" valueReference="107" description="Rail-state coupling (coupling = 1) only: lateral force of the rail on the wheel, left wheel of wheelset 2; held over the step, the position moved on with wheelset2.vx" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset2.left.force_z" valueReference="108" description="Rail-state coupling (coupling = 1) only: vertical force of the rail on the wheel (+ up: the wheel load), left wheel of wheelset 2; held over the step, the position moved on with wheelset2.vx" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset2.left.contact_x" valueReference="109" description="Rail-state coupling (coupling = 1) only: position of the wheel&apos;s contact point along the track, left wheel of wheelset 2; held over the step, the position moved on with wheelset2.vx" causality="input" variability="continuous">
      <Real unit="m" start="22.5"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset2.right.force_x" valueReference="110" description="Rail-state coupling (coupling = 1) only: longitudinal force of the rail on the wheel, right wheel of wheelset 2; held over the step, the position moved on with wheelset2.vx" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset2.right.force_y" valueReference="111" description="Rail-state coupling (coupling = 1) only: lateral force of the rail on the wheel, right wheel of wheelset 2; held over the step, the position moved on with wheelset2.vx" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset2.right.force_z" valueReference="112" description="Rail-state coupling (coupling = 1) only: vertical force of the rail on the wheel (+ up: the wheel load), right wheel of wheelset 2; held over the step, the position moved on with wheelset2.vx" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset2.right.contact_x" valueReference="113" description="Rail-state coupling (coupling = 1) only: position of the wheel&apos;s contact point along the track, right wheel of wheelset 2; held over the step, the position moved on with wheelset2.vx" causality="input" variability="continuous">
      <Real unit="m" start="22.5"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset3.left.force_x" valueReference="114" description="Rail-state coupling (coupling = 1) only: longitudinal force of the rail on the wheel, left wheel of wheelset 3; held over the step, the position moved on with wheelset3.vx" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset3.left.force_y" valueReference="115" description="Rail-state coupling (coupling = 1) only: lateral force of the rail on the wheel, left wheel of wheelset 3; held over the step, the position moved on with wheelset3.vx" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset3.left.force_z" valueReference="116" description="Rail-state coupling (coupling = 1) only: vertical force of the rail on the wheel (+ up: the wheel load), left wheel of wheelset 3; held over the step, the position moved on with wheelset3.vx" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset3.left.contact_x" valueReference="117" description="Rail-state coupling (coupling = 1) only: position of the wheel&apos;s contact point along the track, left wheel of wheelset 3; held over the step, the position moved on with wheelset3.vx" causality="input" variability="continuous">
      <Real unit="m" start="7.625"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset3.right.force_x" valueReference="118" description="Rail-state coupling (coupling = 1) only: longitudinal force of the rail on the wheel, right wheel of wheelset 3; held over the step, the position moved on with wheelset3.vx" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset3.right.force_y" valueReference="119" description="Rail-state coupling (coupling = 1) only: lateral force of the rail on the wheel, right wheel of wheelset 3; held over the step, the position moved on with wheelset3.vx" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset3.right.force_z" valueReference="120" description="Rail-state coupling (coupling = 1) only: vertical force of the rail on the wheel (+ up: the wheel load), right wheel of wheelset 3; held over the step, the position moved on with wheelset3.vx" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset3.right.contact_x" valueReference="121" description="Rail-state coupling (coupling = 1) only: position of the wheel&apos;s contact point along the track, right wheel of wheelset 3; held over the step, the position moved on with wheelset3.vx" causality="input" variability="continuous">
      <Real unit="m" start="7.625"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset4.left.force_x" valueReference="122" description="Rail-state coupling (coupling = 1) only: longitudinal force of the rail on the wheel, left wheel of wheelset 4; held over the step, the position moved on with wheelset4.vx" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset4.left.force_y" valueReference="123" description="Rail-state coupling (coupling = 1) only: lateral force of the rail on the wheel, left wheel of wheelset 4; held over the step, the position moved on with wheelset4.vx" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset4.left.force_z" valueReference="124" description="Rail-state coupling (coupling = 1) only: vertical force of the rail on the wheel (+ up: the wheel load), left wheel of wheelset 4; held over the step, the position moved on with wheelset4.vx" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset4.left.contact_x" valueReference="125" description="Rail-state coupling (coupling = 1) only: position of the wheel&apos;s contact point along the track, left wheel of wheelset 4; held over the step, the position moved on with wheelset4.vx" causality="input" variability="continuous">
      <Real unit="m" start="5.125"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset4.right.force_x" valueReference="126" description="Rail-state coupling (coupling = 1) only: longitudinal force of the rail on the wheel, right wheel of wheelset 4; held over the step, the position moved on with wheelset4.vx" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset4.right.force_y" valueReference="127" description="Rail-state coupling (coupling = 1) only: lateral force of the rail on the wheel, right wheel of wheelset 4; held over the step, the position moved on with wheelset4.vx" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset4.right.force_z" valueReference="128" description="Rail-state coupling (coupling = 1) only: vertical force of the rail on the wheel (+ up: the wheel load), right wheel of wheelset 4; held over the step, the position moved on with wheelset4.vx" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset4.right.contact_x" valueReference="129" description="Rail-state coupling (coupling = 1) only: position of the wheel&apos;s contact point along the track, right wheel of wheelset 4; held over the step, the position moved on with wheelset4.vx" causality="input" variability="continuous">
      <Real unit="m" start="5.125"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset1.left.surface_y" valueReference="130" description="Under the left wheel of wheelset 1 at the end of the step: lateral position of the rail surface (rail displacement plus irregularity)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset1.left.surface_z" valueReference="131" description="Under the left wheel of wheelset 1 at the end of the step: vertical position of the rail surface (rail displacement plus irregularity)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset1.left.surface_vy" valueReference="132" description="Under the left wheel of wheelset 1 at the end of the step: lateral velocity of the rail" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset1.left.surface_vz" valueReference="133" description="Under the left wheel of wheelset 1 at the end of the step: vertical velocity of the rail" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset1.left.surface_slope_y" valueReference="134" description="Under the left wheel of wheelset 1 at the end of the step: lateral slope of the rail surface along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset1.left.surface_slope_z" valueReference="135" description="Under the left wheel of wheelset 1 at the end of the step: vertical slope of the rail surface along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset1.right.surface_y" valueReference="136" description="Under the right wheel of wheelset 1 at the end of the step: lateral position of the rail surface (rail displacement plus irregularity)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset1.right.surface_z" valueReference="137" description="Under the right wheel of wheelset 1 at the end of the step: vertical position of the rail surface (rail displacement plus irregularity)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset1.right.surface_vy" valueReference="138" description="Under the right wheel of wheelset 1 at the end of the step: lateral velocity of the rail" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset1.right.surface_vz" valueReference="139" description="Under the right wheel of wheelset 1 at the end of the step: vertical velocity of the rail" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset1.right.surface_slope_y" valueReference="140" description="Under the right wheel of wheelset 1 at the end of the step: lateral slope of the rail surface along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset1.right.surface_slope_z" valueReference="141" description="Under the right wheel of wheelset 1 at the end of the step: vertical slope of the rail surface along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset1.Fx" valueReference="142" description="Wheel-rail wrench on wheelset 1: longitudinal force; track frame, about the wheelset centre, mean over the last step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset1.Fy" valueReference="143" description="Wheel-rail wrench on wheelset 1: lateral force, +y left; track frame, about the wheelset centre, mean over the last step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset1.Fz" valueReference="144" description="Wheel-rail wrench on wheelset 1: vertical force, +z up; track frame, about the wheelset centre, mean over the last step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset1.Mx" valueReference="145" description="Wheel-rail wrench on wheelset 1: moment about x; track frame, about the wheelset centre, mean over the last step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset1.My" valueReference="146" description="Wheel-rail wrench on wheelset 1: moment about y; track frame, about the wheelset centre, mean over the last step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset1.Mz" valueReference="147" description="Wheel-rail wrench on wheelset 1: moment about z; track frame, about the wheelset centre, mean over the last step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset1.left.Fx" valueReference="148" description="Force of the rail on the left wheel along x, mean over the last step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset1.left.Fy" valueReference="149" description="Force of the rail on the left wheel along y, mean over the last step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset1.left.Fz" valueReference="150" description="Force of the rail on the left wheel along z, mean over the last step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset1.left.Fz_peak" valueReference="151" description="Largest vertical force on the left wheel over the last step&apos;s substeps" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset1.left.compression" valueReference="152" description="Hertz compression of the left wheel at the end of the step (negative: the gap)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset1.left.creep_x" valueReference="153" description="Creepage x of the left wheel at the end of the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset1.left.creep_y" valueReference="154" description="Creepage y of the left wheel at the end of the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset1.left.spin" valueReference="155" description="Spin creepage of the left wheel at the end of the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset1.left.rail_z" valueReference="156" description="Vertical displacement of the left rail under the wheel at the end of the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset1.left.in_contact" valueReference="157" description="The left wheel touches its rail at the end of the step" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="wheelset1.right.Fx" valueReference="158" description="Force of the rail on the right wheel along x, mean over the last step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset1.right.Fy" valueReference="159" description="Force of the rail on the right wheel along y, mean over the last step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset1.right.Fz" valueReference="160" description="Force of the rail on the right wheel along z, mean over the last step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset1.right.Fz_peak" valueReference="161" description="Largest vertical force on the right wheel over the last step&apos;s substeps" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset1.right.compression" valueReference="162" description="Hertz compression of the right wheel at the end of the step (negative: the gap)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset1.right.creep_x" valueReference="163" description="Creepage x of the right wheel at the end of the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset1.right.creep_y" valueReference="164" description="Creepage y of the right wheel at the end of the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset1.right.spin" valueReference="165" description="Spin creepage of the right wheel at the end of the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset1.right.rail_z" valueReference="166" description="Vertical displacement of the right rail under the wheel at the end of the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset1.right.in_contact" valueReference="167" description="The right wheel touches its rail at the end of the step" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="wheelset2.left.surface_y" valueReference="168" description="Under the left wheel of wheelset 2 at the end of the step: lateral position of the rail surface (rail displacement plus irregularity)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset2.left.surface_z" valueReference="169" description="Under the left wheel of wheelset 2 at the end of the step: vertical position of the rail surface (rail displacement plus irregularity)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset2.left.surface_vy" valueReference="170" description="Under the left wheel of wheelset 2 at the end of the step: lateral velocity of the rail" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset2.left.surface_vz" valueReference="171" description="Under the left wheel of wheelset 2 at the end of the step: vertical velocity of the rail" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset2.left.surface_slope_y" valueReference="172" description="Under the left wheel of wheelset 2 at the end of the step: lateral slope of the rail surface along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset2.left.surface_slope_z" valueReference="173" description="Under the left wheel of wheelset 2 at the end of the step: vertical slope of the rail surface along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset2.right.surface_y" valueReference="174" description="Under the right wheel of wheelset 2 at the end of the step: lateral position of the rail surface (rail displacement plus irregularity)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset2.right.surface_z" valueReference="175" description="Under the right wheel of wheelset 2 at the end of the step: vertical position of the rail surface (rail displacement plus irregularity)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset2.right.surface_vy" valueReference="176" description="Under the right wheel of wheelset 2 at the end of the step: lateral velocity of the rail" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset2.right.surface_vz" valueReference="177" description="Under the right wheel of wheelset 2 at the end of the step: vertical velocity of the rail" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset2.right.surface_slope_y" valueReference="178" description="Under the right wheel of wheelset 2 at the end of the step: lateral slope of the rail surface along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset2.right.surface_slope_z" valueReference="179" description="Under the right wheel of wheelset 2 at the end of the step: vertical slope of the rail surface along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset2.Fx" valueReference="180" description="Wheel-rail wrench on wheelset 2: longitudinal force; track frame, about the wheelset centre, mean over the last step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset2.Fy" valueReference="181" description="Wheel-rail wrench on wheelset 2: lateral force, +y left; track frame, about the wheelset centre, mean over the last step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset2.Fz" valueReference="182" description="Wheel-rail wrench on wheelset 2: vertical force, +z up; track frame, about the wheelset centre, mean over the last step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset2.Mx" valueReference="183" description="Wheel-rail wrench on wheelset 2: moment about x; track frame, about the wheelset centre, mean over the last step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset2.My" valueReference="184" description="Wheel-rail wrench on wheelset 2: moment about y; track frame, about the wheelset centre, mean over the last step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset2.Mz" valueReference="185" description="Wheel-rail wrench on wheelset 2: moment about z; track frame, about the wheelset centre, mean over the last step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset2.left.Fx" valueReference="186" description="Force of the rail on the left wheel along x, mean over the last step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset2.left.Fy" valueReference="187" description="Force of the rail on the left wheel along y, mean over the last step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset2.left.Fz" valueReference="188" description="Force of the rail on the left wheel along z, mean over the last step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset2.left.Fz_peak" valueReference="189" description="Largest vertical force on the left wheel over the last step&apos;s substeps" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset2.left.compression" valueReference="190" description="Hertz compression of the left wheel at the end of the step (negative: the gap)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset2.left.creep_x" valueReference="191" description="Creepage x of the left wheel at the end of the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset2.left.creep_y" valueReference="192" description="Creepage y of the left wheel at the end of the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset2.left.spin" valueReference="193" description="Spin creepage of the left wheel at the end of the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset2.left.rail_z" valueReference="194" description="Vertical displacement of the left rail under the wheel at the end of the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset2.left.in_contact" valueReference="195" description="The left wheel touches its rail at the end of the step" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="wheelset2.right.Fx" valueReference="196" description="Force of the rail on the right wheel along x, mean over the last step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset2.right.Fy" valueReference="197" description="Force of the rail on the right wheel along y, mean over the last step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset2.right.Fz" valueReference="198" description="Force of the rail on the right wheel along z, mean over the last step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset2.right.Fz_peak" valueReference="199" description="Largest vertical force on the right wheel over the last step&apos;s substeps" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset2.right.compression" valueReference="200" description="Hertz compression of the right wheel at the end of the step (negative: the gap)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset2.right.creep_x" valueReference="201" description="Creepage x of the right wheel at the end of the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset2.right.creep_y" valueReference="202" description="Creepage y of the right wheel at the end of the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset2.right.spin" valueReference="203" description="Spin creepage of the right wheel at the end of the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset2.right.rail_z" valueReference="204" description="Vertical displacement of the right rail under the wheel at the end of the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset2.right.in_contact" valueReference="205" description="The right wheel touches its rail at the end of the step" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="wheelset3.left.surface_y" valueReference="206" description="Under the left wheel of wheelset 3 at the end of the step: lateral position of the rail surface (rail displacement plus irregularity)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset3.left.surface_z" valueReference="207" description="Under the left wheel of wheelset 3 at the end of the step: vertical position of the rail surface (rail displacement plus irregularity)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset3.left.surface_vy" valueReference="208" description="Under the left wheel of wheelset 3 at the end of the step: lateral velocity of the rail" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset3.left.surface_vz" valueReference="209" description="Under the left wheel of wheelset 3 at the end of the step: vertical velocity of the rail" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset3.left.surface_slope_y" valueReference="210" description="Under the left wheel of wheelset 3 at the end of the step: lateral slope of the rail surface along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset3.left.surface_slope_z" valueReference="211" description="Under the left wheel of wheelset 3 at the end of the step: vertical slope of the rail surface along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset3.right.surface_y" valueReference="212" description="Under the right wheel of wheelset 3 at the end of the step: lateral position of the rail surface (rail displacement plus irregularity)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset3.right.surface_z" valueReference="213" description="Under the right wheel of wheelset 3 at the end of the step: vertical position of the rail surface (rail displacement plus irregularity)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset3.right.surface_vy" valueReference="214" description="Under the right wheel of wheelset 3 at the end of the step: lateral velocity of the rail" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset3.right.surface_vz" valueReference="215" description="Under the right wheel of wheelset 3 at the end of the step: vertical velocity of the rail" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset3.right.surface_slope_y" valueReference="216" description="Under the right wheel of wheelset 3 at the end of the step: lateral slope of the rail surface along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset3.right.surface_slope_z" valueReference="217" description="Under the right wheel of wheelset 3 at the end of the step: vertical slope of the rail surface along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset3.Fx" valueReference="218" description="Wheel-rail wrench on wheelset 3: longitudinal force; track frame, about the wheelset centre, mean over the last step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset3.Fy" valueReference="219" description="Wheel-rail wrench on wheelset 3: lateral force, +y left; track frame, about the wheelset centre, mean over the last step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset3.Fz" valueReference="220" description="Wheel-rail wrench on wheelset 3: vertical force, +z up; track frame, about the wheelset centre, mean over the last step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset3.Mx" valueReference="221" description="Wheel-rail wrench on wheelset 3: moment about x; track frame, about the wheelset centre, mean over the last step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset3.My" valueReference="222" description="Wheel-rail wrench on wheelset 3: moment about y; track frame, about the wheelset centre, mean over the last step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset3.Mz" valueReference="223" description="Wheel-rail wrench on wheelset 3: moment about z; track frame, about the wheelset centre, mean over the last step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset3.left.Fx" valueReference="224" description="Force of the rail on the left wheel along x, mean over the last step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset3.left.Fy" valueReference="225" description="Force of the rail on the left wheel along y, mean over the last step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset3.left.Fz" valueReference="226" description="Force of the rail on the left wheel along z, mean over the last step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset3.left.Fz_peak" valueReference="227" description="Largest vertical force on the left wheel over the last step&apos;s substeps" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset3.left.compression" valueReference="228" description="Hertz compression of the left wheel at the end of the step (negative: the gap)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset3.left.creep_x" valueReference="229" description="Creepage x of the left wheel at the end of the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset3.left.creep_y" valueReference="230" description="Creepage y of the left wheel at the end of the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset3.left.spin" valueReference="231" description="Spin creepage of the left wheel at the end of the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset3.left.rail_z" valueReference="232" description="Vertical displacement of the left rail under the wheel at the end of the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset3.left.in_contact" valueReference="233" description="The left wheel touches its rail at the end of the step" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="wheelset3.right.Fx" valueReference="234" description="Force of the rail on the right wheel along x, mean over the last step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset3.right.Fy" valueReference="235" description="Force of the rail on the right wheel along y, mean over the last step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset3.right.Fz" valueReference="236" description="Force of the rail on the right wheel along z, mean over the last step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset3.right.Fz_peak" valueReference="237" description="Largest vertical force on the right wheel over the last step&apos;s substeps" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset3.right.compression" valueReference="238" description="Hertz compression of the right wheel at the end of the step (negative: the gap)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset3.right.creep_x" valueReference="239" description="Creepage x of the right wheel at the end of the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset3.right.creep_y" valueReference="240" description="Creepage y of the right wheel at the end of the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset3.right.spin" valueReference="241" description="Spin creepage of the right wheel at the end of the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset3.right.rail_z" valueReference="242" description="Vertical displacement of the right rail under the wheel at the end of the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset3.right.in_contact" valueReference="243" description="The right wheel touches its rail at the end of the step" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="wheelset4.left.surface_y" valueReference="244" description="Under the left wheel of wheelset 4 at the end of the step: lateral position of the rail surface (rail displacement plus irregularity)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset4.left.surface_z" valueReference="245" description="Under the left wheel of wheelset 4 at the end of the step: vertical position of the rail surface (rail displacement plus irregularity)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset4.left.surface_vy" valueReference="246" description="Under the left wheel of wheelset 4 at the end of the step: lateral velocity of the rail" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset4.left.surface_vz" valueReference="247" description="Under the left wheel of wheelset 4 at the end of the step: vertical velocity of the rail" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset4.left.surface_slope_y" valueReference="248" description="Under the left wheel of wheelset 4 at the end of the step: lateral slope of the rail surface along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset4.left.surface_slope_z" valueReference="249" description="Under the left wheel of wheelset 4 at the end of the step: vertical slope of the rail surface along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset4.right.surface_y" valueReference="250" description="Under the right wheel of wheelset 4 at the end of the step: lateral position of the rail surface (rail displacement plus irregularity)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset4.right.surface_z" valueReference="251" description="Under the right wheel of wheelset 4 at the end of the step: vertical position of the rail surface (rail displacement plus irregularity)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset4.right.surface_vy" valueReference="252" description="Under the right wheel of wheelset 4 at the end of the step: lateral velocity of the rail" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset4.right.surface_vz" valueReference="253" description="Under the right wheel of wheelset 4 at the end of the step: vertical velocity of the rail" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset4.right.surface_slope_y" valueReference="254" description="Under the right wheel of wheelset 4 at the end of the step: lateral slope of the rail surface along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset4.right.surface_slope_z" valueReference="255" description="Under the right wheel of wheelset 4 at the end of the step: vertical slope of the rail surface along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset4.Fx" valueReference="256" description="Wheel-rail wrench on wheelset 4: longitudinal force; track frame, about the wheelset centre, mean over the last step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset4.Fy" valueReference="257" description="Wheel-rail wrench on wheelset 4: lateral force, +y left; track frame, about the wheelset centre, mean over the last step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset4.Fz" valueReference="258" description="Wheel-rail wrench on wheelset 4: vertical force, +z up; track frame, about the wheelset centre, mean over the last step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset4.Mx" valueReference="259" description="Wheel-rail wrench on wheelset 4: moment about x; track frame, about the wheelset centre, mean over the last step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset4.My" valueReference="260" description="Wheel-rail wrench on wheelset 4: moment about y; track frame, about the wheelset centre, mean over the last step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset4.Mz" valueReference="261" description="Wheel-rail wrench on wheelset 4: moment about z; track frame, about the wheelset centre, mean over the last step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset4.left.Fx" valueReference="262" description="Force of the rail on the left wheel along x, mean over the last step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset4.left.Fy" valueReference="263" description="Force of the rail on the left wheel along y, mean over the last step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset4.left.Fz" valueReference="264" description="Force of the rail on the left wheel along z, mean over the last step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset4.left.Fz_peak" valueReference="265" description="Largest vertical force on the left wheel over the last step&apos;s substeps" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset4.left.compression" valueReference="266" description="Hertz compression of the left wheel at the end of the step (negative: the gap)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset4.left.creep_x" valueReference="267" description="Creepage x of the left wheel at the end of the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset4.left.creep_y" valueReference="268" description="Creepage y of the left wheel at the end of the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset4.left.spin" valueReference="269" description="Spin creepage of the left wheel at the end of the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset4.left.rail_z" valueReference="270" description="Vertical displacement of the left rail under the wheel at the end of the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset4.left.in_contact" valueReference="271" description="The left wheel touches its rail at the end of the step" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="wheelset4.right.Fx" valueReference="272" description="Force of the rail on the right wheel along x, mean over the last step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset4.right.Fy" valueReference="273" description="Force of the rail on the right wheel along y, mean over the last step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset4.right.Fz" valueReference="274" description="Force of the rail on the right wheel along z, mean over the last step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset4.right.Fz_peak" valueReference="275" description="Largest vertical force on the right wheel over the last step&apos;s substeps" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset4.right.compression" valueReference="276" description="Hertz compression of the right wheel at the end of the step (negative: the gap)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset4.right.creep_x" valueReference="277" description="Creepage x of the right wheel at the end of the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset4.right.creep_y" valueReference="278" description="Creepage y of the right wheel at the end of the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset4.right.spin" valueReference="279" description="Spin creepage of the right wheel at the end of the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset4.right.rail_z" valueReference="280" description="Vertical displacement of the right rail under the wheel at the end of the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset4.right.in_contact" valueReference="281" description="The right wheel touches its rail at the end of the step" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="energy.kinetic" valueReference="282" description="Kinetic energy of the track" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="energy.stored" valueReference="283" description="Strain, hourglass and contact energy stored in the track" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="energy.external_work" valueReference="284" description="Work done on the track by the wheels since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="energy.dissipated" valueReference="285" description="Energy dissipated in the track since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="positionA.z" valueReference="286" description="Position A (slab end over the plate end nearest the heave crest, paper Figure 7): vertical displacement from the undeformed mesh, end of step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="positionA.z_running" valueReference="287" description="Position A vertical displacement relative to the start of running (t = start time), end of step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="positionA.az" valueReference="288" description="Position A vertical acceleration of the step&apos;s last substep (unfiltered)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="positionA.az_step" valueReference="289" description="Position A vertical acceleration averaged over the step: velocity change / h" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="positionB.pressure" valueReference="290" description="Position B: largest plate-subgrade contact pressure k_s*&lt;-gap&gt; over every support node with a start gap (the contact-loss zone) and over the step&apos;s substeps" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="positionB.pressure_damped" valueReference="291" description="Position B: the same with the subgrade dashpot term" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="positionB.x" valueReference="292" description="Position B: where along the track the largest elastic pressure of the step occurred (0: the zone stayed open)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="positionB.time" valueReference="293" description="Position B: when in the step it occurred" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="positionB.deepest_pressure" valueReference="294" description="Contact pressure at the support node with the deepest start gap, end of step" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="plate.stress_crest" valueReference="295" description="Foundation plate at the heave crest: longitudinal stress sigma_xx on its top surface at the track centre line (+ tension), end of step" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="track.substep" valueReference="296" description="The explicit substep of the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="131" dependencies=""/>
      <Unknown index="132" dependencies=""/>
      <Unknown index="133" dependencies=""/>
      <Unknown index="134" dependencies=""/>
      <Unknown index="135" dependencies=""/>
      <Unknown index="136" dependencies=""/>
      <Unknown index="137" dependencies=""/>
      <Unknown index="138" dependencies=""/>
      <Unknown index="139" dependencies=""/>
      <Unknown index="140" dependencies=""/>
      <Unknown index="141" dependencies=""/>
      <Unknown index="142" dependencies=""/>
      <Unknown index="143" dependencies=""/>
      <Unknown index="144" dependencies=""/>
      <Unknown index="145" dependencies=""/>
      <Unknown index="146" dependencies=""/>
      <Unknown index="147" dependencies=""/>
      <Unknown index="148" dependencies=""/>
      <Unknown index="149" dependencies=""/>
      <Unknown index="150" dependencies=""/>
      <Unknown index="151" dependencies=""/>
      <Unknown index="152" dependencies=""/>
      <Unknown index="153" dependencies=""/>
      <Unknown index="154" dependencies=""/>
      <Unknown index="155" dependencies=""/>
      <Unknown index="156" dependencies=""/>
      <Unknown index="157" dependencies=""/>
      <Unknown index="158" dependencies=""/>
      <Unknown index="159" dependencies=""/>
      <Unknown index="160" dependencies=""/>
      <Unknown index="161" dependencies=""/>
      <Unknown index="162" dependencies=""/>
      <Unknown index="163" dependencies=""/>
      <Unknown index="164" dependencies=""/>
      <Unknown index="165" dependencies=""/>
      <Unknown index="166" dependencies=""/>
      <Unknown index="167" dependencies=""/>
      <Unknown index="168" dependencies=""/>
      <Unknown index="169" dependencies=""/>
      <Unknown index="170" dependencies=""/>
      <Unknown index="171" dependencies=""/>
      <Unknown index="172" dependencies=""/>
      <Unknown index="173" dependencies=""/>
      <Unknown index="174" dependencies=""/>
      <Unknown index="175" dependencies=""/>
      <Unknown index="176" dependencies=""/>
      <Unknown index="177" dependencies=""/>
      <Unknown index="178" dependencies=""/>
      <Unknown index="179" dependencies=""/>
      <Unknown index="180" dependencies=""/>
      <Unknown index="181" dependencies=""/>
      <Unknown index="182" dependencies=""/>
      <Unknown index="183" dependencies=""/>
      <Unknown index="184" dependencies=""/>
      <Unknown index="185" dependencies=""/>
      <Unknown index="186" dependencies=""/>
      <Unknown index="187" dependencies=""/>
      <Unknown index="188" dependencies=""/>
      <Unknown index="189" dependencies=""/>
      <Unknown index="190" dependencies=""/>
      <Unknown index="191" dependencies=""/>
      <Unknown index="192" dependencies=""/>
      <Unknown index="193" dependencies=""/>
      <Unknown index="194" dependencies=""/>
      <Unknown index="195" dependencies=""/>
      <Unknown index="196" dependencies=""/>
      <Unknown index="197" dependencies=""/>
      <Unknown index="198" dependencies=""/>
      <Unknown index="199" dependencies=""/>
      <Unknown index="200" dependencies=""/>
      <Unknown index="201" dependencies=""/>
      <Unknown index="202" dependencies=""/>
      <Unknown index="203" dependencies=""/>
      <Unknown index="204" dependencies=""/>
      <Unknown index="205" dependencies=""/>
      <Unknown index="206" dependencies=""/>
      <Unknown index="207" dependencies=""/>
      <Unknown index="208" dependencies=""/>
      <Unknown index="209" dependencies=""/>
      <Unknown index="210" dependencies=""/>
      <Unknown index="211" dependencies=""/>
      <Unknown index="212" dependencies=""/>
      <Unknown index="213" dependencies=""/>
      <Unknown index="214" dependencies=""/>
      <Unknown index="215" dependencies=""/>
      <Unknown index="216" dependencies=""/>
      <Unknown index="217" dependencies=""/>
      <Unknown index="218" dependencies=""/>
      <Unknown index="219" dependencies=""/>
      <Unknown index="220" dependencies=""/>
      <Unknown index="221" dependencies=""/>
      <Unknown index="222" dependencies=""/>
      <Unknown index="223" dependencies=""/>
      <Unknown index="224" dependencies=""/>
      <Unknown index="225" dependencies=""/>
      <Unknown index="226" dependencies=""/>
      <Unknown index="227" dependencies=""/>
      <Unknown index="228" dependencies=""/>
      <Unknown index="229" dependencies=""/>
      <Unknown index="230" dependencies=""/>
      <Unknown index="231" dependencies=""/>
      <Unknown index="232" dependencies=""/>
      <Unknown index="233" dependencies=""/>
      <Unknown index="234" dependencies=""/>
      <Unknown index="235" dependencies=""/>
      <Unknown index="236" dependencies=""/>
      <Unknown index="237" dependencies=""/>
      <Unknown index="238" dependencies=""/>
      <Unknown index="239" dependencies=""/>
      <Unknown index="240" dependencies=""/>
      <Unknown index="241" dependencies=""/>
      <Unknown index="242" dependencies=""/>
      <Unknown index="243" dependencies=""/>
      <Unknown index="244" dependencies=""/>
      <Unknown index="245" dependencies=""/>
      <Unknown index="246" dependencies=""/>
      <Unknown index="247" dependencies=""/>
      <Unknown index="248" dependencies=""/>
      <Unknown index="249" dependencies=""/>
      <Unknown index="250" dependencies=""/>
      <Unknown index="251" dependencies=""/>
      <Unknown index="252" dependencies=""/>
      <Unknown index="253" dependencies=""/>
      <Unknown index="254" dependencies=""/>
      <Unknown index="255" dependencies=""/>
      <Unknown index="256" dependencies=""/>
      <Unknown index="257" dependencies=""/>
      <Unknown index="258" dependencies=""/>
      <Unknown index="259" dependencies=""/>
      <Unknown index="260" dependencies=""/>
      <Unknown index="261" dependencies=""/>
      <Unknown index="262" dependencies=""/>
      <Unknown index="263" dependencies=""/>
      <Unknown index="264" dependencies=""/>
      <Unknown index="265" dependencies=""/>
      <Unknown index="266" dependencies=""/>
      <Unknown index="267" dependencies=""/>
      <Unknown index="268" dependencies=""/>
      <Unknown index="269" dependencies=""/>
      <Unknown index="270" dependencies=""/>
      <Unknown index="271" dependencies=""/>
      <Unknown index="272" dependencies=""/>
      <Unknown index="273" dependencies=""/>
      <Unknown index="274" dependencies=""/>
      <Unknown index="275" dependencies=""/>
      <Unknown index="276" dependencies=""/>
      <Unknown index="277" dependencies=""/>
      <Unknown index="278" dependencies=""/>
      <Unknown index="279" dependencies=""/>
      <Unknown index="280" dependencies=""/>
      <Unknown index="281" dependencies=""/>
      <Unknown index="282" dependencies=""/>
      <Unknown index="283" dependencies=""/>
      <Unknown index="284" dependencies=""/>
      <Unknown index="285" dependencies=""/>
      <Unknown index="286" dependencies=""/>
      <Unknown index="287" dependencies=""/>
      <Unknown index="288" dependencies=""/>
      <Unknown index="289" dependencies=""/>
      <Unknown index="290" dependencies=""/>
      <Unknown index="291" dependencies=""/>
      <Unknown index="292" dependencies=""/>
      <Unknown index="293" dependencies=""/>
      <Unknown index="294" dependencies=""/>
      <Unknown index="295" dependencies=""/>
      <Unknown index="296" dependencies=""/>
      <Unknown index="297" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="131"/>
      <Unknown index="132"/>
      <Unknown index="133"/>
      <Unknown index="134"/>
      <Unknown index="135"/>
      <Unknown index="136"/>
      <Unknown index="137"/>
      <Unknown index="138"/>
      <Unknown index="139"/>
      <Unknown index="140"/>
      <Unknown index="141"/>
      <Unknown index="142"/>
      <Unknown index="143"/>
      <Unknown index="144"/>
      <Unknown index="145"/>
      <Unknown index="146"/>
      <Unknown index="147"/>
      <Unknown index="148"/>
      <Unknown index="149"/>
      <Unknown index="150"/>
      <Unknown index="151"/>
      <Unknown index="152"/>
      <Unknown index="153"/>
      <Unknown index="154"/>
      <Unknown index="155"/>
      <Unknown index="156"/>
      <Unknown index="157"/>
      <Unknown index="158"/>
      <Unknown index="159"/>
      <Unknown index="160"/>
      <Unknown index="161"/>
      <Unknown index="162"/>
      <Unknown index="163"/>
      <Unknown index="164"/>
      <Unknown index="165"/>
      <Unknown index="166"/>
      <Unknown index="167"/>
      <Unknown index="168"/>
      <Unknown index="169"/>
      <Unknown index="170"/>
      <Unknown index="171"/>
      <Unknown index="172"/>
      <Unknown index="173"/>
      <Unknown index="174"/>
      <Unknown index="175"/>
      <Unknown index="176"/>
      <Unknown index="177"/>
      <Unknown index="178"/>
      <Unknown index="179"/>
      <Unknown index="180"/>
      <Unknown index="181"/>
      <Unknown index="182"/>
      <Unknown index="183"/>
      <Unknown index="184"/>
      <Unknown index="185"/>
      <Unknown index="186"/>
      <Unknown index="187"/>
      <Unknown index="188"/>
      <Unknown index="189"/>
      <Unknown index="190"/>
      <Unknown index="191"/>
      <Unknown index="192"/>
      <Unknown index="193"/>
      <Unknown index="194"/>
      <Unknown index="195"/>
      <Unknown index="196"/>
      <Unknown index="197"/>
      <Unknown index="198"/>
      <Unknown index="199"/>
      <Unknown index="200"/>
      <Unknown index="201"/>
      <Unknown index="202"/>
      <Unknown index="203"/>
      <Unknown index="204"/>
      <Unknown index="205"/>
      <Unknown index="206"/>
      <Unknown index="207"/>
      <Unknown index="208"/>
      <Unknown index="209"/>
      <Unknown index="210"/>
      <Unknown index="211"/>
      <Unknown index="212"/>
      <Unknown index="213"/>
      <Unknown index="214"/>
      <Unknown index="215"/>
      <Unknown index="216"/>
      <Unknown index="217"/>
      <Unknown index="218"/>
      <Unknown index="219"/>
      <Unknown index="220"/>
      <Unknown index="221"/>
      <Unknown index="222"/>
      <Unknown index="223"/>
      <Unknown index="224"/>
      <Unknown index="225"/>
      <Unknown index="226"/>
      <Unknown index="227"/>
      <Unknown index="228"/>
      <Unknown index="229"/>
      <Unknown index="230"/>
      <Unknown index="231"/>
      <Unknown index="232"/>
      <Unknown index="233"/>
      <Unknown index="234"/>
      <Unknown index="235"/>
      <Unknown index="236"/>
      <Unknown index="237"/>
      <Unknown index="238"/>
      <Unknown index="239"/>
      <Unknown index="240"/>
      <Unknown index="241"/>
      <Unknown index="242"/>
      <Unknown index="243"/>
      <Unknown index="244"/>
      <Unknown index="245"/>
      <Unknown index="246"/>
      <Unknown index="247"/>
      <Unknown index="248"/>
      <Unknown index="249"/>
      <Unknown index="250"/>
      <Unknown index="251"/>
      <Unknown index="252"/>
      <Unknown index="253"/>
      <Unknown index="254"/>
      <Unknown index="255"/>
      <Unknown index="256"/>
      <Unknown index="257"/>
      <Unknown index="258"/>
      <Unknown index="259"/>
      <Unknown index="260"/>
      <Unknown index="261"/>
      <Unknown index="262"/>
      <Unknown index="263"/>
      <Unknown index="264"/>
      <Unknown index="265"/>
      <Unknown index="266"/>
      <Unknown index="267"/>
      <Unknown index="268"/>
      <Unknown index="269"/>
      <Unknown index="270"/>
      <Unknown index="271"/>
      <Unknown index="272"/>
      <Unknown index="273"/>
      <Unknown index="274"/>
      <Unknown index="275"/>
      <Unknown index="276"/>
      <Unknown index="277"/>
      <Unknown index="278"/>
      <Unknown index="279"/>
      <Unknown index="280"/>
      <Unknown index="281"/>
      <Unknown index="282"/>
      <Unknown index="283"/>
      <Unknown index="284"/>
      <Unknown index="285"/>
      <Unknown index="286"/>
      <Unknown index="287"/>
      <Unknown index="288"/>
      <Unknown index="289"/>
      <Unknown index="290"/>
      <Unknown index="291"/>
      <Unknown index="292"/>
      <Unknown index="293"/>
      <Unknown index="294"/>
      <Unknown index="295"/>
      <Unknown index="296"/>
      <Unknown index="297"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
