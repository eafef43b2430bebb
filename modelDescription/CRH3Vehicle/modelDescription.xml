<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="CRH3Vehicle" guid="{f3b43865-0463-5720-8168-016a4264e0fa}" description="38-DOF CRH3 high-speed vehicle (Gao et al. 2020, Table 1): car body, two bogies, four wheelsets, primary and secondary suspension; inputs are the wheel-rail wrenches on the wheelsets" author="frost-heave vehicle-track project" version="0.1.0" generationTool="fmi2-export 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="CRH3Vehicle" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="kg"><BaseUnit kg="1"/></Unit>
    <Unit name="rad"><BaseUnit rad="1"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="m/s2"><BaseUnit m="1" s="-2"/></Unit>
    <Unit name="rad/s"><BaseUnit s="-1" rad="1"/></Unit>
    <Unit name="rad/s2"><BaseUnit s="-2" rad="1"/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
    <Unit name="N.m"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="kg.m2"><BaseUnit kg="1" m="2"/></Unit>
    <Unit name="N/m"><BaseUnit kg="1" s="-2"/></Unit>
    <Unit name="N.s/m"><BaseUnit kg="1" s="-1"/></Unit>
    <Unit name="N.m/rad"><BaseUnit kg="1" m="2" s="-2" rad="-1"/></Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusWarning" description="Messages with status fmi2Warning"/>
    <Category name="logStatusDiscard" description="Messages with status fmi2Discard"/>
    <Category name="logStatusError" description="Messages with status fmi2Error (always logged)"/>
    <Category name="logStatusFatal" description="Messages with status fmi2Fatal (always logged)"/>
    <Category name="logCalls" description="Every FMI function call from the master"/>
    <Category name="logInfo" description="Informational messages of the model (e.g. the computed static equilibrium)"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="2.0" stepSize="0.0001"/>
  <ModelVariables>
    <ScalarVariable name="carbody.mass" valueReference="0" description="Car-body mass [kg] (default 48,000, Table 1)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="1.0" max="1000000.0" start="48000.0"/>
    </ScalarVariable>
    <ScalarVariable name="bogie.mass" valueReference="1" description="Bogie-frame mass [kg] (default 3,200, Table 1)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="1.0" max="100000.0" start="3200.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset.mass" valueReference="2" description="Wheelset mass [kg] (default 2,400, Table 1)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="1.0" max="100000.0" start="2400.0"/>
    </ScalarVariable>
    <ScalarVariable name="carbody.Ixx" valueReference="3" description="Car-body roll inertia [kg·m²] (default 1.15e5, Table 1)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1.0" max="100000000.0" start="115000.0"/>
    </ScalarVariable>
    <ScalarVariable name="carbody.Iyy" valueReference="4" description="Car-body pitch inertia [kg·m²] (default 2.70e6: Table 1 prints 2.70e5, railway-data.md §2 explains the physical reading)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1.0" max="100000000.0" start="2700000.0"/>
    </ScalarVariable>
    <ScalarVariable name="carbody.Izz" valueReference="5" description="Car-body yaw inertia [kg·m²] (default 2.70e6, as for pitch)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1.0" max="100000000.0" start="2700000.0"/>
    </ScalarVariable>
    <ScalarVariable name="bogie.Ixx" valueReference="6" description="Bogie-frame roll inertia [kg·m²] (default 3,200, Table 1)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1.0" max="10000000.0" start="3200.0"/>
    </ScalarVariable>
    <ScalarVariable name="bogie.Iyy" valueReference="7" description="Bogie-frame pitch inertia [kg·m²] (default 7,200, Table 1)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1.0" max="10000000.0" start="7200.0"/>
    </ScalarVariable>
    <ScalarVariable name="bogie.Izz" valueReference="8" description="Bogie-frame yaw inertia [kg·m²] (default 6,800, Table 1)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1.0" max="10000000.0" start="6800.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset.Ixx" valueReference="9" description="Wheelset roll inertia [kg·m²] (default 1,200, Table 1)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1.0" max="1000000.0" start="1200.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset.Iyy" valueReference="10" description="Wheelset spin inertia about the axle [kg·m²] (default 120; not in Table 1 [L]: order of published wheelset data sets, e.g. the Manchester benchmark vehicle&apos;s ≈ 1.1e2)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1.0" max="1000000.0" start="120.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset.Izz" valueReference="11" description="Wheelset yaw inertia [kg·m²] (default 1,200, Table 1)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1.0" max="1000000.0" start="1200.0"/>
    </ScalarVariable>
    <ScalarVariable name="primary.kx" valueReference="12" description="Primary longitudinal stiffness per axle box [N/m] (default 9.00e6, Table 1)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1.0" max="1000000000000.0" start="9000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="primary.ky" valueReference="13" description="Primary lateral stiffness per axle box [N/m] (default 3.00e6, Table 1)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1.0" max="1000000000000.0" start="3000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="primary.kz" valueReference="14" description="Primary vertical stiffness per axle box [N/m] (default 1.04e6, Table 1)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1.0" max="1000000000000.0" start="1040000.0"/>
    </ScalarVariable>
    <ScalarVariable name="primary.cx" valueReference="15" description="Primary longitudinal damping per axle box [N·s/m] (default 0, Table 1)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="primary.cy" valueReference="16" description="Primary lateral damping per axle box [N·s/m] (default 0, Table 1)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="primary.cz" valueReference="17" description="Primary vertical damping per axle box [N·s/m] (default 45e3, Table 1)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="1000000000000.0" start="45000.0"/>
    </ScalarVariable>
    <ScalarVariable name="secondary.kx" valueReference="18" description="Secondary longitudinal stiffness per air spring [N/m] (default 0.24e6, Table 1)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1.0" max="1000000000000.0" start="240000.0"/>
    </ScalarVariable>
    <ScalarVariable name="secondary.ky" valueReference="19" description="Secondary lateral stiffness per air spring [N/m] (default 0.24e6, Table 1)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1.0" max="1000000000000.0" start="240000.0"/>
    </ScalarVariable>
    <ScalarVariable name="secondary.kz" valueReference="20" description="Secondary vertical stiffness per air spring [N/m] (default 0.40e6, Table 1)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1.0" max="1000000000000.0" start="400000.0"/>
    </ScalarVariable>
    <ScalarVariable name="secondary.cx" valueReference="21" description="Secondary longitudinal damping per side [N·s/m] (default 500e3, Table 1), acting in the yaw dampers (railway-data.md §2: Table 1&apos;s 500 kN·s/m likely stands for them); the slope of the linear yaw-damper law." causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="1000000000000.0" start="500000.0"/>
    </ScalarVariable>
    <ScalarVariable name="secondary.cy" valueReference="22" description="Secondary lateral damping per air spring [N·s/m] (default 30e3, Table 1)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="1000000000000.0" start="30000.0"/>
    </ScalarVariable>
    <ScalarVariable name="secondary.cz" valueReference="23" description="Secondary vertical damping per side [N·s/m] (default 50e3, Table 1), in the vertical dampers." causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="1000000000000.0" start="50000.0"/>
    </ScalarVariable>
    <ScalarVariable name="geometry.axle_distance" valueReference="24" description="Distance between the two wheelsets of a bogie [m] (default 2.50, Table 1)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.01" max="10.0" start="2.5"/>
    </ScalarVariable>
    <ScalarVariable name="geometry.bogie_distance" valueReference="25" description="Distance between the bogie pivots [m] (default 17.375, Table 1)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.01" max="40.0" start="17.375"/>
    </ScalarVariable>
    <ScalarVariable name="geometry.wheel_radius" valueReference="26" description="Nominal wheel rolling radius r0 [m] (default 0.46, Table 1)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.01" max="1.0" start="0.46"/>
    </ScalarVariable>
    <ScalarVariable name="geometry.carbody_cg_height" valueReference="27" description="Car-body centre-of-gravity height above the rail top [m] (default 1.6, range 1.5–1.8, railway-data.md §2 [L])." causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.01" max="5.0" start="1.6"/>
    </ScalarVariable>
    <ScalarVariable name="geometry.bogie_cg_height" valueReference="28" description="Bogie-frame centre-of-gravity height above the rail top [m] (default 0.50, railway-data.md §2 [M])." causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.01" max="2.0" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="geometry.primary_half_spacing" valueReference="29" description="Half lateral spacing of primary springs and dampers [m] (default 1.0, railway-data.md §2 [M])." causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.01" max="2.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="geometry.secondary_half_spacing" valueReference="30" description="Half lateral spacing of the air springs [m] (default 1.0, range 1.0–1.23, railway-data.md §2 [L])." causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.01" max="2.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="geometry.vertical_damper_half_spacing" valueReference="31" description="Half lateral spacing of the secondary vertical dampers [m] (default 1.32, railway-data.md §2 [L])." causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.01" max="2.0" start="1.32"/>
    </ScalarVariable>
    <ScalarVariable name="geometry.yaw_damper_half_spacing" valueReference="32" description="Half lateral spacing of the yaw dampers [m] (default 1.3, railway-data.md §2 [M/L])." causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.01" max="2.0" start="1.3"/>
    </ScalarVariable>
    <ScalarVariable name="geometry.secondary_top_height" valueReference="33" description="Height of the secondary suspension&apos;s upper attachment (car body side) above the rail top [m] (default 0.95, range 0.9–1.0, railway-data.md §2 [M])." causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.01" max="3.0" start="0.95"/>
    </ScalarVariable>
    <ScalarVariable name="geometry.secondary_bottom_height" valueReference="34" description="Height of the secondary suspension&apos;s lower attachment (bogie side), also of the yaw dampers and the lateral bump stop, above the rail top [m] (default 0.70, range 0.63–0.8, railway-data.md §2 [M])." causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.01" max="3.0" start="0.7"/>
    </ScalarVariable>
    <ScalarVariable name="secondary.anti_roll_stiffness" valueReference="35" description="Anti-roll bar torsional stiffness per bogie [N·m/rad] (default 2.5e6, railway-data.md §2 generic [M/L])." causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="0.0" max="1000000000000.0" start="2500000.0"/>
    </ScalarVariable>
    <ScalarVariable name="secondary.lateral_stop_clearance" valueReference="36" description="Free lateral clearance of the secondary lateral bump stop per bogie [m] (default 0.04; no source in railway-data.md, engineering estimate [L]; inactive in static and small-amplitude runs)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="1.0" start="0.04"/>
    </ScalarVariable>
    <ScalarVariable name="secondary.lateral_stop_stiffness" valueReference="37" description="Stiffness of the secondary lateral bump stop beyond its clearance [N/m] (default 5e6, engineering estimate [L])." causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0.0" max="1000000000000.0" start="5000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="gravity" valueReference="38" description="Gravitational acceleration [m/s²] (default 9.81, the value behind the data sheet&apos;s 78.48 kN per wheel)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="0.0" max="100.0" start="9.81"/>
    </ScalarVariable>
    <ScalarVariable name="speed" valueReference="39" description="Running speed [m/s] (default 83.33 = 300 km/h, the paper&apos;s case)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="0.0" max="150.0" start="83.33"/>
    </ScalarVariable>
    <ScalarVariable name="x0" valueReference="40" description="Initial longitudinal track position of wheelset 1 [m] (default 25.0: the whole vehicle starts on the paper&apos;s 120 m model with 5 m to spare behind the last wheelset)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="25.0"/>
    </ScalarVariable>
    <ScalarVariable name="secondary.yaw_damper_curve" valueReference="41" description="Yaw-damper law: 0 = linear with secondary.cx (Table 1), 1 = generic EMU curve of railway-data.md §2" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="levelling" valueReference="42" description="Suspension levelling: true = air springs and primary springs set so that car body and bogie frames sit at their design heights in static equilibrium; false = unloaded spring lengths at the design pose (car body sags 0.358 m)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="initial.carbody.x" valueReference="43" description="Initial carbody.x offset from the static equilibrium (free-decay tests; default 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial.carbody.x_rate" valueReference="44" description="Initial rate of carbody.x (default 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial.carbody.y" valueReference="45" description="Initial carbody.y offset from the static equilibrium (free-decay tests; default 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial.carbody.y_rate" valueReference="46" description="Initial rate of carbody.y (default 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial.carbody.z" valueReference="47" description="Initial carbody.z offset from the static equilibrium (free-decay tests; default 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial.carbody.z_rate" valueReference="48" description="Initial rate of carbody.z (default 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial.carbody.roll" valueReference="49" description="Initial carbody.roll offset from the static equilibrium (free-decay tests; default 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial.carbody.roll_rate" valueReference="50" description="Initial rate of carbody.roll (default 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial.carbody.pitch" valueReference="51" description="Initial carbody.pitch offset from the static equilibrium (free-decay tests; default 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial.carbody.pitch_rate" valueReference="52" description="Initial rate of carbody.pitch (default 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial.carbody.yaw" valueReference="53" description="Initial carbody.yaw offset from the static equilibrium (free-decay tests; default 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial.carbody.yaw_rate" valueReference="54" description="Initial rate of carbody.yaw (default 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial.bogie1.x" valueReference="55" description="Initial bogie1.x offset from the static equilibrium (free-decay tests; default 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial.bogie1.x_rate" valueReference="56" description="Initial rate of bogie1.x (default 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial.bogie1.y" valueReference="57" description="Initial bogie1.y offset from the static equilibrium (free-decay tests; default 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial.bogie1.y_rate" valueReference="58" description="Initial rate of bogie1.y (default 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial.bogie1.z" valueReference="59" description="Initial bogie1.z offset from the static equilibrium (free-decay tests; default 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial.bogie1.z_rate" valueReference="60" description="Initial rate of bogie1.z (default 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial.bogie1.roll" valueReference="61" description="Initial bogie1.roll offset from the static equilibrium (free-decay tests; default 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial.bogie1.roll_rate" valueReference="62" description="Initial rate of bogie1.roll (default 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial.bogie1.pitch" valueReference="63" description="Initial bogie1.pitch offset from the static equilibrium (free-decay tests; default 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial.bogie1.pitch_rate" valueReference="64" description="Initial rate of bogie1.pitch (default 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial.bogie1.yaw" valueReference="65" description="Initial bogie1.yaw offset from the static equilibrium (free-decay tests; default 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial.bogie1.yaw_rate" valueReference="66" description="Initial rate of bogie1.yaw (default 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial.bogie2.x" valueReference="67" description="Initial bogie2.x offset from the static equilibrium (free-decay tests; default 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial.bogie2.x_rate" valueReference="68" description="Initial rate of bogie2.x (default 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial.bogie2.y" valueReference="69" description="Initial bogie2.y offset from the static equilibrium (free-decay tests; default 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial.bogie2.y_rate" valueReference="70" description="Initial rate of bogie2.y (default 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial.bogie2.z" valueReference="71" description="Initial bogie2.z offset from the static equilibrium (free-decay tests; default 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial.bogie2.z_rate" valueReference="72" description="Initial rate of bogie2.z (default 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial.bogie2.roll" valueReference="73" description="Initial bogie2.roll offset from the static equilibrium (free-decay tests; default 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial.bogie2.roll_rate" valueReference="74" description="Initial rate of bogie2.roll (default 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial.bogie2.pitch" valueReference="75" description="Initial bogie2.pitch offset from the static equilibrium (free-decay tests; default 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial.bogie2.pitch_rate" valueReference="76" description="Initial rate of bogie2.pitch (default 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial.bogie2.yaw" valueReference="77" description="Initial bogie2.yaw offset from the static equilibrium (free-decay tests; default 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial.bogie2.yaw_rate" valueReference="78" description="Initial rate of bogie2.yaw (default 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial.wheelset1.y" valueReference="79" description="Initial wheelset1.y offset from the static equilibrium (free-decay tests; default 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial.wheelset1.y_rate" valueReference="80" description="Initial rate of wheelset1.y (default 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial.wheelset1.z" valueReference="81" description="Initial wheelset1.z offset from the static equilibrium (free-decay tests; default 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial.wheelset1.z_rate" valueReference="82" description="Initial rate of wheelset1.z (default 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial.wheelset1.roll" valueReference="83" description="Initial wheelset1.roll offset from the static equilibrium (free-decay tests; default 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial.wheelset1.roll_rate" valueReference="84" description="Initial rate of wheelset1.roll (default 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial.wheelset1.spin" valueReference="85" description="Initial wheelset1.spin offset from the static equilibrium (free-decay tests; default 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial.wheelset1.spin_rate" valueReference="86" description="Initial rate of wheelset1.spin (default 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial.wheelset1.yaw" valueReference="87" description="Initial wheelset1.yaw offset from the static equilibrium (free-decay tests; default 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial.wheelset1.yaw_rate" valueReference="88" description="Initial rate of wheelset1.yaw (default 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial.wheelset2.y" valueReference="89" description="Initial wheelset2.y offset from the static equilibrium (free-decay tests; default 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial.wheelset2.y_rate" valueReference="90" description="Initial rate of wheelset2.y (default 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial.wheelset2.z" valueReference="91" description="Initial wheelset2.z offset from the static equilibrium (free-decay tests; default 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial.wheelset2.z_rate" valueReference="92" description="Initial rate of wheelset2.z (default 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial.wheelset2.roll" valueReference="93" description="Initial wheelset2.roll offset from the static equilibrium (free-decay tests; default 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial.wheelset2.roll_rate" valueReference="94" description="Initial rate of wheelset2.roll (default 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial.wheelset2.spin" valueReference="95" description="Initial wheelset2.spin offset from the static equilibrium (free-decay tests; default 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial.wheelset2.spin_rate" valueReference="96" description="Initial rate of wheelset2.spin (default 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial.wheelset2.yaw" valueReference="97" description="Initial wheelset2.yaw offset from the static equilibrium (free-decay tests; default 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial.wheelset2.yaw_rate" valueReference="98" description="Initial rate of wheelset2.yaw (default 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial.wheelset3.y" valueReference="99" description="Initial wheelset3.y offset from the static equilibrium (free-decay tests; default 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial.wheelset3.y_rate" valueReference="100" description="Initial rate of wheelset3.y (default 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial.wheelset3.z" valueReference="101" description="Initial wheelset3.z offset from the static equilibrium (free-decay tests; default 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial.wheelset3.z_rate" valueReference="102" description="Initial rate of wheelset3.z (default 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial.wheelset3.roll" valueReference="103" description="Initial wheelset3.roll offset from the static equilibrium (free-decay tests; default 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial.wheelset3.roll_rate" valueReference="104" description="Initial rate of wheelset3.roll (default 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial.wheelset3.spin" valueReference="105" description="Initial wheelset3.spin offset from the static equilibrium (free-decay tests; default 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial.wheelset3.spin_rate" valueReference="106" description="Initial rate of wheelset3.spin (default 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial.wheelset3.yaw" valueReference="107" description="Initial wheelset3.yaw offset from the static equilibrium (free-decay tests; default 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial.wheelset3.yaw_rate" valueReference="108" description="Initial rate of wheelset3.yaw (default 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial.wheelset4.y" valueReference="109" description="Initial wheelset4.y offset from the static equilibrium (free-decay tests; default 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial.wheelset4.y_rate" valueReference="110" description="Initial rate of wheelset4.y (default 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial.wheelset4.z" valueReference="111" description="Initial wheelset4.z offset from the static equilibrium (free-decay tests; default 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial.wheelset4.z_rate" valueReference="112" description="Initial rate of wheelset4.z (default 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial.wheelset4.roll" valueReference="113" description="Initial wheelset4.roll offset from the static equilibrium (free-decay tests; default 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial.wheelset4.roll_rate" valueReference="114" description="Initial rate of wheelset4.roll (default 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial.wheelset4.spin" valueReference="115" description="Initial wheelset4.spin offset from the static equilibrium (free-decay tests; default 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial.wheelset4.spin_rate" valueReference="116" description="Initial rate of wheelset4.spin (default 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial.wheelset4.yaw" valueReference="117" description="Initial wheelset4.yaw offset from the static equilibrium (free-decay tests; default 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial.wheelset4.yaw_rate" valueReference="118" description="Initial rate of wheelset4.yaw (default 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset1.Fx" valueReference="119" description="Total wheel–rail wrench on wheelset1: longitudinal force (reacted by the prescribed longitudinal motion); track frame, about the wheelset centre" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset1.Fy" valueReference="120" description="Total wheel–rail wrench on wheelset1: lateral force, +y to the left; track frame, about the wheelset centre" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset1.Fz" valueReference="121" description="Total wheel–rail wrench on wheelset1: vertical force, +z up (the static share is +156.96 kN); track frame, about the wheelset centre" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset1.Mx" valueReference="122" description="Total wheel–rail wrench on wheelset1: moment about x (roll); track frame, about the wheelset centre" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset1.My" valueReference="123" description="Total wheel–rail wrench on wheelset1: moment about y (drives the spin); track frame, about the wheelset centre" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset1.Mz" valueReference="124" description="Total wheel–rail wrench on wheelset1: moment about z (yaw); track frame, about the wheelset centre" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset2.Fx" valueReference="125" description="Total wheel–rail wrench on wheelset2: longitudinal force (reacted by the prescribed longitudinal motion); track frame, about the wheelset centre" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset2.Fy" valueReference="126" description="Total wheel–rail wrench on wheelset2: lateral force, +y to the left; track frame, about the wheelset centre" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset2.Fz" valueReference="127" description="Total wheel–rail wrench on wheelset2: vertical force, +z up (the static share is +156.96 kN); track frame, about the wheelset centre" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset2.Mx" valueReference="128" description="Total wheel–rail wrench on wheelset2: moment about x (roll); track frame, about the wheelset centre" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset2.My" valueReference="129" description="Total wheel–rail wrench on wheelset2: moment about y (drives the spin); track frame, about the wheelset centre" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset2.Mz" valueReference="130" description="Total wheel–rail wrench on wheelset2: moment about z (yaw); track frame, about the wheelset centre" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset3.Fx" valueReference="131" description="Total wheel–rail wrench on wheelset3: longitudinal force (reacted by the prescribed longitudinal motion); track frame, about the wheelset centre" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset3.Fy" valueReference="132" description="Total wheel–rail wrench on wheelset3: lateral force, +y to the left; track frame, about the wheelset centre" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset3.Fz" valueReference="133" description="Total wheel–rail wrench on wheelset3: vertical force, +z up (the static share is +156.96 kN); track frame, about the wheelset centre" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset3.Mx" valueReference="134" description="Total wheel–rail wrench on wheelset3: moment about x (roll); track frame, about the wheelset centre" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset3.My" valueReference="135" description="Total wheel–rail wrench on wheelset3: moment about y (drives the spin); track frame, about the wheelset centre" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset3.Mz" valueReference="136" description="Total wheel–rail wrench on wheelset3: moment about z (yaw); track frame, about the wheelset centre" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset4.Fx" valueReference="137" description="Total wheel–rail wrench on wheelset4: longitudinal force (reacted by the prescribed longitudinal motion); track frame, about the wheelset centre" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset4.Fy" valueReference="138" description="Total wheel–rail wrench on wheelset4: lateral force, +y to the left; track frame, about the wheelset centre" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset4.Fz" valueReference="139" description="Total wheel–rail wrench on wheelset4: vertical force, +z up (the static share is +156.96 kN); track frame, about the wheelset centre" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset4.Mx" valueReference="140" description="Total wheel–rail wrench on wheelset4: moment about x (roll); track frame, about the wheelset centre" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset4.My" valueReference="141" description="Total wheel–rail wrench on wheelset4: moment about y (drives the spin); track frame, about the wheelset centre" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset4.Mz" valueReference="142" description="Total wheel–rail wrench on wheelset4: moment about z (yaw); track frame, about the wheelset centre" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset1.x" valueReference="143" description="Longitudinal track position of the wheelset1 centre" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset1.vx" valueReference="144" description="Longitudinal velocity of wheelset1 (the running speed)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset1.y" valueReference="145" description="wheelset1 lateral displacement of the centre, +y left" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset1.z" valueReference="146" description="wheelset1 vertical displacement of the centre from its nominal height r0 above the undeformed rail, +z up" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset1.roll" valueReference="147" description="wheelset1 roll angle, right-handed about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset1.yaw" valueReference="148" description="wheelset1 yaw angle, right-handed about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset1.vy" valueReference="149" description="Rate of wheelset1.y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset1.vz" valueReference="150" description="Rate of wheelset1.z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset1.vroll" valueReference="151" description="Rate of wheelset1.roll" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset1.vyaw" valueReference="152" description="Rate of wheelset1.yaw" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset1.omega" valueReference="153" description="Rolling angular velocity of wheelset1 about its axle, V/r0 + spin rate" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset1.ay" valueReference="154" description="Acceleration of the wheelset1 centre along y (depends directly on wheelset1.Fy, by 1/mass)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset1.az" valueReference="155" description="Acceleration of the wheelset1 centre along z (depends directly on wheelset1.Fz, by 1/mass)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset2.x" valueReference="156" description="Longitudinal track position of the wheelset2 centre" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset2.vx" valueReference="157" description="Longitudinal velocity of wheelset2 (the running speed)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset2.y" valueReference="158" description="wheelset2 lateral displacement of the centre, +y left" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset2.z" valueReference="159" description="wheelset2 vertical displacement of the centre from its nominal height r0 above the undeformed rail, +z up" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset2.roll" valueReference="160" description="wheelset2 roll angle, right-handed about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset2.yaw" valueReference="161" description="wheelset2 yaw angle, right-handed about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset2.vy" valueReference="162" description="Rate of wheelset2.y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset2.vz" valueReference="163" description="Rate of wheelset2.z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset2.vroll" valueReference="164" description="Rate of wheelset2.roll" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset2.vyaw" valueReference="165" description="Rate of wheelset2.yaw" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset2.omega" valueReference="166" description="Rolling angular velocity of wheelset2 about its axle, V/r0 + spin rate" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset2.ay" valueReference="167" description="Acceleration of the wheelset2 centre along y (depends directly on wheelset2.Fy, by 1/mass)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset2.az" valueReference="168" description="Acceleration of the wheelset2 centre along z (depends directly on wheelset2.Fz, by 1/mass)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset3.x" valueReference="169" description="Longitudinal track position of the wheelset3 centre" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset3.vx" valueReference="170" description="Longitudinal velocity of wheelset3 (the running speed)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset3.y" valueReference="171" description="wheelset3 lateral displacement of the centre, +y left" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset3.z" valueReference="172" description="wheelset3 vertical displacement of the centre from its nominal height r0 above the undeformed rail, +z up" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset3.roll" valueReference="173" description="wheelset3 roll angle, right-handed about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset3.yaw" valueReference="174" description="wheelset3 yaw angle, right-handed about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset3.vy" valueReference="175" description="Rate of wheelset3.y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset3.vz" valueReference="176" description="Rate of wheelset3.z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset3.vroll" valueReference="177" description="Rate of wheelset3.roll" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset3.vyaw" valueReference="178" description="Rate of wheelset3.yaw" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset3.omega" valueReference="179" description="Rolling angular velocity of wheelset3 about its axle, V/r0 + spin rate" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset3.ay" valueReference="180" description="Acceleration of the wheelset3 centre along y (depends directly on wheelset3.Fy, by 1/mass)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset3.az" valueReference="181" description="Acceleration of the wheelset3 centre along z (depends directly on wheelset3.Fz, by 1/mass)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset4.x" valueReference="182" description="Longitudinal track position of the wheelset4 centre" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset4.vx" valueReference="183" description="Longitudinal velocity of wheelset4 (the running speed)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset4.y" valueReference="184" description="wheelset4 lateral displacement of the centre, +y left" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset4.z" valueReference="185" description="wheelset4 vertical displacement of the centre from its nominal height r0 above the undeformed rail, +z up" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset4.roll" valueReference="186" description="wheelset4 roll angle, right-handed about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset4.yaw" valueReference="187" description="wheelset4 yaw angle, right-handed about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset4.vy" valueReference="188" description="Rate of wheelset4.y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset4.vz" valueReference="189" description="Rate of wheelset4.z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset4.vroll" valueReference="190" description="Rate of wheelset4.roll" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset4.vyaw" valueReference="191" description="Rate of wheelset4.yaw" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset4.omega" valueReference="192" description="Rolling angular velocity of wheelset4 about its axle, V/r0 + spin rate" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset4.ay" valueReference="193" description="Acceleration of the wheelset4 centre along y (depends directly on wheelset4.Fy, by 1/mass)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset4.az" valueReference="194" description="Acceleration of the wheelset4 centre along z (depends directly on wheelset4.Fz, by 1/mass)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="carbody.x" valueReference="195" description="carbody x displacement from its design position (0 in static equilibrium with levelling)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="carbody.y" valueReference="196" description="carbody y displacement from its design position (0 in static equilibrium with levelling)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="carbody.z" valueReference="197" description="carbody z displacement from its design position (0 in static equilibrium with levelling)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="carbody.roll" valueReference="198" description="carbody roll displacement from its design position (0 in static equilibrium with levelling)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="carbody.pitch" valueReference="199" description="carbody pitch displacement from its design position (0 in static equilibrium with levelling)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="carbody.yaw" valueReference="200" description="carbody yaw displacement from its design position (0 in static equilibrium with levelling)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="bogie1.x" valueReference="201" description="bogie1 x displacement from its design position (0 in static equilibrium with levelling)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="bogie1.y" valueReference="202" description="bogie1 y displacement from its design position (0 in static equilibrium with levelling)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="bogie1.z" valueReference="203" description="bogie1 z displacement from its design position (0 in static equilibrium with levelling)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="bogie1.roll" valueReference="204" description="bogie1 roll displacement from its design position (0 in static equilibrium with levelling)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="bogie1.pitch" valueReference="205" description="bogie1 pitch displacement from its design position (0 in static equilibrium with levelling)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="bogie1.yaw" valueReference="206" description="bogie1 yaw displacement from its design position (0 in static equilibrium with levelling)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="bogie2.x" valueReference="207" description="bogie2 x displacement from its design position (0 in static equilibrium with levelling)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="bogie2.y" valueReference="208" description="bogie2 y displacement from its design position (0 in static equilibrium with levelling)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="bogie2.z" valueReference="209" description="bogie2 z displacement from its design position (0 in static equilibrium with levelling)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="bogie2.roll" valueReference="210" description="bogie2 roll displacement from its design position (0 in static equilibrium with levelling)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="bogie2.pitch" valueReference="211" description="bogie2 pitch displacement from its design position (0 in static equilibrium with levelling)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="bogie2.yaw" valueReference="212" description="bogie2 yaw displacement from its design position (0 in static equilibrium with levelling)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="carbody.az_centre" valueReference="213" description="Car-body vertical acceleration at its centre of gravity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="carbody.ay_centre" valueReference="214" description="Car-body lateral acceleration at its centre of gravity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="carbody.az_front" valueReference="215" description="Car-body vertical acceleration above the bogie-1 pivot (CG height)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="carbody.ay_front" valueReference="216" description="Car-body lateral acceleration above the bogie-1 pivot (CG height)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="carbody.az_rear" valueReference="217" description="Car-body vertical acceleration above the bogie-2 pivot (CG height)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="carbody.ay_rear" valueReference="218" description="Car-body lateral acceleration above the bogie-2 pivot (CG height)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="bogie1.ay" valueReference="219" description="Bogie-frame acceleration of bogie1 along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="bogie1.az" valueReference="220" description="Bogie-frame acceleration of bogie1 along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="bogie1.aroll" valueReference="221" description="Bogie-frame acceleration of bogie1 along roll" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="bogie1.apitch" valueReference="222" description="Bogie-frame acceleration of bogie1 along pitch" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="bogie1.ayaw" valueReference="223" description="Bogie-frame acceleration of bogie1 along yaw" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="bogie2.ay" valueReference="224" description="Bogie-frame acceleration of bogie2 along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="bogie2.az" valueReference="225" description="Bogie-frame acceleration of bogie2 along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="bogie2.aroll" valueReference="226" description="Bogie-frame acceleration of bogie2 along roll" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="bogie2.apitch" valueReference="227" description="Bogie-frame acceleration of bogie2 along pitch" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="bogie2.ayaw" valueReference="228" description="Bogie-frame acceleration of bogie2 along yaw" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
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
      <Unknown index="155" dependencies="121" dependenciesKind="fixed"/>
      <Unknown index="156" dependencies="122" dependenciesKind="fixed"/>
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
      <Unknown index="168" dependencies="127" dependenciesKind="fixed"/>
      <Unknown index="169" dependencies="128" dependenciesKind="fixed"/>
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
      <Unknown index="181" dependencies="133" dependenciesKind="fixed"/>
      <Unknown index="182" dependencies="134" dependenciesKind="fixed"/>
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
      <Unknown index="194" dependencies="139" dependenciesKind="fixed"/>
      <Unknown index="195" dependencies="140" dependenciesKind="fixed"/>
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
    </Outputs>
    <InitialUnknowns>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
