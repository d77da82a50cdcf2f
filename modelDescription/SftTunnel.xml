<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="SftTunnel" guid="{e91685a9-766b-484a-8bd8-af941d50a489}"
  description="Submerged floating tunnel in waves and currents: a modal Euler-Bernoulli beam (sway, heave, torsion) hinged at both shores, on cable springs, loaded by Morison forces and by up to 32 moving wheel contacts on two eccentric tracks."
  author="SFT FSVI toolkit" version="1.0.0" generationTool="hand-maintained" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="SftTunnel" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1"/>
    <Unit name="Hz"><BaseUnit s="-1"/></Unit>
    <Unit name="N"><BaseUnit m="1" kg="1" s="-2"/></Unit>
    <Unit name="N.m"><BaseUnit m="2" kg="1" s="-2"/></Unit>
    <Unit name="N.m2"><BaseUnit m="3" kg="1" s="-2"/></Unit>
    <Unit name="N/m"><BaseUnit kg="1" s="-2"/></Unit>
    <Unit name="N/m2"><BaseUnit m="-1" kg="1" s="-2"/></Unit>
    <Unit name="Pa"><BaseUnit m="-1" kg="1" s="-2"/></Unit>
    <Unit name="deg"><BaseUnit rad="1" factor="0.017453292519943295"/></Unit>
    <Unit name="kg.m2/m"><BaseUnit m="1" kg="1"/></Unit>
    <Unit name="kg/m"><BaseUnit m="-1" kg="1"/></Unit>
    <Unit name="kg/m3"><BaseUnit m="-3" kg="1"/></Unit>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="m/s2"><BaseUnit m="1" s="-2"/></Unit>
    <Unit name="rad"><BaseUnit rad="1"/></Unit>
    <Unit name="rad/s"><BaseUnit s="-1" rad="1"/></Unit>
    <Unit name="rad/s2"><BaseUnit s="-2" rad="1"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="SupportModel"><Enumeration><Item name="discrete" value="0" description="cable stations as discrete springs (BOES, eq. 4.10)"/><Item name="smeared" value="1" description="stations smeared into an elastic foundation (BOEF, eq. 4.8)"/></Enumeration></SimpleType>
    <SimpleType name="StartMode"><Enumeration><Item name="static_equilibrium" value="0" description="start at rest in the static equilibrium"/><Item name="step_load" value="1" description="the thesis start: undeformed, loads applied as a step"/></Enumeration></SimpleType>
    <SimpleType name="WaveType"><Enumeration><Item name="none" value="0" description="still water"/><Item name="regular" value="1" description="regular Airy wave H, T"/><Item name="pierson_moskowitz" value="2" description="irregular sea, Pierson-Moskowitz (eq. 2.8)"/><Item name="jonswap" value="3" description="irregular sea, JONSWAP (eq. 2.9)"/></Enumeration></SimpleType>
    <SimpleType name="WaveSpreading"><Enumeration><Item name="long_crested" value="0" description="every component in waves.direction_deg"/><Item name="cos_2s" value="1" description="cos-2s spreading, exponent waves.spreading_s"/><Item name="wrapped_normal" value="2" description="wrapped normal spreading, waves.spreading_sigma_deg"/></Enumeration></SimpleType>
    <SimpleType name="CurrentProfile"><Enumeration><Item name="uniform" value="0" description="uniform over depth"/><Item name="linear" value="1" description="linear profile (eq. 2.5)"/></Enumeration></SimpleType>
    <SimpleType name="CableLayout"><Enumeration><Item name="none" value="0" description="no cables: a bare hinged beam"/><Item name="pattern" value="1" description="the thesis pattern from the cables.* numbers"/><Item name="json" value="2" description="the layout in cables.layout_json"/></Enumeration></SimpleType>
    <SimpleType name="RailDatum"><Enumeration><Item name="static_shape" value="0" description="rail displacement from the static-equilibrium shape"/><Item name="undeformed" value="1" description="from the undeformed line (thesis)"/></Enumeration></SimpleType>
    <SimpleType name="TorsionalInertia"><Enumeration><Item name="polar" value="0" description="polar mass moment of the rings"/><Item name="thesis" value="1" description="the value the thesis implies, m (Re^2 + Ri^2)/4"/></Enumeration></SimpleType>
    <SimpleType name="LinearAlgebra"><Enumeration><Item name="auto" value="0" description="dense for small models, transforms otherwise"/><Item name="dense" value="1" description="always dense"/><Item name="fast" value="2" description="always matrix-free (DSTs, PCG)"/></Enumeration></SimpleType>
    <SimpleType name="Irregularity"><Enumeration><Item name="none" value="0" description="smooth rail"/><Item name="harmonic" value="1" description="r(x) = -r0 sin(2 pi x / gamma0) (eq. 5.3)"/></Enumeration></SimpleType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Errors and fatal errors (always reported)"/>
    <Category name="logStatusWarning" description="Warnings (Morison range, slack cables) and discarded steps"/>
    <Category name="logEvents" description="Initialization results and cable-slack events"/>
    <Category name="logCalls" description="Reserved for call tracing"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="20" stepSize="0.005"/>
  <ModelVariables>
    <!-- 1 --><ScalarVariable name="tunnel.length" valueReference="0" description="Length, m: span between the hinged shore ends (thesis 1 km; Hainan ~30 km)" causality="parameter" variability="fixed" initial="exact"><Real unit="m" start="1000.0" min="5e-324"/></ScalarVariable>
    <!-- 2 --><ScalarVariable name="tunnel.n_modes_y" valueReference="1" description="N modes y, -: number of sway modes `sin(n pi x/L)` (thesis 10)" causality="parameter" variability="fixed" initial="exact"><Integer start="10" min="1" max="8192"/></ScalarVariable>
    <!-- 3 --><ScalarVariable name="tunnel.n_modes_z" valueReference="2" description="N modes z, -: number of heave modes (thesis 10)" causality="parameter" variability="fixed" initial="exact"><Integer start="10" min="1" max="8192"/></ScalarVariable>
    <!-- 4 --><ScalarVariable name="tunnel.n_modes_phi" valueReference="3" description="N modes phi, -: number of torsion modes (thesis 10)" causality="parameter" variability="fixed" initial="exact"><Integer start="10" min="1" max="8192"/></ScalarVariable>
    <!-- 5 --><ScalarVariable name="tunnel.axis_depth" valueReference="4" description="Axis depth, m: depth of the tube axis below the still-water level (30)" causality="parameter" variability="fixed" initial="exact"><Real unit="m" start="30.0" min="5e-324"/></ScalarVariable>
    <!-- 6 --><ScalarVariable name="tunnel.damping_ratio" valueReference="5" description="Damping ratio, -: modal structural damping ratio of every mode (0.02)" causality="parameter" variability="fixed" initial="exact"><Real unit="1" start="0.02" min="0" max="0.9999999999999999"/></ScalarVariable>
    <!-- 7 --><ScalarVariable name="tunnel.support_model" valueReference="6" description="Support model, enum: support discrete (default) or support smeared" causality="parameter" variability="fixed" initial="exact"><Enumeration declaredType="SupportModel" start="0"/></ScalarVariable>
    <!-- 8 --><ScalarVariable name="tunnel.start_mode" valueReference="7" description="Start mode, enum: start static (default) or start step load" causality="parameter" variability="fixed" initial="exact"><Enumeration declaredType="StartMode" start="0"/></ScalarVariable>
    <!-- 9 --><ScalarVariable name="tunnel.permanent_loads" valueReference="8" description="Permanent loads, bool: apply the residual buoyancy (buoyancy - weight)" causality="parameter" variability="fixed" initial="exact"><Boolean start="true"/></ScalarVariable>
    <!-- 10 --><ScalarVariable name="section.inner_diameter" valueReference="9" description="Inner diameter, m: D_i (Table 5.2: 15.5)" causality="parameter" variability="fixed" initial="exact"><Real unit="m" start="15.5" min="5e-324"/></ScalarVariable>
    <!-- 11 --><ScalarVariable name="section.concrete_thickness" valueReference="10" description="Concrete thickness, m: t_c (Table 5.2: 1.2)" causality="parameter" variability="fixed" initial="exact"><Real unit="m" start="1.2" min="0"/></ScalarVariable>
    <!-- 12 --><ScalarVariable name="section.steel_thickness" valueReference="11" description="Steel thickness, m: t_s of the outer steel shell (Table 5.2: 0.05)" causality="parameter" variability="fixed" initial="exact"><Real unit="m" start="0.05" min="0"/></ScalarVariable>
    <!-- 13 --><ScalarVariable name="section.concrete_youngs_modulus" valueReference="12" description="Concrete youngs modulus, Pa (Table 5.1: 30e9)" causality="parameter" variability="fixed" initial="exact"><Real unit="Pa" start="30000000000.0" min="0" nominal="30000000000.0"/></ScalarVariable>
    <!-- 14 --><ScalarVariable name="section.concrete_shear_modulus" valueReference="13" description="Concrete shear modulus, Pa (Table 5.1: 13e9)" causality="parameter" variability="fixed" initial="exact"><Real unit="Pa" start="13000000000.0" min="0" nominal="13000000000.0"/></ScalarVariable>
    <!-- 15 --><ScalarVariable name="section.concrete_density" valueReference="14" description="Concrete density, kg/m3 (2400: reproduces Table 5.3's weight)" causality="parameter" variability="fixed" initial="exact"><Real unit="kg/m3" start="2400.0" min="0"/></ScalarVariable>
    <!-- 16 --><ScalarVariable name="section.steel_youngs_modulus" valueReference="15" description="Steel youngs modulus, Pa (Table 5.1: 210e9)" causality="parameter" variability="fixed" initial="exact"><Real unit="Pa" start="210000000000.0" min="0" nominal="210000000000.0"/></ScalarVariable>
    <!-- 17 --><ScalarVariable name="section.steel_shear_modulus" valueReference="16" description="Steel shear modulus, Pa (Table 5.1: 81e9)" causality="parameter" variability="fixed" initial="exact"><Real unit="Pa" start="81000000000.0" min="0" nominal="81000000000.0"/></ScalarVariable>
    <!-- 18 --><ScalarVariable name="section.steel_density" valueReference="17" description="Steel density, kg/m3 (7500, Table 5.7)" causality="parameter" variability="fixed" initial="exact"><Real unit="kg/m3" start="7500.0" min="0"/></ScalarVariable>
    <!-- 19 --><ScalarVariable name="section.extra_mass" valueReference="18" description="Extra mass, kg/m: non-structural mass (rails, services, ballast); adds to mass and weight (0: Table 5.3's weight and the frequencies exclude G_2,1)" causality="parameter" variability="fixed" initial="exact"><Real unit="kg/m" start="0.0" min="0"/></ScalarVariable>
    <!-- 20 --><ScalarVariable name="section.bending_stiffness" valueReference="19" description="Bending stiffness, N m2: EI override; &lt;= 0 computes it from the rings" causality="parameter" variability="fixed" initial="exact"><Real unit="N.m2" start="0.0"/></ScalarVariable>
    <!-- 21 --><ScalarVariable name="section.torsional_stiffness" valueReference="20" description="Torsional stiffness, N m2: GJ override; &lt;= 0 computes it from the rings" causality="parameter" variability="fixed" initial="exact"><Real unit="N.m2" start="0.0"/></ScalarVariable>
    <!-- 22 --><ScalarVariable name="section.mass" valueReference="21" description="Mass, kg/m: structural mass override (no added mass); &lt;= 0 from the rings" causality="parameter" variability="fixed" initial="exact"><Real unit="kg/m" start="0.0"/></ScalarVariable>
    <!-- 23 --><ScalarVariable name="section.torsional_inertia" valueReference="22" description="Torsional inertia, kg m2/m: torsional mass moment override; &lt;= 0 computes it" causality="parameter" variability="fixed" initial="exact"><Real unit="kg.m2/m" start="0.0"/></ScalarVariable>
    <!-- 24 --><ScalarVariable name="section.torsional_inertia_model" valueReference="23" description="Torsional inertia model, enum: torsional inertia polar (default) or torsional inertia thesis" causality="parameter" variability="fixed" initial="exact"><Enumeration declaredType="TorsionalInertia" start="0"/></ScalarVariable>
    <!-- 25 --><ScalarVariable name="env.gravity" valueReference="24" description="Gravity, m/s2 (9.81)" causality="parameter" variability="fixed" initial="exact"><Real unit="m/s2" start="9.81" min="0"/></ScalarVariable>
    <!-- 26 --><ScalarVariable name="water.density" valueReference="25" description="Density, kg/m3 (1000: reproduces Table 5.3's buoyancy; sea water ~1025)" causality="parameter" variability="fixed" initial="exact"><Real unit="kg/m3" start="1000.0" min="0"/></ScalarVariable>
    <!-- 27 --><ScalarVariable name="water.depth" valueReference="26" description="Depth, m: still-water depth, seabed to surface (150)" causality="parameter" variability="fixed" initial="exact"><Real unit="m" start="150.0" min="5e-324"/></ScalarVariable>
    <!-- 28 --><ScalarVariable name="hydro.added_mass_coefficient" valueReference="27" description="Added mass coefficient, -: C_a (Section 2.4.4: 1.0)" causality="parameter" variability="fixed" initial="exact"><Real unit="1" start="1.0" min="0"/></ScalarVariable>
    <!-- 29 --><ScalarVariable name="hydro.drag_coefficient" valueReference="28" description="Drag coefficient, -: C_D (0.7: post-supercritical Re ~ 2e7, see docs)" causality="parameter" variability="fixed" initial="exact"><Real unit="1" start="0.7" min="0"/></ScalarVariable>
    <!-- 30 --><ScalarVariable name="hydro.quadrature_points_per_mode" valueReference="29" description="Quadrature points per mode, -: Simpson intervals along x per highest mode (4)" causality="parameter" variability="fixed" initial="exact"><Integer start="4" min="1" max="64"/></ScalarVariable>
    <!-- 31 --><ScalarVariable name="waves.type" valueReference="30" description="Type, enum: waves none, waves regular, waves pierson moskowitz, waves jonswap" causality="parameter" variability="fixed" initial="exact"><Enumeration declaredType="WaveType" start="0"/></ScalarVariable>
    <!-- 32 --><ScalarVariable name="waves.height" valueReference="31" description="Height, m: H (regular) or H_s (irregular)" causality="parameter" variability="fixed" initial="exact"><Real unit="m" start="0.0" min="0"/></ScalarVariable>
    <!-- 33 --><ScalarVariable name="waves.period" valueReference="32" description="Period, s: T (regular) or T_p (irregular)" causality="parameter" variability="fixed" initial="exact"><Real unit="s" start="8.0" min="5e-324"/></ScalarVariable>
    <!-- 34 --><ScalarVariable name="waves.direction_deg" valueReference="33" description="Direction deg, deg: direction of travel from the +x axis; 90 = beam sea towards +y, every section in phase" causality="parameter" variability="fixed" initial="exact"><Real unit="deg" start="90.0"/></ScalarVariable>
    <!-- 35 --><ScalarVariable name="waves.phase_deg" valueReference="34" description="Phase deg, deg: phase of the regular wave; 90 makes x = 0 follow eq. 5.1" causality="parameter" variability="fixed" initial="exact"><Real unit="deg" start="90.0"/></ScalarVariable>
    <!-- 36 --><ScalarVariable name="waves.gamma" valueReference="35" description="Gamma, -: JONSWAP peak shape parameter (3.3)" causality="parameter" variability="fixed" initial="exact"><Real unit="1" start="3.3" min="1"/></ScalarVariable>
    <!-- 37 --><ScalarVariable name="waves.seed" valueReference="36" description="Seed, -: seed of the random phases of an irregular sea" causality="parameter" variability="fixed" initial="exact"><Integer start="1"/></ScalarVariable>
    <!-- 38 --><ScalarVariable name="waves.ramp_duration" valueReference="37" description="Ramp duration, s: half-cosine start-up ramp of the wave kinematics (20)" causality="parameter" variability="fixed" initial="exact"><Real unit="s" start="20.0" min="0"/></ScalarVariable>
    <!-- 39 --><ScalarVariable name="waves.record_length" valueReference="38" description="Record length, s: repeat period of the irregular sea (frequency step 2 pi/T)" causality="parameter" variability="fixed" initial="exact"><Real unit="s" start="4096.0" min="5e-324"/></ScalarVariable>
    <!-- 40 --><ScalarVariable name="waves.cutoff_factor" valueReference="39" description="Cutoff factor, -: highest irregular-sea frequency, as a multiple of omega_p (5)" causality="parameter" variability="fixed" initial="exact"><Real unit="1" start="5.0" min="1.0000000000000002"/></ScalarVariable>
    <!-- 41 --><ScalarVariable name="waves.finite_depth" valueReference="40" description="Finite depth, bool: finite-depth Airy kinematics (true) or the deep-water form of eq. 5.1 (false)" causality="parameter" variability="fixed" initial="exact"><Boolean start="true"/></ScalarVariable>
    <!-- 42 --><ScalarVariable name="current.speed" valueReference="41" description="Speed, m/s: V_0, towards +y (negative: towards -y)" causality="parameter" variability="fixed" initial="exact"><Real unit="m/s" start="0.0"/></ScalarVariable>
    <!-- 43 --><ScalarVariable name="current.profile" valueReference="42" description="Profile, enum: current uniform or current linear (eq. 2.5)" causality="parameter" variability="fixed" initial="exact"><Enumeration declaredType="CurrentProfile" start="0"/></ScalarVariable>
    <!-- 44 --><ScalarVariable name="cables.layout" valueReference="43" description="Layout, enum: cables none, cables pattern (default), cables json" causality="parameter" variability="fixed" initial="exact"><Enumeration declaredType="CableLayout" start="1"/></ScalarVariable>
    <!-- 45 --><ScalarVariable name="cables.spacing" valueReference="44" description="Spacing, m: distance between consecutive stations of the pattern (50)" causality="parameter" variability="fixed" initial="exact"><Real unit="m" start="50.0" min="5e-324"/></ScalarVariable>
    <!-- 46 --><ScalarVariable name="cables.inclination_deg" valueReference="45" description="Inclination deg, deg: inclination of the inclined cables from the vertical (45)" causality="parameter" variability="fixed" initial="exact"><Real unit="deg" start="45.0" min="-88.99999999999999" max="88.99999999999999"/></ScalarVariable>
    <!-- 47 --><ScalarVariable name="cables.n_vertical" valueReference="46" description="N vertical, -: cables of a vertical group (2, see the reconciliation in docs)" causality="parameter" variability="fixed" initial="exact"><Integer start="2" min="0" max="1000"/></ScalarVariable>
    <!-- 48 --><ScalarVariable name="cables.n_inclined" valueReference="47" description="N inclined, -: cables of an inclined group, half each side (4)" causality="parameter" variability="fixed" initial="exact"><Integer start="4" min="0" max="1000"/></ScalarVariable>
    <!-- 49 --><ScalarVariable name="cables.diameter" valueReference="48" description="Diameter, m: cable diameter (0.25, Section 5.3)" causality="parameter" variability="fixed" initial="exact"><Real unit="m" start="0.25" min="5e-324"/></ScalarVariable>
    <!-- 50 --><ScalarVariable name="cables.youngs_modulus" valueReference="49" description="Youngs modulus, Pa: cable steel (210e9, Table 5.7)" causality="parameter" variability="fixed" initial="exact"><Real unit="Pa" start="210000000000.0" min="5e-324" nominal="210000000000.0"/></ScalarVariable>
    <!-- 51 --><ScalarVariable name="cables.pretension" valueReference="50" description="Pretension, N: tension of each pattern cable at static equilibrium; &lt;= 0: computed from the static equilibrium under the permanent loads" causality="parameter" variability="fixed" initial="exact"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- 52 --><ScalarVariable name="cables.first_group" valueReference="51" description="First group, -: 0 = the first station (x = spacing) is inclined, 1 = vertical" causality="parameter" variability="fixed" initial="exact"><Integer start="0" min="0" max="1"/></ScalarVariable>
    <!-- 53 --><ScalarVariable name="cables.layout_json" valueReference="52" description="The cable layout as JSON when cables.layout = json (schema in the docs), or @name.json to read resources/name.json of the FMU (resources/thesis_layout.json ships)" causality="parameter" variability="fixed" initial="exact"><String start=""/></ScalarVariable>
    <!-- 54 --><ScalarVariable name="rail.eccentricity_1" valueReference="53" description="Eccentricity 1, m: y of track 1 from the axis (4, the thesis' lambda)" causality="parameter" variability="fixed" initial="exact"><Real unit="m" start="4.0"/></ScalarVariable>
    <!-- 55 --><ScalarVariable name="rail.eccentricity_2" valueReference="54" description="Eccentricity 2, m: y of track 2 from the axis (-4)" causality="parameter" variability="fixed" initial="exact"><Real unit="m" start="-4.0"/></ScalarVariable>
    <!-- 56 --><ScalarVariable name="rail.height" valueReference="55" description="Height, m: z of the rail above the tube axis (-2.0: 2 m below, see docs)" causality="parameter" variability="fixed" initial="exact"><Real unit="m" start="-2.0"/></ScalarVariable>
    <!-- 57 --><ScalarVariable name="rail.datum" valueReference="56" description="Datum, enum: datum static (default) or datum undeformed (thesis)" causality="parameter" variability="fixed" initial="exact"><Enumeration declaredType="RailDatum" start="0"/></ScalarVariable>
    <!-- 58 --><ScalarVariable name="irregularity.kind" valueReference="57" description="Kind, enum: sft_track kinds (0 none, 1 harmonic); used only when the tunnel applies the irregularity" causality="parameter" variability="fixed" initial="exact"><Enumeration declaredType="Irregularity" start="0"/></ScalarVariable>
    <!-- 59 --><ScalarVariable name="irregularity.amplitude" valueReference="58" description="Amplitude, m: r_0 (Table 6.2: 7e-3)" causality="parameter" variability="fixed" initial="exact"><Real unit="m" start="0.007" min="0"/></ScalarVariable>
    <!-- 60 --><ScalarVariable name="irregularity.wavelength" valueReference="59" description="Wavelength, m: gamma_0 (Table 6.2: 100)" causality="parameter" variability="fixed" initial="exact"><Real unit="m" start="100.0" min="5e-324"/></ScalarVariable>
    <!-- 61 --><ScalarVariable name="monitors.x" valueReference="60" description="the three monitor positions, comma-separated, in m or as a fraction of L with a trailing L" causality="parameter" variability="fixed" initial="exact"><String start="0.25L,0.5L,0.75L"/></ScalarVariable>
    <!-- 62 --><ScalarVariable name="solver.max_substep" valueReference="61" description="Max substep, s: largest internal time step (0.001)" causality="parameter" variability="fixed" initial="exact"><Real unit="s" start="0.001" min="1e-7"/></ScalarVariable>
    <!-- 63 --><ScalarVariable name="solver.drag_corrections" valueReference="62" description="Drag corrections, -: extra solves per substep re-evaluating the drag at the new velocity (0: drag explicit at the extrapolated velocity)" causality="parameter" variability="fixed" initial="exact"><Integer start="0" min="0" max="10"/></ScalarVariable>
    <!-- 64 --><ScalarVariable name="solver.linear_algebra" valueReference="63" description="Linear algebra, enum: linalg auto, linalg dense, linalg fast" causality="parameter" variability="fixed" initial="exact"><Enumeration declaredType="LinearAlgebra" start="0"/></ScalarVariable>
    <!-- 65 --><ScalarVariable name="irregularity.applied_by_tunnel" valueReference="64" description="Add the rail irregularity to contact[k].z (for vehicles that cannot evaluate it themselves); leave false when the vehicle applies it" causality="parameter" variability="fixed" initial="exact"><Boolean start="false"/></ScalarVariable>
    <!-- 66 --><ScalarVariable name="contact[1].track" valueReference="65" description="Track of contact 1: 1 (rail.eccentricity_1) or 2 (rail.eccentricity_2)" causality="parameter" variability="fixed" initial="exact"><Integer start="1" min="1" max="2"/></ScalarVariable>
    <!-- 67 --><ScalarVariable name="contact[2].track" valueReference="66" description="Track of contact 2: 1 (rail.eccentricity_1) or 2 (rail.eccentricity_2)" causality="parameter" variability="fixed" initial="exact"><Integer start="1" min="1" max="2"/></ScalarVariable>
    <!-- 68 --><ScalarVariable name="contact[3].track" valueReference="67" description="Track of contact 3: 1 (rail.eccentricity_1) or 2 (rail.eccentricity_2)" causality="parameter" variability="fixed" initial="exact"><Integer start="1" min="1" max="2"/></ScalarVariable>
    <!-- 69 --><ScalarVariable name="contact[4].track" valueReference="68" description="Track of contact 4: 1 (rail.eccentricity_1) or 2 (rail.eccentricity_2)" causality="parameter" variability="fixed" initial="exact"><Integer start="1" min="1" max="2"/></ScalarVariable>
    <!-- 70 --><ScalarVariable name="contact[5].track" valueReference="69" description="Track of contact 5: 1 (rail.eccentricity_1) or 2 (rail.eccentricity_2)" causality="parameter" variability="fixed" initial="exact"><Integer start="1" min="1" max="2"/></ScalarVariable>
    <!-- 71 --><ScalarVariable name="contact[6].track" valueReference="70" description="Track of contact 6: 1 (rail.eccentricity_1) or 2 (rail.eccentricity_2)" causality="parameter" variability="fixed" initial="exact"><Integer start="1" min="1" max="2"/></ScalarVariable>
    <!-- 72 --><ScalarVariable name="contact[7].track" valueReference="71" description="Track of contact 7: 1 (rail.eccentricity_1) or 2 (rail.eccentricity_2)" causality="parameter" variability="fixed" initial="exact"><Integer start="1" min="1" max="2"/></ScalarVariable>
    <!-- 73 --><ScalarVariable name="contact[8].track" valueReference="72" description="Track of contact 8: 1 (rail.eccentricity_1) or 2 (rail.eccentricity_2)" causality="parameter" variability="fixed" initial="exact"><Integer start="1" min="1" max="2"/></ScalarVariable>
    <!-- 74 --><ScalarVariable name="contact[9].track" valueReference="73" description="Track of contact 9: 1 (rail.eccentricity_1) or 2 (rail.eccentricity_2)" causality="parameter" variability="fixed" initial="exact"><Integer start="1" min="1" max="2"/></ScalarVariable>
    <!-- 75 --><ScalarVariable name="contact[10].track" valueReference="74" description="Track of contact 10: 1 (rail.eccentricity_1) or 2 (rail.eccentricity_2)" causality="parameter" variability="fixed" initial="exact"><Integer start="1" min="1" max="2"/></ScalarVariable>
    <!-- 76 --><ScalarVariable name="contact[11].track" valueReference="75" description="Track of contact 11: 1 (rail.eccentricity_1) or 2 (rail.eccentricity_2)" causality="parameter" variability="fixed" initial="exact"><Integer start="1" min="1" max="2"/></ScalarVariable>
    <!-- 77 --><ScalarVariable name="contact[12].track" valueReference="76" description="Track of contact 12: 1 (rail.eccentricity_1) or 2 (rail.eccentricity_2)" causality="parameter" variability="fixed" initial="exact"><Integer start="1" min="1" max="2"/></ScalarVariable>
    <!-- 78 --><ScalarVariable name="contact[13].track" valueReference="77" description="Track of contact 13: 1 (rail.eccentricity_1) or 2 (rail.eccentricity_2)" causality="parameter" variability="fixed" initial="exact"><Integer start="1" min="1" max="2"/></ScalarVariable>
    <!-- 79 --><ScalarVariable name="contact[14].track" valueReference="78" description="Track of contact 14: 1 (rail.eccentricity_1) or 2 (rail.eccentricity_2)" causality="parameter" variability="fixed" initial="exact"><Integer start="1" min="1" max="2"/></ScalarVariable>
    <!-- 80 --><ScalarVariable name="contact[15].track" valueReference="79" description="Track of contact 15: 1 (rail.eccentricity_1) or 2 (rail.eccentricity_2)" causality="parameter" variability="fixed" initial="exact"><Integer start="1" min="1" max="2"/></ScalarVariable>
    <!-- 81 --><ScalarVariable name="contact[16].track" valueReference="80" description="Track of contact 16: 1 (rail.eccentricity_1) or 2 (rail.eccentricity_2)" causality="parameter" variability="fixed" initial="exact"><Integer start="1" min="1" max="2"/></ScalarVariable>
    <!-- 82 --><ScalarVariable name="contact[17].track" valueReference="81" description="Track of contact 17: 1 (rail.eccentricity_1) or 2 (rail.eccentricity_2)" causality="parameter" variability="fixed" initial="exact"><Integer start="1" min="1" max="2"/></ScalarVariable>
    <!-- 83 --><ScalarVariable name="contact[18].track" valueReference="82" description="Track of contact 18: 1 (rail.eccentricity_1) or 2 (rail.eccentricity_2)" causality="parameter" variability="fixed" initial="exact"><Integer start="1" min="1" max="2"/></ScalarVariable>
    <!-- 84 --><ScalarVariable name="contact[19].track" valueReference="83" description="Track of contact 19: 1 (rail.eccentricity_1) or 2 (rail.eccentricity_2)" causality="parameter" variability="fixed" initial="exact"><Integer start="1" min="1" max="2"/></ScalarVariable>
    <!-- 85 --><ScalarVariable name="contact[20].track" valueReference="84" description="Track of contact 20: 1 (rail.eccentricity_1) or 2 (rail.eccentricity_2)" causality="parameter" variability="fixed" initial="exact"><Integer start="1" min="1" max="2"/></ScalarVariable>
    <!-- 86 --><ScalarVariable name="contact[21].track" valueReference="85" description="Track of contact 21: 1 (rail.eccentricity_1) or 2 (rail.eccentricity_2)" causality="parameter" variability="fixed" initial="exact"><Integer start="1" min="1" max="2"/></ScalarVariable>
    <!-- 87 --><ScalarVariable name="contact[22].track" valueReference="86" description="Track of contact 22: 1 (rail.eccentricity_1) or 2 (rail.eccentricity_2)" causality="parameter" variability="fixed" initial="exact"><Integer start="1" min="1" max="2"/></ScalarVariable>
    <!-- 88 --><ScalarVariable name="contact[23].track" valueReference="87" description="Track of contact 23: 1 (rail.eccentricity_1) or 2 (rail.eccentricity_2)" causality="parameter" variability="fixed" initial="exact"><Integer start="1" min="1" max="2"/></ScalarVariable>
    <!-- 89 --><ScalarVariable name="contact[24].track" valueReference="88" description="Track of contact 24: 1 (rail.eccentricity_1) or 2 (rail.eccentricity_2)" causality="parameter" variability="fixed" initial="exact"><Integer start="1" min="1" max="2"/></ScalarVariable>
    <!-- 90 --><ScalarVariable name="contact[25].track" valueReference="89" description="Track of contact 25: 1 (rail.eccentricity_1) or 2 (rail.eccentricity_2)" causality="parameter" variability="fixed" initial="exact"><Integer start="1" min="1" max="2"/></ScalarVariable>
    <!-- 91 --><ScalarVariable name="contact[26].track" valueReference="90" description="Track of contact 26: 1 (rail.eccentricity_1) or 2 (rail.eccentricity_2)" causality="parameter" variability="fixed" initial="exact"><Integer start="1" min="1" max="2"/></ScalarVariable>
    <!-- 92 --><ScalarVariable name="contact[27].track" valueReference="91" description="Track of contact 27: 1 (rail.eccentricity_1) or 2 (rail.eccentricity_2)" causality="parameter" variability="fixed" initial="exact"><Integer start="1" min="1" max="2"/></ScalarVariable>
    <!-- 93 --><ScalarVariable name="contact[28].track" valueReference="92" description="Track of contact 28: 1 (rail.eccentricity_1) or 2 (rail.eccentricity_2)" causality="parameter" variability="fixed" initial="exact"><Integer start="1" min="1" max="2"/></ScalarVariable>
    <!-- 94 --><ScalarVariable name="contact[29].track" valueReference="93" description="Track of contact 29: 1 (rail.eccentricity_1) or 2 (rail.eccentricity_2)" causality="parameter" variability="fixed" initial="exact"><Integer start="1" min="1" max="2"/></ScalarVariable>
    <!-- 95 --><ScalarVariable name="contact[30].track" valueReference="94" description="Track of contact 30: 1 (rail.eccentricity_1) or 2 (rail.eccentricity_2)" causality="parameter" variability="fixed" initial="exact"><Integer start="1" min="1" max="2"/></ScalarVariable>
    <!-- 96 --><ScalarVariable name="contact[31].track" valueReference="95" description="Track of contact 31: 1 (rail.eccentricity_1) or 2 (rail.eccentricity_2)" causality="parameter" variability="fixed" initial="exact"><Integer start="1" min="1" max="2"/></ScalarVariable>
    <!-- 97 --><ScalarVariable name="contact[32].track" valueReference="96" description="Track of contact 32: 1 (rail.eccentricity_1) or 2 (rail.eccentricity_2)" causality="parameter" variability="fixed" initial="exact"><Integer start="1" min="1" max="2"/></ScalarVariable>
    <!-- 98 --><ScalarVariable name="contact[1].x" valueReference="97" description="Position of contact 1 along the tunnel; outside [0, L] it contributes nothing" causality="input" variability="continuous"><Real unit="m" start="-1"/></ScalarVariable>
    <!-- 99 --><ScalarVariable name="contact[1].vx" valueReference="98" description="Speed of contact 1 along x (negative for trains running from L to 0)" causality="input" variability="continuous"><Real unit="m/s" start="0"/></ScalarVariable>
    <!-- 100 --><ScalarVariable name="contact[1].Fz" valueReference="99" description="Vertical force of contact 1 on the rail, + downward" causality="input" variability="continuous"><Real unit="N" start="0"/></ScalarVariable>
    <!-- 101 --><ScalarVariable name="contact[1].Fy" valueReference="100" description="Lateral force of contact 1 on the rail, + towards +y" causality="input" variability="continuous"><Real unit="N" start="0"/></ScalarVariable>
    <!-- 102 --><ScalarVariable name="contact[2].x" valueReference="101" description="Position of contact 2 along the tunnel; outside [0, L] it contributes nothing" causality="input" variability="continuous"><Real unit="m" start="-1"/></ScalarVariable>
    <!-- 103 --><ScalarVariable name="contact[2].vx" valueReference="102" description="Speed of contact 2 along x (negative for trains running from L to 0)" causality="input" variability="continuous"><Real unit="m/s" start="0"/></ScalarVariable>
    <!-- 104 --><ScalarVariable name="contact[2].Fz" valueReference="103" description="Vertical force of contact 2 on the rail, + downward" causality="input" variability="continuous"><Real unit="N" start="0"/></ScalarVariable>
    <!-- 105 --><ScalarVariable name="contact[2].Fy" valueReference="104" description="Lateral force of contact 2 on the rail, + towards +y" causality="input" variability="continuous"><Real unit="N" start="0"/></ScalarVariable>
    <!-- 106 --><ScalarVariable name="contact[3].x" valueReference="105" description="Position of contact 3 along the tunnel; outside [0, L] it contributes nothing" causality="input" variability="continuous"><Real unit="m" start="-1"/></ScalarVariable>
    <!-- 107 --><ScalarVariable name="contact[3].vx" valueReference="106" description="Speed of contact 3 along x (negative for trains running from L to 0)" causality="input" variability="continuous"><Real unit="m/s" start="0"/></ScalarVariable>
    <!-- 108 --><ScalarVariable name="contact[3].Fz" valueReference="107" description="Vertical force of contact 3 on the rail, + downward" causality="input" variability="continuous"><Real unit="N" start="0"/></ScalarVariable>
    <!-- 109 --><ScalarVariable name="contact[3].Fy" valueReference="108" description="Lateral force of contact 3 on the rail, + towards +y" causality="input" variability="continuous"><Real unit="N" start="0"/></ScalarVariable>
    <!-- 110 --><ScalarVariable name="contact[4].x" valueReference="109" description="Position of contact 4 along the tunnel; outside [0, L] it contributes nothing" causality="input" variability="continuous"><Real unit="m" start="-1"/></ScalarVariable>
    <!-- 111 --><ScalarVariable name="contact[4].vx" valueReference="110" description="Speed of contact 4 along x (negative for trains running from L to 0)" causality="input" variability="continuous"><Real unit="m/s" start="0"/></ScalarVariable>
    <!-- 112 --><ScalarVariable name="contact[4].Fz" valueReference="111" description="Vertical force of contact 4 on the rail, + downward" causality="input" variability="continuous"><Real unit="N" start="0"/></ScalarVariable>
    <!-- 113 --><ScalarVariable name="contact[4].Fy" valueReference="112" description="Lateral force of contact 4 on the rail, + towards +y" causality="input" variability="continuous"><Real unit="N" start="0"/></ScalarVariable>
    <!-- 114 --><ScalarVariable name="contact[5].x" valueReference="113" description="Position of contact 5 along the tunnel; outside [0, L] it contributes nothing" causality="input" variability="continuous"><Real unit="m" start="-1"/></ScalarVariable>
    <!-- 115 --><ScalarVariable name="contact[5].vx" valueReference="114" description="Speed of contact 5 along x (negative for trains running from L to 0)" causality="input" variability="continuous"><Real unit="m/s" start="0"/></ScalarVariable>
    <!-- 116 --><ScalarVariable name="contact[5].Fz" valueReference="115" description="Vertical force of contact 5 on the rail, + downward" causality="input" variability="continuous"><Real unit="N" start="0"/></ScalarVariable>
    <!-- 117 --><ScalarVariable name="contact[5].Fy" valueReference="116" description="Lateral force of contact 5 on the rail, + towards +y" causality="input" variability="continuous"><Real unit="N" start="0"/></ScalarVariable>
    <!-- 118 --><ScalarVariable name="contact[6].x" valueReference="117" description="Position of contact 6 along the tunnel; outside [0, L] it contributes nothing" causality="input" variability="continuous"><Real unit="m" start="-1"/></ScalarVariable>
    <!-- 119 --><ScalarVariable name="contact[6].vx" valueReference="118" description="Speed of contact 6 along x (negative for trains running from L to 0)" causality="input" variability="continuous"><Real unit="m/s" start="0"/></ScalarVariable>
    <!-- 120 --><ScalarVariable name="contact[6].Fz" valueReference="119" description="Vertical force of contact 6 on the rail, + downward" causality="input" variability="continuous"><Real unit="N" start="0"/></ScalarVariable>
    <!-- 121 --><ScalarVariable name="contact[6].Fy" valueReference="120" description="Lateral force of contact 6 on the rail, + towards +y" causality="input" variability="continuous"><Real unit="N" start="0"/></ScalarVariable>
    <!-- 122 --><ScalarVariable name="contact[7].x" valueReference="121" description="Position of contact 7 along the tunnel; outside [0, L] it contributes nothing" causality="input" variability="continuous"><Real unit="m" start="-1"/></ScalarVariable>
    <!-- 123 --><ScalarVariable name="contact[7].vx" valueReference="122" description="Speed of contact 7 along x (negative for trains running from L to 0)" causality="input" variability="continuous"><Real unit="m/s" start="0"/></ScalarVariable>
    <!-- 124 --><ScalarVariable name="contact[7].Fz" valueReference="123" description="Vertical force of contact 7 on the rail, + downward" causality="input" variability="continuous"><Real unit="N" start="0"/></ScalarVariable>
    <!-- 125 --><ScalarVariable name="contact[7].Fy" valueReference="124" description="Lateral force of contact 7 on the rail, + towards +y" causality="input" variability="continuous"><Real unit="N" start="0"/></ScalarVariable>
    <!-- 126 --><ScalarVariable name="contact[8].x" valueReference="125" description="Position of contact 8 along the tunnel; outside [0, L] it contributes nothing" causality="input" variability="continuous"><Real unit="m" start="-1"/></ScalarVariable>
    <!-- 127 --><ScalarVariable name="contact[8].vx" valueReference="126" description="Speed of contact 8 along x (negative for trains running from L to 0)" causality="input" variability="continuous"><Real unit="m/s" start="0"/></ScalarVariable>
    <!-- 128 --><ScalarVariable name="contact[8].Fz" valueReference="127" description="Vertical force of contact 8 on the rail, + downward" causality="input" variability="continuous"><Real unit="N" start="0"/></ScalarVariable>
    <!-- 129 --><ScalarVariable name="contact[8].Fy" valueReference="128" description="Lateral force of contact 8 on the rail, + towards +y" causality="input" variability="continuous"><Real unit="N" start="0"/></ScalarVariable>
    <!-- 130 --><ScalarVariable name="contact[9].x" valueReference="129" description="Position of contact 9 along the tunnel; outside [0, L] it contributes nothing" causality="input" variability="continuous"><Real unit="m" start="-1"/></ScalarVariable>
    <!-- 131 --><ScalarVariable name="contact[9].vx" valueReference="130" description="Speed of contact 9 along x (negative for trains running from L to 0)" causality="input" variability="continuous"><Real unit="m/s" start="0"/></ScalarVariable>
    <!-- 132 --><ScalarVariable name="contact[9].Fz" valueReference="131" description="Vertical force of contact 9 on the rail, + downward" causality="input" variability="continuous"><Real unit="N" start="0"/></ScalarVariable>
    <!-- 133 --><ScalarVariable name="contact[9].Fy" valueReference="132" description="Lateral force of contact 9 on the rail, + towards +y" causality="input" variability="continuous"><Real unit="N" start="0"/></ScalarVariable>
    <!-- 134 --><ScalarVariable name="contact[10].x" valueReference="133" description="Position of contact 10 along the tunnel; outside [0, L] it contributes nothing" causality="input" variability="continuous"><Real unit="m" start="-1"/></ScalarVariable>
    <!-- 135 --><ScalarVariable name="contact[10].vx" valueReference="134" description="Speed of contact 10 along x (negative for trains running from L to 0)" causality="input" variability="continuous"><Real unit="m/s" start="0"/></ScalarVariable>
    <!-- 136 --><ScalarVariable name="contact[10].Fz" valueReference="135" description="Vertical force of contact 10 on the rail, + downward" causality="input" variability="continuous"><Real unit="N" start="0"/></ScalarVariable>
    <!-- 137 --><ScalarVariable name="contact[10].Fy" valueReference="136" description="Lateral force of contact 10 on the rail, + towards +y" causality="input" variability="continuous"><Real unit="N" start="0"/></ScalarVariable>
    <!-- 138 --><ScalarVariable name="contact[11].x" valueReference="137" description="Position of contact 11 along the tunnel; outside [0, L] it contributes nothing" causality="input" variability="continuous"><Real unit="m" start="-1"/></ScalarVariable>
    <!-- 139 --><ScalarVariable name="contact[11].vx" valueReference="138" description="Speed of contact 11 along x (negative for trains running from L to 0)" causality="input" variability="continuous"><Real unit="m/s" start="0"/></ScalarVariable>
    <!-- 140 --><ScalarVariable name="contact[11].Fz" valueReference="139" description="Vertical force of contact 11 on the rail, + downward" causality="input" variability="continuous"><Real unit="N" start="0"/></ScalarVariable>
    <!-- 141 --><ScalarVariable name="contact[11].Fy" valueReference="140" description="Lateral force of contact 11 on the rail, + towards +y" causality="input" variability="continuous"><Real unit="N" start="0"/></ScalarVariable>
    <!-- 142 --><ScalarVariable name="contact[12].x" valueReference="141" description="Position of contact 12 along the tunnel; outside [0, L] it contributes nothing" causality="input" variability="continuous"><Real unit="m" start="-1"/></ScalarVariable>
    <!-- 143 --><ScalarVariable name="contact[12].vx" valueReference="142" description="Speed of contact 12 along x (negative for trains running from L to 0)" causality="input" variability="continuous"><Real unit="m/s" start="0"/></ScalarVariable>
    <!-- 144 --><ScalarVariable name="contact[12].Fz" valueReference="143" description="Vertical force of contact 12 on the rail, + downward" causality="input" variability="continuous"><Real unit="N" start="0"/></ScalarVariable>
    <!-- 145 --><ScalarVariable name="contact[12].Fy" valueReference="144" description="Lateral force of contact 12 on the rail, + towards +y" causality="input" variability="continuous"><Real unit="N" start="0"/></ScalarVariable>
    <!-- 146 --><ScalarVariable name="contact[13].x" valueReference="145" description="Position of contact 13 along the tunnel; outside [0, L] it contributes nothing" causality="input" variability="continuous"><Real unit="m" start="-1"/></ScalarVariable>
    <!-- 147 --><ScalarVariable name="contact[13].vx" valueReference="146" description="Speed of contact 13 along x (negative for trains running from L to 0)" causality="input" variability="continuous"><Real unit="m/s" start="0"/></ScalarVariable>
    <!-- 148 --><ScalarVariable name="contact[13].Fz" valueReference="147" description="Vertical force of contact 13 on the rail, + downward" causality="input" variability="continuous"><Real unit="N" start="0"/></ScalarVariable>
    <!-- 149 --><ScalarVariable name="contact[13].Fy" valueReference="148" description="Lateral force of contact 13 on the rail, + towards +y" causality="input" variability="continuous"><Real unit="N" start="0"/></ScalarVariable>
    <!-- 150 --><ScalarVariable name="contact[14].x" valueReference="149" description="Position of contact 14 along the tunnel; outside [0, L] it contributes nothing" causality="input" variability="continuous"><Real unit="m" start="-1"/></ScalarVariable>
    <!-- 151 --><ScalarVariable name="contact[14].vx" valueReference="150" description="Speed of contact 14 along x (negative for trains running from L to 0)" causality="input" variability="continuous"><Real unit="m/s" start="0"/></ScalarVariable>
    <!-- 152 --><ScalarVariable name="contact[14].Fz" valueReference="151" description="Vertical force of contact 14 on the rail, + downward" causality="input" variability="continuous"><Real unit="N" start="0"/></ScalarVariable>
    <!-- 153 --><ScalarVariable name="contact[14].Fy" valueReference="152" description="Lateral force of contact 14 on the rail, + towards +y" causality="input" variability="continuous"><Real unit="N" start="0"/></ScalarVariable>
    <!-- 154 --><ScalarVariable name="contact[15].x" valueReference="153" description="Position of contact 15 along the tunnel; outside [0, L] it contributes nothing" causality="input" variability="continuous"><Real unit="m" start="-1"/></ScalarVariable>
    <!-- 155 --><ScalarVariable name="contact[15].vx" valueReference="154" description="Speed of contact 15 along x (negative for trains running from L to 0)" causality="input" variability="continuous"><Real unit="m/s" start="0"/></ScalarVariable>
    <!-- 156 --><ScalarVariable name="contact[15].Fz" valueReference="155" description="Vertical force of contact 15 on the rail, + downward" causality="input" variability="continuous"><Real unit="N" start="0"/></ScalarVariable>
    <!-- 157 --><ScalarVariable name="contact[15].Fy" valueReference="156" description="Lateral force of contact 15 on the rail, + towards +y" causality="input" variability="continuous"><Real unit="N" start="0"/></ScalarVariable>
    <!-- 158 --><ScalarVariable name="contact[16].x" valueReference="157" description="Position of contact 16 along the tunnel; outside [0, L] it contributes nothing" causality="input" variability="continuous"><Real unit="m" start="-1"/></ScalarVariable>
    <!-- 159 --><ScalarVariable name="contact[16].vx" valueReference="158" description="Speed of contact 16 along x (negative for trains running from L to 0)" causality="input" variability="continuous"><Real unit="m/s" start="0"/></ScalarVariable>
    <!-- 160 --><ScalarVariable name="contact[16].Fz" valueReference="159" description="Vertical force of contact 16 on the rail, + downward" causality="input" variability="continuous"><Real unit="N" start="0"/></ScalarVariable>
    <!-- 161 --><ScalarVariable name="contact[16].Fy" valueReference="160" description="Lateral force of contact 16 on the rail, + towards +y" causality="input" variability="continuous"><Real unit="N" start="0"/></ScalarVariable>
    <!-- 162 --><ScalarVariable name="contact[17].x" valueReference="161" description="Position of contact 17 along the tunnel; outside [0, L] it contributes nothing" causality="input" variability="continuous"><Real unit="m" start="-1"/></ScalarVariable>
    <!-- 163 --><ScalarVariable name="contact[17].vx" valueReference="162" description="Speed of contact 17 along x (negative for trains running from L to 0)" causality="input" variability="continuous"><Real unit="m/s" start="0"/></ScalarVariable>
    <!-- 164 --><ScalarVariable name="contact[17].Fz" valueReference="163" description="Vertical force of contact 17 on the rail, + downward" causality="input" variability="continuous"><Real unit="N" start="0"/></ScalarVariable>
    <!-- 165 --><ScalarVariable name="contact[17].Fy" valueReference="164" description="Lateral force of contact 17 on the rail, + towards +y" causality="input" variability="continuous"><Real unit="N" start="0"/></ScalarVariable>
    <!-- 166 --><ScalarVariable name="contact[18].x" valueReference="165" description="Position of contact 18 along the tunnel; outside [0, L] it contributes nothing" causality="input" variability="continuous"><Real unit="m" start="-1"/></ScalarVariable>
    <!-- 167 --><ScalarVariable name="contact[18].vx" valueReference="166" description="Speed of contact 18 along x (negative for trains running from L to 0)" causality="input" variability="continuous"><Real unit="m/s" start="0"/></ScalarVariable>
    <!-- 168 --><ScalarVariable name="contact[18].Fz" valueReference="167" description="Vertical force of contact 18 on the rail, + downward" causality="input" variability="continuous"><Real unit="N" start="0"/></ScalarVariable>
    <!-- 169 --><ScalarVariable name="contact[18].Fy" valueReference="168" description="Lateral force of contact 18 on the rail, + towards +y" causality="input" variability="continuous"><Real unit="N" start="0"/></ScalarVariable>
    <!-- 170 --><ScalarVariable name="contact[19].x" valueReference="169" description="Position of contact 19 along the tunnel; outside [0, L] it contributes nothing" causality="input" variability="continuous"><Real unit="m" start="-1"/></ScalarVariable>
    <!-- 171 --><ScalarVariable name="contact[19].vx" valueReference="170" description="Speed of contact 19 along x (negative for trains running from L to 0)" causality="input" variability="continuous"><Real unit="m/s" start="0"/></ScalarVariable>
    <!-- 172 --><ScalarVariable name="contact[19].Fz" valueReference="171" description="Vertical force of contact 19 on the rail, + downward" causality="input" variability="continuous"><Real unit="N" start="0"/></ScalarVariable>
    <!-- 173 --><ScalarVariable name="contact[19].Fy" valueReference="172" description="Lateral force of contact 19 on the rail, + towards +y" causality="input" variability="continuous"><Real unit="N" start="0"/></ScalarVariable>
    <!-- 174 --><ScalarVariable name="contact[20].x" valueReference="173" description="Position of contact 20 along the tunnel; outside [0, L] it contributes nothing" causality="input" variability="continuous"><Real unit="m" start="-1"/></ScalarVariable>
    <!-- 175 --><ScalarVariable name="contact[20].vx" valueReference="174" description="Speed of contact 20 along x (negative for trains running from L to 0)" causality="input" variability="continuous"><Real unit="m/s" start="0"/></ScalarVariable>
    <!-- 176 --><ScalarVariable name="contact[20].Fz" valueReference="175" description="Vertical force of contact 20 on the rail, + downward" causality="input" variability="continuous"><Real unit="N" start="0"/></ScalarVariable>
    <!-- 177 --><ScalarVariable name="contact[20].Fy" valueReference="176" description="Lateral force of contact 20 on the rail, + towards +y" causality="input" variability="continuous"><Real unit="N" start="0"/></ScalarVariable>
    <!-- 178 --><ScalarVariable name="contact[21].x" valueReference="177" description="Position of contact 21 along the tunnel; outside [0, L] it contributes nothing" causality="input" variability="continuous"><Real unit="m" start="-1"/></ScalarVariable>
    <!-- 179 --><ScalarVariable name="contact[21].vx" valueReference="178" description="Speed of contact 21 along x (negative for trains running from L to 0)" causality="input" variability="continuous"><Real unit="m/s" start="0"/></ScalarVariable>
    <!-- 180 --><ScalarVariable name="contact[21].Fz" valueReference="179" description="Vertical force of contact 21 on the rail, + downward" causality="input" variability="continuous"><Real unit="N" start="0"/></ScalarVariable>
    <!-- 181 --><ScalarVariable name="contact[21].Fy" valueReference="180" description="Lateral force of contact 21 on the rail, + towards +y" causality="input" variability="continuous"><Real unit="N" start="0"/></ScalarVariable>
    <!-- 182 --><ScalarVariable name="contact[22].x" valueReference="181" description="Position of contact 22 along the tunnel; outside [0, L] it contributes nothing" causality="input" variability="continuous"><Real unit="m" start="-1"/></ScalarVariable>
    <!-- 183 --><ScalarVariable name="contact[22].vx" valueReference="182" description="Speed of contact 22 along x (negative for trains running from L to 0)" causality="input" variability="continuous"><Real unit="m/s" start="0"/></ScalarVariable>
    <!-- 184 --><ScalarVariable name="contact[22].Fz" valueReference="183" description="Vertical force of contact 22 on the rail, + downward" causality="input" variability="continuous"><Real unit="N" start="0"/></ScalarVariable>
    <!-- 185 --><ScalarVariable name="contact[22].Fy" valueReference="184" description="Lateral force of contact 22 on the rail, + towards +y" causality="input" variability="continuous"><Real unit="N" start="0"/></ScalarVariable>
    <!-- 186 --><ScalarVariable name="contact[23].x" valueReference="185" description="Position of contact 23 along the tunnel; outside [0, L] it contributes nothing" causality="input" variability="continuous"><Real unit="m" start="-1"/></ScalarVariable>
    <!-- 187 --><ScalarVariable name="contact[23].vx" valueReference="186" description="Speed of contact 23 along x (negative for trains running from L to 0)" causality="input" variability="continuous"><Real unit="m/s" start="0"/></ScalarVariable>
    <!-- 188 --><ScalarVariable name="contact[23].Fz" valueReference="187" description="Vertical force of contact 23 on the rail, + downward" causality="input" variability="continuous"><Real unit="N" start="0"/></ScalarVariable>
    <!-- 189 --><ScalarVariable name="contact[23].Fy" valueReference="188" description="Lateral force of contact 23 on the rail, + towards +y" causality="input" variability="continuous"><Real unit="N" start="0"/></ScalarVariable>
    <!-- 190 --><ScalarVariable name="contact[24].x" valueReference="189" description="Position of contact 24 along the tunnel; outside [0, L] it contributes nothing" causality="input" variability="continuous"><Real unit="m" start="-1"/></ScalarVariable>
    <!-- 191 --><ScalarVariable name="contact[24].vx" valueReference="190" description="Speed of contact 24 along x (negative for trains running from L to 0)" causality="input" variability="continuous"><Real unit="m/s" start="0"/></ScalarVariable>
    <!-- 192 --><ScalarVariable name="contact[24].Fz" valueReference="191" description="Vertical force of contact 24 on the rail, + downward" causality="input" variability="continuous"><Real unit="N" start="0"/></ScalarVariable>
    <!-- 193 --><ScalarVariable name="contact[24].Fy" valueReference="192" description="Lateral force of contact 24 on the rail, + towards +y" causality="input" variability="continuous"><Real unit="N" start="0"/></ScalarVariable>
    <!-- 194 --><ScalarVariable name="contact[25].x" valueReference="193" description="Position of contact 25 along the tunnel; outside [0, L] it contributes nothing" causality="input" variability="continuous"><Real unit="m" start="-1"/></ScalarVariable>
    <!-- 195 --><ScalarVariable name="contact[25].vx" valueReference="194" description="Speed of contact 25 along x (negative for trains running from L to 0)" causality="input" variability="continuous"><Real unit="m/s" start="0"/></ScalarVariable>
    <!-- 196 --><ScalarVariable name="contact[25].Fz" valueReference="195" description="Vertical force of contact 25 on the rail, + downward" causality="input" variability="continuous"><Real unit="N" start="0"/></ScalarVariable>
    <!-- 197 --><ScalarVariable name="contact[25].Fy" valueReference="196" description="Lateral force of contact 25 on the rail, + towards +y" causality="input" variability="continuous"><Real unit="N" start="0"/></ScalarVariable>
    <!-- 198 --><ScalarVariable name="contact[26].x" valueReference="197" description="Position of contact 26 along the tunnel; outside [0, L] it contributes nothing" causality="input" variability="continuous"><Real unit="m" start="-1"/></ScalarVariable>
    <!-- 199 --><ScalarVariable name="contact[26].vx" valueReference="198" description="Speed of contact 26 along x (negative for trains running from L to 0)" causality="input" variability="continuous"><Real unit="m/s" start="0"/></ScalarVariable>
    <!-- 200 --><ScalarVariable name="contact[26].Fz" valueReference="199" description="Vertical force of contact 26 on the rail, + downward" causality="input" variability="continuous"><Real unit="N" start="0"/></ScalarVariable>
    <!-- 201 --><ScalarVariable name="contact[26].Fy" valueReference="200" description="Lateral force of contact 26 on the rail, + towards +y" causality="input" variability="continuous"><Real unit="N" start="0"/></ScalarVariable>
    <!-- 202 --><ScalarVariable name="contact[27].x" valueReference="201" description="Position of contact 27 along the tunnel; outside [0, L] it contributes nothing" causality="input" variability="continuous"><Real unit="m" start="-1"/></ScalarVariable>
    <!-- 203 --><ScalarVariable name="contact[27].vx" valueReference="202" description="Speed of contact 27 along x (negative for trains running from L to 0)" causality="input" variability="continuous"><Real unit="m/s" start="0"/></ScalarVariable>
    <!-- 204 --><ScalarVariable name="contact[27].Fz" valueReference="203" description="Vertical force of contact 27 on the rail, + downward" causality="input" variability="continuous"><Real unit="N" start="0"/></ScalarVariable>
    <!-- 205 --><ScalarVariable name="contact[27].Fy" valueReference="204" description="Lateral force of contact 27 on the rail, + towards +y" causality="input" variability="continuous"><Real unit="N" start="0"/></ScalarVariable>
    <!-- 206 --><ScalarVariable name="contact[28].x" valueReference="205" description="Position of contact 28 along the tunnel; outside [0, L] it contributes nothing" causality="input" variability="continuous"><Real unit="m" start="-1"/></ScalarVariable>
    <!-- 207 --><ScalarVariable name="contact[28].vx" valueReference="206" description="Speed of contact 28 along x (negative for trains running from L to 0)" causality="input" variability="continuous"><Real unit="m/s" start="0"/></ScalarVariable>
    <!-- 208 --><ScalarVariable name="contact[28].Fz" valueReference="207" description="Vertical force of contact 28 on the rail, + downward" causality="input" variability="continuous"><Real unit="N" start="0"/></ScalarVariable>
    <!-- 209 --><ScalarVariable name="contact[28].Fy" valueReference="208" description="Lateral force of contact 28 on the rail, + towards +y" causality="input" variability="continuous"><Real unit="N" start="0"/></ScalarVariable>
    <!-- 210 --><ScalarVariable name="contact[29].x" valueReference="209" description="Position of contact 29 along the tunnel; outside [0, L] it contributes nothing" causality="input" variability="continuous"><Real unit="m" start="-1"/></ScalarVariable>
    <!-- 211 --><ScalarVariable name="contact[29].vx" valueReference="210" description="Speed of contact 29 along x (negative for trains running from L to 0)" causality="input" variability="continuous"><Real unit="m/s" start="0"/></ScalarVariable>
    <!-- 212 --><ScalarVariable name="contact[29].Fz" valueReference="211" description="Vertical force of contact 29 on the rail, + downward" causality="input" variability="continuous"><Real unit="N" start="0"/></ScalarVariable>
    <!-- 213 --><ScalarVariable name="contact[29].Fy" valueReference="212" description="Lateral force of contact 29 on the rail, + towards +y" causality="input" variability="continuous"><Real unit="N" start="0"/></ScalarVariable>
    <!-- 214 --><ScalarVariable name="contact[30].x" valueReference="213" description="Position of contact 30 along the tunnel; outside [0, L] it contributes nothing" causality="input" variability="continuous"><Real unit="m" start="-1"/></ScalarVariable>
    <!-- 215 --><ScalarVariable name="contact[30].vx" valueReference="214" description="Speed of contact 30 along x (negative for trains running from L to 0)" causality="input" variability="continuous"><Real unit="m/s" start="0"/></ScalarVariable>
    <!-- 216 --><ScalarVariable name="contact[30].Fz" valueReference="215" description="Vertical force of contact 30 on the rail, + downward" causality="input" variability="continuous"><Real unit="N" start="0"/></ScalarVariable>
    <!-- 217 --><ScalarVariable name="contact[30].Fy" valueReference="216" description="Lateral force of contact 30 on the rail, + towards +y" causality="input" variability="continuous"><Real unit="N" start="0"/></ScalarVariable>
    <!-- 218 --><ScalarVariable name="contact[31].x" valueReference="217" description="Position of contact 31 along the tunnel; outside [0, L] it contributes nothing" causality="input" variability="continuous"><Real unit="m" start="-1"/></ScalarVariable>
    <!-- 219 --><ScalarVariable name="contact[31].vx" valueReference="218" description="Speed of contact 31 along x (negative for trains running from L to 0)" causality="input" variability="continuous"><Real unit="m/s" start="0"/></ScalarVariable>
    <!-- 220 --><ScalarVariable name="contact[31].Fz" valueReference="219" description="Vertical force of contact 31 on the rail, + downward" causality="input" variability="continuous"><Real unit="N" start="0"/></ScalarVariable>
    <!-- 221 --><ScalarVariable name="contact[31].Fy" valueReference="220" description="Lateral force of contact 31 on the rail, + towards +y" causality="input" variability="continuous"><Real unit="N" start="0"/></ScalarVariable>
    <!-- 222 --><ScalarVariable name="contact[32].x" valueReference="221" description="Position of contact 32 along the tunnel; outside [0, L] it contributes nothing" causality="input" variability="continuous"><Real unit="m" start="-1"/></ScalarVariable>
    <!-- 223 --><ScalarVariable name="contact[32].vx" valueReference="222" description="Speed of contact 32 along x (negative for trains running from L to 0)" causality="input" variability="continuous"><Real unit="m/s" start="0"/></ScalarVariable>
    <!-- 224 --><ScalarVariable name="contact[32].Fz" valueReference="223" description="Vertical force of contact 32 on the rail, + downward" causality="input" variability="continuous"><Real unit="N" start="0"/></ScalarVariable>
    <!-- 225 --><ScalarVariable name="contact[32].Fy" valueReference="224" description="Lateral force of contact 32 on the rail, + towards +y" causality="input" variability="continuous"><Real unit="N" start="0"/></ScalarVariable>
    <!-- 226 --><ScalarVariable name="contact[1].z" valueReference="225" description="Rail vertical displacement under contact 1, + up, from the rail datum (plus the irregularity when the tunnel applies it); 0 outside [0, L]" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 227 --><ScalarVariable name="contact[1].vz" valueReference="226" description="Rate of contact[1].z along the contact path (dz/dt + vx dz/dx)" causality="output" variability="continuous"><Real unit="m/s"/></ScalarVariable>
    <!-- 228 --><ScalarVariable name="contact[1].y" valueReference="227" description="Rail lateral displacement under contact 1" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 229 --><ScalarVariable name="contact[1].vy" valueReference="228" description="Rate of contact[1].y along the contact path" causality="output" variability="continuous"><Real unit="m/s"/></ScalarVariable>
    <!-- 230 --><ScalarVariable name="contact[2].z" valueReference="229" description="Rail vertical displacement under contact 2, + up, from the rail datum (plus the irregularity when the tunnel applies it); 0 outside [0, L]" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 231 --><ScalarVariable name="contact[2].vz" valueReference="230" description="Rate of contact[2].z along the contact path (dz/dt + vx dz/dx)" causality="output" variability="continuous"><Real unit="m/s"/></ScalarVariable>
    <!-- 232 --><ScalarVariable name="contact[2].y" valueReference="231" description="Rail lateral displacement under contact 2" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 233 --><ScalarVariable name="contact[2].vy" valueReference="232" description="Rate of contact[2].y along the contact path" causality="output" variability="continuous"><Real unit="m/s"/></ScalarVariable>
    <!-- 234 --><ScalarVariable name="contact[3].z" valueReference="233" description="Rail vertical displacement under contact 3, + up, from the rail datum (plus the irregularity when the tunnel applies it); 0 outside [0, L]" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 235 --><ScalarVariable name="contact[3].vz" valueReference="234" description="Rate of contact[3].z along the contact path (dz/dt + vx dz/dx)" causality="output" variability="continuous"><Real unit="m/s"/></ScalarVariable>
    <!-- 236 --><ScalarVariable name="contact[3].y" valueReference="235" description="Rail lateral displacement under contact 3" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 237 --><ScalarVariable name="contact[3].vy" valueReference="236" description="Rate of contact[3].y along the contact path" causality="output" variability="continuous"><Real unit="m/s"/></ScalarVariable>
    <!-- 238 --><ScalarVariable name="contact[4].z" valueReference="237" description="Rail vertical displacement under contact 4, + up, from the rail datum (plus the irregularity when the tunnel applies it); 0 outside [0, L]" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 239 --><ScalarVariable name="contact[4].vz" valueReference="238" description="Rate of contact[4].z along the contact path (dz/dt + vx dz/dx)" causality="output" variability="continuous"><Real unit="m/s"/></ScalarVariable>
    <!-- 240 --><ScalarVariable name="contact[4].y" valueReference="239" description="Rail lateral displacement under contact 4" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 241 --><ScalarVariable name="contact[4].vy" valueReference="240" description="Rate of contact[4].y along the contact path" causality="output" variability="continuous"><Real unit="m/s"/></ScalarVariable>
    <!-- 242 --><ScalarVariable name="contact[5].z" valueReference="241" description="Rail vertical displacement under contact 5, + up, from the rail datum (plus the irregularity when the tunnel applies it); 0 outside [0, L]" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 243 --><ScalarVariable name="contact[5].vz" valueReference="242" description="Rate of contact[5].z along the contact path (dz/dt + vx dz/dx)" causality="output" variability="continuous"><Real unit="m/s"/></ScalarVariable>
    <!-- 244 --><ScalarVariable name="contact[5].y" valueReference="243" description="Rail lateral displacement under contact 5" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 245 --><ScalarVariable name="contact[5].vy" valueReference="244" description="Rate of contact[5].y along the contact path" causality="output" variability="continuous"><Real unit="m/s"/></ScalarVariable>
    <!-- 246 --><ScalarVariable name="contact[6].z" valueReference="245" description="Rail vertical displacement under contact 6, + up, from the rail datum (plus the irregularity when the tunnel applies it); 0 outside [0, L]" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 247 --><ScalarVariable name="contact[6].vz" valueReference="246" description="Rate of contact[6].z along the contact path (dz/dt + vx dz/dx)" causality="output" variability="continuous"><Real unit="m/s"/></ScalarVariable>
    <!-- 248 --><ScalarVariable name="contact[6].y" valueReference="247" description="Rail lateral displacement under contact 6" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 249 --><ScalarVariable name="contact[6].vy" valueReference="248" description="Rate of contact[6].y along the contact path" causality="output" variability="continuous"><Real unit="m/s"/></ScalarVariable>
    <!-- 250 --><ScalarVariable name="contact[7].z" valueReference="249" description="Rail vertical displacement under contact 7, + up, from the rail datum (plus the irregularity when the tunnel applies it); 0 outside [0, L]" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 251 --><ScalarVariable name="contact[7].vz" valueReference="250" description="Rate of contact[7].z along the contact path (dz/dt + vx dz/dx)" causality="output" variability="continuous"><Real unit="m/s"/></ScalarVariable>
    <!-- 252 --><ScalarVariable name="contact[7].y" valueReference="251" description="Rail lateral displacement under contact 7" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 253 --><ScalarVariable name="contact[7].vy" valueReference="252" description="Rate of contact[7].y along the contact path" causality="output" variability="continuous"><Real unit="m/s"/></ScalarVariable>
    <!-- 254 --><ScalarVariable name="contact[8].z" valueReference="253" description="Rail vertical displacement under contact 8, + up, from the rail datum (plus the irregularity when the tunnel applies it); 0 outside [0, L]" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 255 --><ScalarVariable name="contact[8].vz" valueReference="254" description="Rate of contact[8].z along the contact path (dz/dt + vx dz/dx)" causality="output" variability="continuous"><Real unit="m/s"/></ScalarVariable>
    <!-- 256 --><ScalarVariable name="contact[8].y" valueReference="255" description="Rail lateral displacement under contact 8" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 257 --><ScalarVariable name="contact[8].vy" valueReference="256" description="Rate of contact[8].y along the contact path" causality="output" variability="continuous"><Real unit="m/s"/></ScalarVariable>
    <!-- 258 --><ScalarVariable name="contact[9].z" valueReference="257" description="Rail vertical displacement under contact 9, + up, from the rail datum (plus the irregularity when the tunnel applies it); 0 outside [0, L]" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 259 --><ScalarVariable name="contact[9].vz" valueReference="258" description="Rate of contact[9].z along the contact path (dz/dt + vx dz/dx)" causality="output" variability="continuous"><Real unit="m/s"/></ScalarVariable>
    <!-- 260 --><ScalarVariable name="contact[9].y" valueReference="259" description="Rail lateral displacement under contact 9" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 261 --><ScalarVariable name="contact[9].vy" valueReference="260" description="Rate of contact[9].y along the contact path" causality="output" variability="continuous"><Real unit="m/s"/></ScalarVariable>
    <!-- 262 --><ScalarVariable name="contact[10].z" valueReference="261" description="Rail vertical displacement under contact 10, + up, from the rail datum (plus the irregularity when the tunnel applies it); 0 outside [0, L]" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 263 --><ScalarVariable name="contact[10].vz" valueReference="262" description="Rate of contact[10].z along the contact path (dz/dt + vx dz/dx)" causality="output" variability="continuous"><Real unit="m/s"/></ScalarVariable>
    <!-- 264 --><ScalarVariable name="contact[10].y" valueReference="263" description="Rail lateral displacement under contact 10" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 265 --><ScalarVariable name="contact[10].vy" valueReference="264" description="Rate of contact[10].y along the contact path" causality="output" variability="continuous"><Real unit="m/s"/></ScalarVariable>
    <!-- 266 --><ScalarVariable name="contact[11].z" valueReference="265" description="Rail vertical displacement under contact 11, + up, from the rail datum (plus the irregularity when the tunnel applies it); 0 outside [0, L]" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 267 --><ScalarVariable name="contact[11].vz" valueReference="266" description="Rate of contact[11].z along the contact path (dz/dt + vx dz/dx)" causality="output" variability="continuous"><Real unit="m/s"/></ScalarVariable>
    <!-- 268 --><ScalarVariable name="contact[11].y" valueReference="267" description="Rail lateral displacement under contact 11" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 269 --><ScalarVariable name="contact[11].vy" valueReference="268" description="Rate of contact[11].y along the contact path" causality="output" variability="continuous"><Real unit="m/s"/></ScalarVariable>
    <!-- 270 --><ScalarVariable name="contact[12].z" valueReference="269" description="Rail vertical displacement under contact 12, + up, from the rail datum (plus the irregularity when the tunnel applies it); 0 outside [0, L]" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 271 --><ScalarVariable name="contact[12].vz" valueReference="270" description="Rate of contact[12].z along the contact path (dz/dt + vx dz/dx)" causality="output" variability="continuous"><Real unit="m/s"/></ScalarVariable>
    <!-- 272 --><ScalarVariable name="contact[12].y" valueReference="271" description="Rail lateral displacement under contact 12" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 273 --><ScalarVariable name="contact[12].vy" valueReference="272" description="Rate of contact[12].y along the contact path" causality="output" variability="continuous"><Real unit="m/s"/></ScalarVariable>
    <!-- 274 --><ScalarVariable name="contact[13].z" valueReference="273" description="Rail vertical displacement under contact 13, + up, from the rail datum (plus the irregularity when the tunnel applies it); 0 outside [0, L]" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 275 --><ScalarVariable name="contact[13].vz" valueReference="274" description="Rate of contact[13].z along the contact path (dz/dt + vx dz/dx)" causality="output" variability="continuous"><Real unit="m/s"/></ScalarVariable>
    <!-- 276 --><ScalarVariable name="contact[13].y" valueReference="275" description="Rail lateral displacement under contact 13" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 277 --><ScalarVariable name="contact[13].vy" valueReference="276" description="Rate of contact[13].y along the contact path" causality="output" variability="continuous"><Real unit="m/s"/></ScalarVariable>
    <!-- 278 --><ScalarVariable name="contact[14].z" valueReference="277" description="Rail vertical displacement under contact 14, + up, from the rail datum (plus the irregularity when the tunnel applies it); 0 outside [0, L]" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 279 --><ScalarVariable name="contact[14].vz" valueReference="278" description="Rate of contact[14].z along the contact path (dz/dt + vx dz/dx)" causality="output" variability="continuous"><Real unit="m/s"/></ScalarVariable>
    <!-- 280 --><ScalarVariable name="contact[14].y" valueReference="279" description="Rail lateral displacement under contact 14" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 281 --><ScalarVariable name="contact[14].vy" valueReference="280" description="Rate of contact[14].y along the contact path" causality="output" variability="continuous"><Real unit="m/s"/></ScalarVariable>
    <!-- 282 --><ScalarVariable name="contact[15].z" valueReference="281" description="Rail vertical displacement under contact 15, + up, from the rail datum (plus the irregularity when the tunnel applies it); 0 outside [0, L]" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 283 --><ScalarVariable name="contact[15].vz" valueReference="282" description="Rate of contact[15].z along the contact path (dz/dt + vx dz/dx)" causality="output" variability="continuous"><Real unit="m/s"/></ScalarVariable>
    <!-- 284 --><ScalarVariable name="contact[15].y" valueReference="283" description="Rail lateral displacement under contact 15" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 285 --><ScalarVariable name="contact[15].vy" valueReference="284" description="Rate of contact[15].y along the contact path" causality="output" variability="continuous"><Real unit="m/s"/></ScalarVariable>
    <!-- 286 --><ScalarVariable name="contact[16].z" valueReference="285" description="Rail vertical displacement under contact 16, + up, from the rail datum (plus the irregularity when the tunnel applies it); 0 outside [0, L]" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 287 --><ScalarVariable name="contact[16].vz" valueReference="286" description="Rate of contact[16].z along the contact path (dz/dt + vx dz/dx)" causality="output" variability="continuous"><Real unit="m/s"/></ScalarVariable>
    <!-- 288 --><ScalarVariable name="contact[16].y" valueReference="287" description="Rail lateral displacement under contact 16" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 289 --><ScalarVariable name="contact[16].vy" valueReference="288" description="Rate of contact[16].y along the contact path" causality="output" variability="continuous"><Real unit="m/s"/></ScalarVariable>
    <!-- 290 --><ScalarVariable name="contact[17].z" valueReference="289" description="Rail vertical displacement under contact 17, + up, from the rail datum (plus the irregularity when the tunnel applies it); 0 outside [0, L]" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 291 --><ScalarVariable name="contact[17].vz" valueReference="290" description="Rate of contact[17].z along the contact path (dz/dt + vx dz/dx)" causality="output" variability="continuous"><Real unit="m/s"/></ScalarVariable>
    <!-- 292 --><ScalarVariable name="contact[17].y" valueReference="291" description="Rail lateral displacement under contact 17" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 293 --><ScalarVariable name="contact[17].vy" valueReference="292" description="Rate of contact[17].y along the contact path" causality="output" variability="continuous"><Real unit="m/s"/></ScalarVariable>
    <!-- 294 --><ScalarVariable name="contact[18].z" valueReference="293" description="Rail vertical displacement under contact 18, + up, from the rail datum (plus the irregularity when the tunnel applies it); 0 outside [0, L]" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 295 --><ScalarVariable name="contact[18].vz" valueReference="294" description="Rate of contact[18].z along the contact path (dz/dt + vx dz/dx)" causality="output" variability="continuous"><Real unit="m/s"/></ScalarVariable>
    <!-- 296 --><ScalarVariable name="contact[18].y" valueReference="295" description="Rail lateral displacement under contact 18" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 297 --><ScalarVariable name="contact[18].vy" valueReference="296" description="Rate of contact[18].y along the contact path" causality="output" variability="continuous"><Real unit="m/s"/></ScalarVariable>
    <!-- 298 --><ScalarVariable name="contact[19].z" valueReference="297" description="Rail vertical displacement under contact 19, + up, from the rail datum (plus the irregularity when the tunnel applies it); 0 outside [0, L]" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 299 --><ScalarVariable name="contact[19].vz" valueReference="298" description="Rate of contact[19].z along the contact path (dz/dt + vx dz/dx)" causality="output" variability="continuous"><Real unit="m/s"/></ScalarVariable>
    <!-- 300 --><ScalarVariable name="contact[19].y" valueReference="299" description="Rail lateral displacement under contact 19" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 301 --><ScalarVariable name="contact[19].vy" valueReference="300" description="Rate of contact[19].y along the contact path" causality="output" variability="continuous"><Real unit="m/s"/></ScalarVariable>
    <!-- 302 --><ScalarVariable name="contact[20].z" valueReference="301" description="Rail vertical displacement under contact 20, + up, from the rail datum (plus the irregularity when the tunnel applies it); 0 outside [0, L]" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 303 --><ScalarVariable name="contact[20].vz" valueReference="302" description="Rate of contact[20].z along the contact path (dz/dt + vx dz/dx)" causality="output" variability="continuous"><Real unit="m/s"/></ScalarVariable>
    <!-- 304 --><ScalarVariable name="contact[20].y" valueReference="303" description="Rail lateral displacement under contact 20" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 305 --><ScalarVariable name="contact[20].vy" valueReference="304" description="Rate of contact[20].y along the contact path" causality="output" variability="continuous"><Real unit="m/s"/></ScalarVariable>
    <!-- 306 --><ScalarVariable name="contact[21].z" valueReference="305" description="Rail vertical displacement under contact 21, + up, from the rail datum (plus the irregularity when the tunnel applies it); 0 outside [0, L]" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 307 --><ScalarVariable name="contact[21].vz" valueReference="306" description="Rate of contact[21].z along the contact path (dz/dt + vx dz/dx)" causality="output" variability="continuous"><Real unit="m/s"/></ScalarVariable>
    <!-- 308 --><ScalarVariable name="contact[21].y" valueReference="307" description="Rail lateral displacement under contact 21" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 309 --><ScalarVariable name="contact[21].vy" valueReference="308" description="Rate of contact[21].y along the contact path" causality="output" variability="continuous"><Real unit="m/s"/></ScalarVariable>
    <!-- 310 --><ScalarVariable name="contact[22].z" valueReference="309" description="Rail vertical displacement under contact 22, + up, from the rail datum (plus the irregularity when the tunnel applies it); 0 outside [0, L]" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 311 --><ScalarVariable name="contact[22].vz" valueReference="310" description="Rate of contact[22].z along the contact path (dz/dt + vx dz/dx)" causality="output" variability="continuous"><Real unit="m/s"/></ScalarVariable>
    <!-- 312 --><ScalarVariable name="contact[22].y" valueReference="311" description="Rail lateral displacement under contact 22" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 313 --><ScalarVariable name="contact[22].vy" valueReference="312" description="Rate of contact[22].y along the contact path" causality="output" variability="continuous"><Real unit="m/s"/></ScalarVariable>
    <!-- 314 --><ScalarVariable name="contact[23].z" valueReference="313" description="Rail vertical displacement under contact 23, + up, from the rail datum (plus the irregularity when the tunnel applies it); 0 outside [0, L]" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 315 --><ScalarVariable name="contact[23].vz" valueReference="314" description="Rate of contact[23].z along the contact path (dz/dt + vx dz/dx)" causality="output" variability="continuous"><Real unit="m/s"/></ScalarVariable>
    <!-- 316 --><ScalarVariable name="contact[23].y" valueReference="315" description="Rail lateral displacement under contact 23" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 317 --><ScalarVariable name="contact[23].vy" valueReference="316" description="Rate of contact[23].y along the contact path" causality="output" variability="continuous"><Real unit="m/s"/></ScalarVariable>
    <!-- 318 --><ScalarVariable name="contact[24].z" valueReference="317" description="Rail vertical displacement under contact 24, + up, from the rail datum (plus the irregularity when the tunnel applies it); 0 outside [0, L]" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 319 --><ScalarVariable name="contact[24].vz" valueReference="318" description="Rate of contact[24].z along the contact path (dz/dt + vx dz/dx)" causality="output" variability="continuous"><Real unit="m/s"/></ScalarVariable>
    <!-- 320 --><ScalarVariable name="contact[24].y" valueReference="319" description="Rail lateral displacement under contact 24" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 321 --><ScalarVariable name="contact[24].vy" valueReference="320" description="Rate of contact[24].y along the contact path" causality="output" variability="continuous"><Real unit="m/s"/></ScalarVariable>
    <!-- 322 --><ScalarVariable name="contact[25].z" valueReference="321" description="Rail vertical displacement under contact 25, + up, from the rail datum (plus the irregularity when the tunnel applies it); 0 outside [0, L]" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 323 --><ScalarVariable name="contact[25].vz" valueReference="322" description="Rate of contact[25].z along the contact path (dz/dt + vx dz/dx)" causality="output" variability="continuous"><Real unit="m/s"/></ScalarVariable>
    <!-- 324 --><ScalarVariable name="contact[25].y" valueReference="323" description="Rail lateral displacement under contact 25" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 325 --><ScalarVariable name="contact[25].vy" valueReference="324" description="Rate of contact[25].y along the contact path" causality="output" variability="continuous"><Real unit="m/s"/></ScalarVariable>
    <!-- 326 --><ScalarVariable name="contact[26].z" valueReference="325" description="Rail vertical displacement under contact 26, + up, from the rail datum (plus the irregularity when the tunnel applies it); 0 outside [0, L]" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 327 --><ScalarVariable name="contact[26].vz" valueReference="326" description="Rate of contact[26].z along the contact path (dz/dt + vx dz/dx)" causality="output" variability="continuous"><Real unit="m/s"/></ScalarVariable>
    <!-- 328 --><ScalarVariable name="contact[26].y" valueReference="327" description="Rail lateral displacement under contact 26" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 329 --><ScalarVariable name="contact[26].vy" valueReference="328" description="Rate of contact[26].y along the contact path" causality="output" variability="continuous"><Real unit="m/s"/></ScalarVariable>
    <!-- 330 --><ScalarVariable name="contact[27].z" valueReference="329" description="Rail vertical displacement under contact 27, + up, from the rail datum (plus the irregularity when the tunnel applies it); 0 outside [0, L]" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 331 --><ScalarVariable name="contact[27].vz" valueReference="330" description="Rate of contact[27].z along the contact path (dz/dt + vx dz/dx)" causality="output" variability="continuous"><Real unit="m/s"/></ScalarVariable>
    <!-- 332 --><ScalarVariable name="contact[27].y" valueReference="331" description="Rail lateral displacement under contact 27" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 333 --><ScalarVariable name="contact[27].vy" valueReference="332" description="Rate of contact[27].y along the contact path" causality="output" variability="continuous"><Real unit="m/s"/></ScalarVariable>
    <!-- 334 --><ScalarVariable name="contact[28].z" valueReference="333" description="Rail vertical displacement under contact 28, + up, from the rail datum (plus the irregularity when the tunnel applies it); 0 outside [0, L]" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 335 --><ScalarVariable name="contact[28].vz" valueReference="334" description="Rate of contact[28].z along the contact path (dz/dt + vx dz/dx)" causality="output" variability="continuous"><Real unit="m/s"/></ScalarVariable>
    <!-- 336 --><ScalarVariable name="contact[28].y" valueReference="335" description="Rail lateral displacement under contact 28" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 337 --><ScalarVariable name="contact[28].vy" valueReference="336" description="Rate of contact[28].y along the contact path" causality="output" variability="continuous"><Real unit="m/s"/></ScalarVariable>
    <!-- 338 --><ScalarVariable name="contact[29].z" valueReference="337" description="Rail vertical displacement under contact 29, + up, from the rail datum (plus the irregularity when the tunnel applies it); 0 outside [0, L]" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 339 --><ScalarVariable name="contact[29].vz" valueReference="338" description="Rate of contact[29].z along the contact path (dz/dt + vx dz/dx)" causality="output" variability="continuous"><Real unit="m/s"/></ScalarVariable>
    <!-- 340 --><ScalarVariable name="contact[29].y" valueReference="339" description="Rail lateral displacement under contact 29" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 341 --><ScalarVariable name="contact[29].vy" valueReference="340" description="Rate of contact[29].y along the contact path" causality="output" variability="continuous"><Real unit="m/s"/></ScalarVariable>
    <!-- 342 --><ScalarVariable name="contact[30].z" valueReference="341" description="Rail vertical displacement under contact 30, + up, from the rail datum (plus the irregularity when the tunnel applies it); 0 outside [0, L]" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 343 --><ScalarVariable name="contact[30].vz" valueReference="342" description="Rate of contact[30].z along the contact path (dz/dt + vx dz/dx)" causality="output" variability="continuous"><Real unit="m/s"/></ScalarVariable>
    <!-- 344 --><ScalarVariable name="contact[30].y" valueReference="343" description="Rail lateral displacement under contact 30" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 345 --><ScalarVariable name="contact[30].vy" valueReference="344" description="Rate of contact[30].y along the contact path" causality="output" variability="continuous"><Real unit="m/s"/></ScalarVariable>
    <!-- 346 --><ScalarVariable name="contact[31].z" valueReference="345" description="Rail vertical displacement under contact 31, + up, from the rail datum (plus the irregularity when the tunnel applies it); 0 outside [0, L]" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 347 --><ScalarVariable name="contact[31].vz" valueReference="346" description="Rate of contact[31].z along the contact path (dz/dt + vx dz/dx)" causality="output" variability="continuous"><Real unit="m/s"/></ScalarVariable>
    <!-- 348 --><ScalarVariable name="contact[31].y" valueReference="347" description="Rail lateral displacement under contact 31" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 349 --><ScalarVariable name="contact[31].vy" valueReference="348" description="Rate of contact[31].y along the contact path" causality="output" variability="continuous"><Real unit="m/s"/></ScalarVariable>
    <!-- 350 --><ScalarVariable name="contact[32].z" valueReference="349" description="Rail vertical displacement under contact 32, + up, from the rail datum (plus the irregularity when the tunnel applies it); 0 outside [0, L]" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 351 --><ScalarVariable name="contact[32].vz" valueReference="350" description="Rate of contact[32].z along the contact path (dz/dt + vx dz/dx)" causality="output" variability="continuous"><Real unit="m/s"/></ScalarVariable>
    <!-- 352 --><ScalarVariable name="contact[32].y" valueReference="351" description="Rail lateral displacement under contact 32" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 353 --><ScalarVariable name="contact[32].vy" valueReference="352" description="Rate of contact[32].y along the contact path" causality="output" variability="continuous"><Real unit="m/s"/></ScalarVariable>
    <!-- 354 --><ScalarVariable name="monitor[1].w_y" valueReference="353" description="Monitor station 1: sway" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 355 --><ScalarVariable name="monitor[1].w_z" valueReference="354" description="Monitor station 1: heave, + up, total (static heave included)" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 356 --><ScalarVariable name="monitor[1].phi" valueReference="355" description="Monitor station 1: torsion" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 357 --><ScalarVariable name="monitor[1].v_y" valueReference="356" description="Monitor station 1: sway velocity" causality="output" variability="continuous"><Real unit="m/s"/></ScalarVariable>
    <!-- 358 --><ScalarVariable name="monitor[1].v_z" valueReference="357" description="Monitor station 1: heave velocity" causality="output" variability="continuous"><Real unit="m/s"/></ScalarVariable>
    <!-- 359 --><ScalarVariable name="monitor[1].v_phi" valueReference="358" description="Monitor station 1: torsion rate" causality="output" variability="continuous"><Real unit="rad/s"/></ScalarVariable>
    <!-- 360 --><ScalarVariable name="monitor[1].a_y" valueReference="359" description="Monitor station 1: sway acceleration" causality="output" variability="continuous"><Real unit="m/s2"/></ScalarVariable>
    <!-- 361 --><ScalarVariable name="monitor[1].a_z" valueReference="360" description="Monitor station 1: heave acceleration" causality="output" variability="continuous"><Real unit="m/s2"/></ScalarVariable>
    <!-- 362 --><ScalarVariable name="monitor[1].a_phi" valueReference="361" description="Monitor station 1: torsional acceleration" causality="output" variability="continuous"><Real unit="rad/s2"/></ScalarVariable>
    <!-- 363 --><ScalarVariable name="monitor[1].M_y" valueReference="362" description="Monitor station 1: bending moment of the sway deflection, -EI w_y''" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 364 --><ScalarVariable name="monitor[1].M_z" valueReference="363" description="Monitor station 1: bending moment of the heave deflection, -EI w_z''" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 365 --><ScalarVariable name="monitor[1].torque" valueReference="364" description="Monitor station 1: torque GJ phi'" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 366 --><ScalarVariable name="monitor[2].w_y" valueReference="365" description="Monitor station 2: sway" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 367 --><ScalarVariable name="monitor[2].w_z" valueReference="366" description="Monitor station 2: heave, + up, total (static heave included)" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 368 --><ScalarVariable name="monitor[2].phi" valueReference="367" description="Monitor station 2: torsion" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 369 --><ScalarVariable name="monitor[2].v_y" valueReference="368" description="Monitor station 2: sway velocity" causality="output" variability="continuous"><Real unit="m/s"/></ScalarVariable>
    <!-- 370 --><ScalarVariable name="monitor[2].v_z" valueReference="369" description="Monitor station 2: heave velocity" causality="output" variability="continuous"><Real unit="m/s"/></ScalarVariable>
    <!-- 371 --><ScalarVariable name="monitor[2].v_phi" valueReference="370" description="Monitor station 2: torsion rate" causality="output" variability="continuous"><Real unit="rad/s"/></ScalarVariable>
    <!-- 372 --><ScalarVariable name="monitor[2].a_y" valueReference="371" description="Monitor station 2: sway acceleration" causality="output" variability="continuous"><Real unit="m/s2"/></ScalarVariable>
    <!-- 373 --><ScalarVariable name="monitor[2].a_z" valueReference="372" description="Monitor station 2: heave acceleration" causality="output" variability="continuous"><Real unit="m/s2"/></ScalarVariable>
    <!-- 374 --><ScalarVariable name="monitor[2].a_phi" valueReference="373" description="Monitor station 2: torsional acceleration" causality="output" variability="continuous"><Real unit="rad/s2"/></ScalarVariable>
    <!-- 375 --><ScalarVariable name="monitor[2].M_y" valueReference="374" description="Monitor station 2: bending moment of the sway deflection, -EI w_y''" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 376 --><ScalarVariable name="monitor[2].M_z" valueReference="375" description="Monitor station 2: bending moment of the heave deflection, -EI w_z''" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 377 --><ScalarVariable name="monitor[2].torque" valueReference="376" description="Monitor station 2: torque GJ phi'" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 378 --><ScalarVariable name="monitor[3].w_y" valueReference="377" description="Monitor station 3: sway" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 379 --><ScalarVariable name="monitor[3].w_z" valueReference="378" description="Monitor station 3: heave, + up, total (static heave included)" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 380 --><ScalarVariable name="monitor[3].phi" valueReference="379" description="Monitor station 3: torsion" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 381 --><ScalarVariable name="monitor[3].v_y" valueReference="380" description="Monitor station 3: sway velocity" causality="output" variability="continuous"><Real unit="m/s"/></ScalarVariable>
    <!-- 382 --><ScalarVariable name="monitor[3].v_z" valueReference="381" description="Monitor station 3: heave velocity" causality="output" variability="continuous"><Real unit="m/s"/></ScalarVariable>
    <!-- 383 --><ScalarVariable name="monitor[3].v_phi" valueReference="382" description="Monitor station 3: torsion rate" causality="output" variability="continuous"><Real unit="rad/s"/></ScalarVariable>
    <!-- 384 --><ScalarVariable name="monitor[3].a_y" valueReference="383" description="Monitor station 3: sway acceleration" causality="output" variability="continuous"><Real unit="m/s2"/></ScalarVariable>
    <!-- 385 --><ScalarVariable name="monitor[3].a_z" valueReference="384" description="Monitor station 3: heave acceleration" causality="output" variability="continuous"><Real unit="m/s2"/></ScalarVariable>
    <!-- 386 --><ScalarVariable name="monitor[3].a_phi" valueReference="385" description="Monitor station 3: torsional acceleration" causality="output" variability="continuous"><Real unit="rad/s2"/></ScalarVariable>
    <!-- 387 --><ScalarVariable name="monitor[3].M_y" valueReference="386" description="Monitor station 3: bending moment of the sway deflection, -EI w_y''" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 388 --><ScalarVariable name="monitor[3].M_z" valueReference="387" description="Monitor station 3: bending moment of the heave deflection, -EI w_z''" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 389 --><ScalarVariable name="monitor[3].torque" valueReference="388" description="Monitor station 3: torque GJ phi'" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 390 --><ScalarVariable name="profile[1].w_y" valueReference="389" description="Profile station 1: sway" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 391 --><ScalarVariable name="profile[1].w_y_min" valueReference="390" description="Profile station 1: running minimum of sway since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 392 --><ScalarVariable name="profile[1].w_y_max" valueReference="391" description="Profile station 1: running maximum of sway since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 393 --><ScalarVariable name="profile[1].w_z" valueReference="392" description="Profile station 1: heave (total)" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 394 --><ScalarVariable name="profile[1].w_z_min" valueReference="393" description="Profile station 1: running minimum of heave (total) since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 395 --><ScalarVariable name="profile[1].w_z_max" valueReference="394" description="Profile station 1: running maximum of heave (total) since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 396 --><ScalarVariable name="profile[1].phi" valueReference="395" description="Profile station 1: torsion" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 397 --><ScalarVariable name="profile[1].phi_min" valueReference="396" description="Profile station 1: running minimum of torsion since initialization" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 398 --><ScalarVariable name="profile[1].phi_max" valueReference="397" description="Profile station 1: running maximum of torsion since initialization" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 399 --><ScalarVariable name="profile[1].M_y" valueReference="398" description="Profile station 1: bending moment of the sway deflection" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 400 --><ScalarVariable name="profile[1].M_y_min" valueReference="399" description="Profile station 1: running minimum of bending moment of the sway deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 401 --><ScalarVariable name="profile[1].M_y_max" valueReference="400" description="Profile station 1: running maximum of bending moment of the sway deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 402 --><ScalarVariable name="profile[1].M_z" valueReference="401" description="Profile station 1: bending moment of the heave deflection" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 403 --><ScalarVariable name="profile[1].M_z_min" valueReference="402" description="Profile station 1: running minimum of bending moment of the heave deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 404 --><ScalarVariable name="profile[1].M_z_max" valueReference="403" description="Profile station 1: running maximum of bending moment of the heave deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 405 --><ScalarVariable name="profile[2].w_y" valueReference="404" description="Profile station 2: sway" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 406 --><ScalarVariable name="profile[2].w_y_min" valueReference="405" description="Profile station 2: running minimum of sway since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 407 --><ScalarVariable name="profile[2].w_y_max" valueReference="406" description="Profile station 2: running maximum of sway since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 408 --><ScalarVariable name="profile[2].w_z" valueReference="407" description="Profile station 2: heave (total)" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 409 --><ScalarVariable name="profile[2].w_z_min" valueReference="408" description="Profile station 2: running minimum of heave (total) since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 410 --><ScalarVariable name="profile[2].w_z_max" valueReference="409" description="Profile station 2: running maximum of heave (total) since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 411 --><ScalarVariable name="profile[2].phi" valueReference="410" description="Profile station 2: torsion" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 412 --><ScalarVariable name="profile[2].phi_min" valueReference="411" description="Profile station 2: running minimum of torsion since initialization" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 413 --><ScalarVariable name="profile[2].phi_max" valueReference="412" description="Profile station 2: running maximum of torsion since initialization" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 414 --><ScalarVariable name="profile[2].M_y" valueReference="413" description="Profile station 2: bending moment of the sway deflection" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 415 --><ScalarVariable name="profile[2].M_y_min" valueReference="414" description="Profile station 2: running minimum of bending moment of the sway deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 416 --><ScalarVariable name="profile[2].M_y_max" valueReference="415" description="Profile station 2: running maximum of bending moment of the sway deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 417 --><ScalarVariable name="profile[2].M_z" valueReference="416" description="Profile station 2: bending moment of the heave deflection" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 418 --><ScalarVariable name="profile[2].M_z_min" valueReference="417" description="Profile station 2: running minimum of bending moment of the heave deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 419 --><ScalarVariable name="profile[2].M_z_max" valueReference="418" description="Profile station 2: running maximum of bending moment of the heave deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 420 --><ScalarVariable name="profile[3].w_y" valueReference="419" description="Profile station 3: sway" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 421 --><ScalarVariable name="profile[3].w_y_min" valueReference="420" description="Profile station 3: running minimum of sway since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 422 --><ScalarVariable name="profile[3].w_y_max" valueReference="421" description="Profile station 3: running maximum of sway since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 423 --><ScalarVariable name="profile[3].w_z" valueReference="422" description="Profile station 3: heave (total)" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 424 --><ScalarVariable name="profile[3].w_z_min" valueReference="423" description="Profile station 3: running minimum of heave (total) since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 425 --><ScalarVariable name="profile[3].w_z_max" valueReference="424" description="Profile station 3: running maximum of heave (total) since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 426 --><ScalarVariable name="profile[3].phi" valueReference="425" description="Profile station 3: torsion" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 427 --><ScalarVariable name="profile[3].phi_min" valueReference="426" description="Profile station 3: running minimum of torsion since initialization" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 428 --><ScalarVariable name="profile[3].phi_max" valueReference="427" description="Profile station 3: running maximum of torsion since initialization" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 429 --><ScalarVariable name="profile[3].M_y" valueReference="428" description="Profile station 3: bending moment of the sway deflection" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 430 --><ScalarVariable name="profile[3].M_y_min" valueReference="429" description="Profile station 3: running minimum of bending moment of the sway deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 431 --><ScalarVariable name="profile[3].M_y_max" valueReference="430" description="Profile station 3: running maximum of bending moment of the sway deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 432 --><ScalarVariable name="profile[3].M_z" valueReference="431" description="Profile station 3: bending moment of the heave deflection" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 433 --><ScalarVariable name="profile[3].M_z_min" valueReference="432" description="Profile station 3: running minimum of bending moment of the heave deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 434 --><ScalarVariable name="profile[3].M_z_max" valueReference="433" description="Profile station 3: running maximum of bending moment of the heave deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 435 --><ScalarVariable name="profile[4].w_y" valueReference="434" description="Profile station 4: sway" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 436 --><ScalarVariable name="profile[4].w_y_min" valueReference="435" description="Profile station 4: running minimum of sway since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 437 --><ScalarVariable name="profile[4].w_y_max" valueReference="436" description="Profile station 4: running maximum of sway since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 438 --><ScalarVariable name="profile[4].w_z" valueReference="437" description="Profile station 4: heave (total)" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 439 --><ScalarVariable name="profile[4].w_z_min" valueReference="438" description="Profile station 4: running minimum of heave (total) since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 440 --><ScalarVariable name="profile[4].w_z_max" valueReference="439" description="Profile station 4: running maximum of heave (total) since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 441 --><ScalarVariable name="profile[4].phi" valueReference="440" description="Profile station 4: torsion" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 442 --><ScalarVariable name="profile[4].phi_min" valueReference="441" description="Profile station 4: running minimum of torsion since initialization" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 443 --><ScalarVariable name="profile[4].phi_max" valueReference="442" description="Profile station 4: running maximum of torsion since initialization" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 444 --><ScalarVariable name="profile[4].M_y" valueReference="443" description="Profile station 4: bending moment of the sway deflection" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 445 --><ScalarVariable name="profile[4].M_y_min" valueReference="444" description="Profile station 4: running minimum of bending moment of the sway deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 446 --><ScalarVariable name="profile[4].M_y_max" valueReference="445" description="Profile station 4: running maximum of bending moment of the sway deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 447 --><ScalarVariable name="profile[4].M_z" valueReference="446" description="Profile station 4: bending moment of the heave deflection" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 448 --><ScalarVariable name="profile[4].M_z_min" valueReference="447" description="Profile station 4: running minimum of bending moment of the heave deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 449 --><ScalarVariable name="profile[4].M_z_max" valueReference="448" description="Profile station 4: running maximum of bending moment of the heave deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 450 --><ScalarVariable name="profile[5].w_y" valueReference="449" description="Profile station 5: sway" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 451 --><ScalarVariable name="profile[5].w_y_min" valueReference="450" description="Profile station 5: running minimum of sway since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 452 --><ScalarVariable name="profile[5].w_y_max" valueReference="451" description="Profile station 5: running maximum of sway since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 453 --><ScalarVariable name="profile[5].w_z" valueReference="452" description="Profile station 5: heave (total)" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 454 --><ScalarVariable name="profile[5].w_z_min" valueReference="453" description="Profile station 5: running minimum of heave (total) since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 455 --><ScalarVariable name="profile[5].w_z_max" valueReference="454" description="Profile station 5: running maximum of heave (total) since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 456 --><ScalarVariable name="profile[5].phi" valueReference="455" description="Profile station 5: torsion" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 457 --><ScalarVariable name="profile[5].phi_min" valueReference="456" description="Profile station 5: running minimum of torsion since initialization" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 458 --><ScalarVariable name="profile[5].phi_max" valueReference="457" description="Profile station 5: running maximum of torsion since initialization" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 459 --><ScalarVariable name="profile[5].M_y" valueReference="458" description="Profile station 5: bending moment of the sway deflection" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 460 --><ScalarVariable name="profile[5].M_y_min" valueReference="459" description="Profile station 5: running minimum of bending moment of the sway deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 461 --><ScalarVariable name="profile[5].M_y_max" valueReference="460" description="Profile station 5: running maximum of bending moment of the sway deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 462 --><ScalarVariable name="profile[5].M_z" valueReference="461" description="Profile station 5: bending moment of the heave deflection" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 463 --><ScalarVariable name="profile[5].M_z_min" valueReference="462" description="Profile station 5: running minimum of bending moment of the heave deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 464 --><ScalarVariable name="profile[5].M_z_max" valueReference="463" description="Profile station 5: running maximum of bending moment of the heave deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 465 --><ScalarVariable name="profile[6].w_y" valueReference="464" description="Profile station 6: sway" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 466 --><ScalarVariable name="profile[6].w_y_min" valueReference="465" description="Profile station 6: running minimum of sway since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 467 --><ScalarVariable name="profile[6].w_y_max" valueReference="466" description="Profile station 6: running maximum of sway since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 468 --><ScalarVariable name="profile[6].w_z" valueReference="467" description="Profile station 6: heave (total)" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 469 --><ScalarVariable name="profile[6].w_z_min" valueReference="468" description="Profile station 6: running minimum of heave (total) since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 470 --><ScalarVariable name="profile[6].w_z_max" valueReference="469" description="Profile station 6: running maximum of heave (total) since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 471 --><ScalarVariable name="profile[6].phi" valueReference="470" description="Profile station 6: torsion" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 472 --><ScalarVariable name="profile[6].phi_min" valueReference="471" description="Profile station 6: running minimum of torsion since initialization" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 473 --><ScalarVariable name="profile[6].phi_max" valueReference="472" description="Profile station 6: running maximum of torsion since initialization" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 474 --><ScalarVariable name="profile[6].M_y" valueReference="473" description="Profile station 6: bending moment of the sway deflection" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 475 --><ScalarVariable name="profile[6].M_y_min" valueReference="474" description="Profile station 6: running minimum of bending moment of the sway deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 476 --><ScalarVariable name="profile[6].M_y_max" valueReference="475" description="Profile station 6: running maximum of bending moment of the sway deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 477 --><ScalarVariable name="profile[6].M_z" valueReference="476" description="Profile station 6: bending moment of the heave deflection" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 478 --><ScalarVariable name="profile[6].M_z_min" valueReference="477" description="Profile station 6: running minimum of bending moment of the heave deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 479 --><ScalarVariable name="profile[6].M_z_max" valueReference="478" description="Profile station 6: running maximum of bending moment of the heave deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 480 --><ScalarVariable name="profile[7].w_y" valueReference="479" description="Profile station 7: sway" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 481 --><ScalarVariable name="profile[7].w_y_min" valueReference="480" description="Profile station 7: running minimum of sway since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 482 --><ScalarVariable name="profile[7].w_y_max" valueReference="481" description="Profile station 7: running maximum of sway since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 483 --><ScalarVariable name="profile[7].w_z" valueReference="482" description="Profile station 7: heave (total)" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 484 --><ScalarVariable name="profile[7].w_z_min" valueReference="483" description="Profile station 7: running minimum of heave (total) since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 485 --><ScalarVariable name="profile[7].w_z_max" valueReference="484" description="Profile station 7: running maximum of heave (total) since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 486 --><ScalarVariable name="profile[7].phi" valueReference="485" description="Profile station 7: torsion" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 487 --><ScalarVariable name="profile[7].phi_min" valueReference="486" description="Profile station 7: running minimum of torsion since initialization" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 488 --><ScalarVariable name="profile[7].phi_max" valueReference="487" description="Profile station 7: running maximum of torsion since initialization" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 489 --><ScalarVariable name="profile[7].M_y" valueReference="488" description="Profile station 7: bending moment of the sway deflection" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 490 --><ScalarVariable name="profile[7].M_y_min" valueReference="489" description="Profile station 7: running minimum of bending moment of the sway deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 491 --><ScalarVariable name="profile[7].M_y_max" valueReference="490" description="Profile station 7: running maximum of bending moment of the sway deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 492 --><ScalarVariable name="profile[7].M_z" valueReference="491" description="Profile station 7: bending moment of the heave deflection" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 493 --><ScalarVariable name="profile[7].M_z_min" valueReference="492" description="Profile station 7: running minimum of bending moment of the heave deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 494 --><ScalarVariable name="profile[7].M_z_max" valueReference="493" description="Profile station 7: running maximum of bending moment of the heave deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 495 --><ScalarVariable name="profile[8].w_y" valueReference="494" description="Profile station 8: sway" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 496 --><ScalarVariable name="profile[8].w_y_min" valueReference="495" description="Profile station 8: running minimum of sway since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 497 --><ScalarVariable name="profile[8].w_y_max" valueReference="496" description="Profile station 8: running maximum of sway since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 498 --><ScalarVariable name="profile[8].w_z" valueReference="497" description="Profile station 8: heave (total)" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 499 --><ScalarVariable name="profile[8].w_z_min" valueReference="498" description="Profile station 8: running minimum of heave (total) since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 500 --><ScalarVariable name="profile[8].w_z_max" valueReference="499" description="Profile station 8: running maximum of heave (total) since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 501 --><ScalarVariable name="profile[8].phi" valueReference="500" description="Profile station 8: torsion" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 502 --><ScalarVariable name="profile[8].phi_min" valueReference="501" description="Profile station 8: running minimum of torsion since initialization" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 503 --><ScalarVariable name="profile[8].phi_max" valueReference="502" description="Profile station 8: running maximum of torsion since initialization" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 504 --><ScalarVariable name="profile[8].M_y" valueReference="503" description="Profile station 8: bending moment of the sway deflection" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 505 --><ScalarVariable name="profile[8].M_y_min" valueReference="504" description="Profile station 8: running minimum of bending moment of the sway deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 506 --><ScalarVariable name="profile[8].M_y_max" valueReference="505" description="Profile station 8: running maximum of bending moment of the sway deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 507 --><ScalarVariable name="profile[8].M_z" valueReference="506" description="Profile station 8: bending moment of the heave deflection" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 508 --><ScalarVariable name="profile[8].M_z_min" valueReference="507" description="Profile station 8: running minimum of bending moment of the heave deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 509 --><ScalarVariable name="profile[8].M_z_max" valueReference="508" description="Profile station 8: running maximum of bending moment of the heave deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 510 --><ScalarVariable name="profile[9].w_y" valueReference="509" description="Profile station 9: sway" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 511 --><ScalarVariable name="profile[9].w_y_min" valueReference="510" description="Profile station 9: running minimum of sway since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 512 --><ScalarVariable name="profile[9].w_y_max" valueReference="511" description="Profile station 9: running maximum of sway since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 513 --><ScalarVariable name="profile[9].w_z" valueReference="512" description="Profile station 9: heave (total)" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 514 --><ScalarVariable name="profile[9].w_z_min" valueReference="513" description="Profile station 9: running minimum of heave (total) since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 515 --><ScalarVariable name="profile[9].w_z_max" valueReference="514" description="Profile station 9: running maximum of heave (total) since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 516 --><ScalarVariable name="profile[9].phi" valueReference="515" description="Profile station 9: torsion" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 517 --><ScalarVariable name="profile[9].phi_min" valueReference="516" description="Profile station 9: running minimum of torsion since initialization" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 518 --><ScalarVariable name="profile[9].phi_max" valueReference="517" description="Profile station 9: running maximum of torsion since initialization" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 519 --><ScalarVariable name="profile[9].M_y" valueReference="518" description="Profile station 9: bending moment of the sway deflection" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 520 --><ScalarVariable name="profile[9].M_y_min" valueReference="519" description="Profile station 9: running minimum of bending moment of the sway deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 521 --><ScalarVariable name="profile[9].M_y_max" valueReference="520" description="Profile station 9: running maximum of bending moment of the sway deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 522 --><ScalarVariable name="profile[9].M_z" valueReference="521" description="Profile station 9: bending moment of the heave deflection" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 523 --><ScalarVariable name="profile[9].M_z_min" valueReference="522" description="Profile station 9: running minimum of bending moment of the heave deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 524 --><ScalarVariable name="profile[9].M_z_max" valueReference="523" description="Profile station 9: running maximum of bending moment of the heave deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 525 --><ScalarVariable name="profile[10].w_y" valueReference="524" description="Profile station 10: sway" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 526 --><ScalarVariable name="profile[10].w_y_min" valueReference="525" description="Profile station 10: running minimum of sway since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 527 --><ScalarVariable name="profile[10].w_y_max" valueReference="526" description="Profile station 10: running maximum of sway since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 528 --><ScalarVariable name="profile[10].w_z" valueReference="527" description="Profile station 10: heave (total)" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 529 --><ScalarVariable name="profile[10].w_z_min" valueReference="528" description="Profile station 10: running minimum of heave (total) since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 530 --><ScalarVariable name="profile[10].w_z_max" valueReference="529" description="Profile station 10: running maximum of heave (total) since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 531 --><ScalarVariable name="profile[10].phi" valueReference="530" description="Profile station 10: torsion" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 532 --><ScalarVariable name="profile[10].phi_min" valueReference="531" description="Profile station 10: running minimum of torsion since initialization" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 533 --><ScalarVariable name="profile[10].phi_max" valueReference="532" description="Profile station 10: running maximum of torsion since initialization" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 534 --><ScalarVariable name="profile[10].M_y" valueReference="533" description="Profile station 10: bending moment of the sway deflection" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 535 --><ScalarVariable name="profile[10].M_y_min" valueReference="534" description="Profile station 10: running minimum of bending moment of the sway deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 536 --><ScalarVariable name="profile[10].M_y_max" valueReference="535" description="Profile station 10: running maximum of bending moment of the sway deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 537 --><ScalarVariable name="profile[10].M_z" valueReference="536" description="Profile station 10: bending moment of the heave deflection" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 538 --><ScalarVariable name="profile[10].M_z_min" valueReference="537" description="Profile station 10: running minimum of bending moment of the heave deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 539 --><ScalarVariable name="profile[10].M_z_max" valueReference="538" description="Profile station 10: running maximum of bending moment of the heave deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 540 --><ScalarVariable name="profile[11].w_y" valueReference="539" description="Profile station 11: sway" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 541 --><ScalarVariable name="profile[11].w_y_min" valueReference="540" description="Profile station 11: running minimum of sway since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 542 --><ScalarVariable name="profile[11].w_y_max" valueReference="541" description="Profile station 11: running maximum of sway since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 543 --><ScalarVariable name="profile[11].w_z" valueReference="542" description="Profile station 11: heave (total)" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 544 --><ScalarVariable name="profile[11].w_z_min" valueReference="543" description="Profile station 11: running minimum of heave (total) since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 545 --><ScalarVariable name="profile[11].w_z_max" valueReference="544" description="Profile station 11: running maximum of heave (total) since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 546 --><ScalarVariable name="profile[11].phi" valueReference="545" description="Profile station 11: torsion" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 547 --><ScalarVariable name="profile[11].phi_min" valueReference="546" description="Profile station 11: running minimum of torsion since initialization" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 548 --><ScalarVariable name="profile[11].phi_max" valueReference="547" description="Profile station 11: running maximum of torsion since initialization" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 549 --><ScalarVariable name="profile[11].M_y" valueReference="548" description="Profile station 11: bending moment of the sway deflection" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 550 --><ScalarVariable name="profile[11].M_y_min" valueReference="549" description="Profile station 11: running minimum of bending moment of the sway deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 551 --><ScalarVariable name="profile[11].M_y_max" valueReference="550" description="Profile station 11: running maximum of bending moment of the sway deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 552 --><ScalarVariable name="profile[11].M_z" valueReference="551" description="Profile station 11: bending moment of the heave deflection" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 553 --><ScalarVariable name="profile[11].M_z_min" valueReference="552" description="Profile station 11: running minimum of bending moment of the heave deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 554 --><ScalarVariable name="profile[11].M_z_max" valueReference="553" description="Profile station 11: running maximum of bending moment of the heave deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 555 --><ScalarVariable name="profile[12].w_y" valueReference="554" description="Profile station 12: sway" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 556 --><ScalarVariable name="profile[12].w_y_min" valueReference="555" description="Profile station 12: running minimum of sway since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 557 --><ScalarVariable name="profile[12].w_y_max" valueReference="556" description="Profile station 12: running maximum of sway since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 558 --><ScalarVariable name="profile[12].w_z" valueReference="557" description="Profile station 12: heave (total)" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 559 --><ScalarVariable name="profile[12].w_z_min" valueReference="558" description="Profile station 12: running minimum of heave (total) since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 560 --><ScalarVariable name="profile[12].w_z_max" valueReference="559" description="Profile station 12: running maximum of heave (total) since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 561 --><ScalarVariable name="profile[12].phi" valueReference="560" description="Profile station 12: torsion" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 562 --><ScalarVariable name="profile[12].phi_min" valueReference="561" description="Profile station 12: running minimum of torsion since initialization" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 563 --><ScalarVariable name="profile[12].phi_max" valueReference="562" description="Profile station 12: running maximum of torsion since initialization" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 564 --><ScalarVariable name="profile[12].M_y" valueReference="563" description="Profile station 12: bending moment of the sway deflection" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 565 --><ScalarVariable name="profile[12].M_y_min" valueReference="564" description="Profile station 12: running minimum of bending moment of the sway deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 566 --><ScalarVariable name="profile[12].M_y_max" valueReference="565" description="Profile station 12: running maximum of bending moment of the sway deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 567 --><ScalarVariable name="profile[12].M_z" valueReference="566" description="Profile station 12: bending moment of the heave deflection" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 568 --><ScalarVariable name="profile[12].M_z_min" valueReference="567" description="Profile station 12: running minimum of bending moment of the heave deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 569 --><ScalarVariable name="profile[12].M_z_max" valueReference="568" description="Profile station 12: running maximum of bending moment of the heave deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 570 --><ScalarVariable name="profile[13].w_y" valueReference="569" description="Profile station 13: sway" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 571 --><ScalarVariable name="profile[13].w_y_min" valueReference="570" description="Profile station 13: running minimum of sway since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 572 --><ScalarVariable name="profile[13].w_y_max" valueReference="571" description="Profile station 13: running maximum of sway since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 573 --><ScalarVariable name="profile[13].w_z" valueReference="572" description="Profile station 13: heave (total)" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 574 --><ScalarVariable name="profile[13].w_z_min" valueReference="573" description="Profile station 13: running minimum of heave (total) since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 575 --><ScalarVariable name="profile[13].w_z_max" valueReference="574" description="Profile station 13: running maximum of heave (total) since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 576 --><ScalarVariable name="profile[13].phi" valueReference="575" description="Profile station 13: torsion" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 577 --><ScalarVariable name="profile[13].phi_min" valueReference="576" description="Profile station 13: running minimum of torsion since initialization" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 578 --><ScalarVariable name="profile[13].phi_max" valueReference="577" description="Profile station 13: running maximum of torsion since initialization" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 579 --><ScalarVariable name="profile[13].M_y" valueReference="578" description="Profile station 13: bending moment of the sway deflection" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 580 --><ScalarVariable name="profile[13].M_y_min" valueReference="579" description="Profile station 13: running minimum of bending moment of the sway deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 581 --><ScalarVariable name="profile[13].M_y_max" valueReference="580" description="Profile station 13: running maximum of bending moment of the sway deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 582 --><ScalarVariable name="profile[13].M_z" valueReference="581" description="Profile station 13: bending moment of the heave deflection" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 583 --><ScalarVariable name="profile[13].M_z_min" valueReference="582" description="Profile station 13: running minimum of bending moment of the heave deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 584 --><ScalarVariable name="profile[13].M_z_max" valueReference="583" description="Profile station 13: running maximum of bending moment of the heave deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 585 --><ScalarVariable name="profile[14].w_y" valueReference="584" description="Profile station 14: sway" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 586 --><ScalarVariable name="profile[14].w_y_min" valueReference="585" description="Profile station 14: running minimum of sway since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 587 --><ScalarVariable name="profile[14].w_y_max" valueReference="586" description="Profile station 14: running maximum of sway since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 588 --><ScalarVariable name="profile[14].w_z" valueReference="587" description="Profile station 14: heave (total)" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 589 --><ScalarVariable name="profile[14].w_z_min" valueReference="588" description="Profile station 14: running minimum of heave (total) since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 590 --><ScalarVariable name="profile[14].w_z_max" valueReference="589" description="Profile station 14: running maximum of heave (total) since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 591 --><ScalarVariable name="profile[14].phi" valueReference="590" description="Profile station 14: torsion" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 592 --><ScalarVariable name="profile[14].phi_min" valueReference="591" description="Profile station 14: running minimum of torsion since initialization" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 593 --><ScalarVariable name="profile[14].phi_max" valueReference="592" description="Profile station 14: running maximum of torsion since initialization" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 594 --><ScalarVariable name="profile[14].M_y" valueReference="593" description="Profile station 14: bending moment of the sway deflection" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 595 --><ScalarVariable name="profile[14].M_y_min" valueReference="594" description="Profile station 14: running minimum of bending moment of the sway deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 596 --><ScalarVariable name="profile[14].M_y_max" valueReference="595" description="Profile station 14: running maximum of bending moment of the sway deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 597 --><ScalarVariable name="profile[14].M_z" valueReference="596" description="Profile station 14: bending moment of the heave deflection" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 598 --><ScalarVariable name="profile[14].M_z_min" valueReference="597" description="Profile station 14: running minimum of bending moment of the heave deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 599 --><ScalarVariable name="profile[14].M_z_max" valueReference="598" description="Profile station 14: running maximum of bending moment of the heave deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 600 --><ScalarVariable name="profile[15].w_y" valueReference="599" description="Profile station 15: sway" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 601 --><ScalarVariable name="profile[15].w_y_min" valueReference="600" description="Profile station 15: running minimum of sway since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 602 --><ScalarVariable name="profile[15].w_y_max" valueReference="601" description="Profile station 15: running maximum of sway since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 603 --><ScalarVariable name="profile[15].w_z" valueReference="602" description="Profile station 15: heave (total)" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 604 --><ScalarVariable name="profile[15].w_z_min" valueReference="603" description="Profile station 15: running minimum of heave (total) since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 605 --><ScalarVariable name="profile[15].w_z_max" valueReference="604" description="Profile station 15: running maximum of heave (total) since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 606 --><ScalarVariable name="profile[15].phi" valueReference="605" description="Profile station 15: torsion" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 607 --><ScalarVariable name="profile[15].phi_min" valueReference="606" description="Profile station 15: running minimum of torsion since initialization" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 608 --><ScalarVariable name="profile[15].phi_max" valueReference="607" description="Profile station 15: running maximum of torsion since initialization" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 609 --><ScalarVariable name="profile[15].M_y" valueReference="608" description="Profile station 15: bending moment of the sway deflection" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 610 --><ScalarVariable name="profile[15].M_y_min" valueReference="609" description="Profile station 15: running minimum of bending moment of the sway deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 611 --><ScalarVariable name="profile[15].M_y_max" valueReference="610" description="Profile station 15: running maximum of bending moment of the sway deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 612 --><ScalarVariable name="profile[15].M_z" valueReference="611" description="Profile station 15: bending moment of the heave deflection" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 613 --><ScalarVariable name="profile[15].M_z_min" valueReference="612" description="Profile station 15: running minimum of bending moment of the heave deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 614 --><ScalarVariable name="profile[15].M_z_max" valueReference="613" description="Profile station 15: running maximum of bending moment of the heave deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 615 --><ScalarVariable name="profile[16].w_y" valueReference="614" description="Profile station 16: sway" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 616 --><ScalarVariable name="profile[16].w_y_min" valueReference="615" description="Profile station 16: running minimum of sway since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 617 --><ScalarVariable name="profile[16].w_y_max" valueReference="616" description="Profile station 16: running maximum of sway since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 618 --><ScalarVariable name="profile[16].w_z" valueReference="617" description="Profile station 16: heave (total)" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 619 --><ScalarVariable name="profile[16].w_z_min" valueReference="618" description="Profile station 16: running minimum of heave (total) since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 620 --><ScalarVariable name="profile[16].w_z_max" valueReference="619" description="Profile station 16: running maximum of heave (total) since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 621 --><ScalarVariable name="profile[16].phi" valueReference="620" description="Profile station 16: torsion" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 622 --><ScalarVariable name="profile[16].phi_min" valueReference="621" description="Profile station 16: running minimum of torsion since initialization" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 623 --><ScalarVariable name="profile[16].phi_max" valueReference="622" description="Profile station 16: running maximum of torsion since initialization" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 624 --><ScalarVariable name="profile[16].M_y" valueReference="623" description="Profile station 16: bending moment of the sway deflection" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 625 --><ScalarVariable name="profile[16].M_y_min" valueReference="624" description="Profile station 16: running minimum of bending moment of the sway deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 626 --><ScalarVariable name="profile[16].M_y_max" valueReference="625" description="Profile station 16: running maximum of bending moment of the sway deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 627 --><ScalarVariable name="profile[16].M_z" valueReference="626" description="Profile station 16: bending moment of the heave deflection" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 628 --><ScalarVariable name="profile[16].M_z_min" valueReference="627" description="Profile station 16: running minimum of bending moment of the heave deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 629 --><ScalarVariable name="profile[16].M_z_max" valueReference="628" description="Profile station 16: running maximum of bending moment of the heave deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 630 --><ScalarVariable name="profile[17].w_y" valueReference="629" description="Profile station 17: sway" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 631 --><ScalarVariable name="profile[17].w_y_min" valueReference="630" description="Profile station 17: running minimum of sway since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 632 --><ScalarVariable name="profile[17].w_y_max" valueReference="631" description="Profile station 17: running maximum of sway since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 633 --><ScalarVariable name="profile[17].w_z" valueReference="632" description="Profile station 17: heave (total)" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 634 --><ScalarVariable name="profile[17].w_z_min" valueReference="633" description="Profile station 17: running minimum of heave (total) since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 635 --><ScalarVariable name="profile[17].w_z_max" valueReference="634" description="Profile station 17: running maximum of heave (total) since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 636 --><ScalarVariable name="profile[17].phi" valueReference="635" description="Profile station 17: torsion" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 637 --><ScalarVariable name="profile[17].phi_min" valueReference="636" description="Profile station 17: running minimum of torsion since initialization" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 638 --><ScalarVariable name="profile[17].phi_max" valueReference="637" description="Profile station 17: running maximum of torsion since initialization" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 639 --><ScalarVariable name="profile[17].M_y" valueReference="638" description="Profile station 17: bending moment of the sway deflection" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 640 --><ScalarVariable name="profile[17].M_y_min" valueReference="639" description="Profile station 17: running minimum of bending moment of the sway deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 641 --><ScalarVariable name="profile[17].M_y_max" valueReference="640" description="Profile station 17: running maximum of bending moment of the sway deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 642 --><ScalarVariable name="profile[17].M_z" valueReference="641" description="Profile station 17: bending moment of the heave deflection" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 643 --><ScalarVariable name="profile[17].M_z_min" valueReference="642" description="Profile station 17: running minimum of bending moment of the heave deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 644 --><ScalarVariable name="profile[17].M_z_max" valueReference="643" description="Profile station 17: running maximum of bending moment of the heave deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 645 --><ScalarVariable name="profile[18].w_y" valueReference="644" description="Profile station 18: sway" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 646 --><ScalarVariable name="profile[18].w_y_min" valueReference="645" description="Profile station 18: running minimum of sway since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 647 --><ScalarVariable name="profile[18].w_y_max" valueReference="646" description="Profile station 18: running maximum of sway since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 648 --><ScalarVariable name="profile[18].w_z" valueReference="647" description="Profile station 18: heave (total)" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 649 --><ScalarVariable name="profile[18].w_z_min" valueReference="648" description="Profile station 18: running minimum of heave (total) since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 650 --><ScalarVariable name="profile[18].w_z_max" valueReference="649" description="Profile station 18: running maximum of heave (total) since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 651 --><ScalarVariable name="profile[18].phi" valueReference="650" description="Profile station 18: torsion" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 652 --><ScalarVariable name="profile[18].phi_min" valueReference="651" description="Profile station 18: running minimum of torsion since initialization" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 653 --><ScalarVariable name="profile[18].phi_max" valueReference="652" description="Profile station 18: running maximum of torsion since initialization" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 654 --><ScalarVariable name="profile[18].M_y" valueReference="653" description="Profile station 18: bending moment of the sway deflection" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 655 --><ScalarVariable name="profile[18].M_y_min" valueReference="654" description="Profile station 18: running minimum of bending moment of the sway deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 656 --><ScalarVariable name="profile[18].M_y_max" valueReference="655" description="Profile station 18: running maximum of bending moment of the sway deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 657 --><ScalarVariable name="profile[18].M_z" valueReference="656" description="Profile station 18: bending moment of the heave deflection" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 658 --><ScalarVariable name="profile[18].M_z_min" valueReference="657" description="Profile station 18: running minimum of bending moment of the heave deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 659 --><ScalarVariable name="profile[18].M_z_max" valueReference="658" description="Profile station 18: running maximum of bending moment of the heave deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 660 --><ScalarVariable name="profile[19].w_y" valueReference="659" description="Profile station 19: sway" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 661 --><ScalarVariable name="profile[19].w_y_min" valueReference="660" description="Profile station 19: running minimum of sway since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 662 --><ScalarVariable name="profile[19].w_y_max" valueReference="661" description="Profile station 19: running maximum of sway since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 663 --><ScalarVariable name="profile[19].w_z" valueReference="662" description="Profile station 19: heave (total)" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 664 --><ScalarVariable name="profile[19].w_z_min" valueReference="663" description="Profile station 19: running minimum of heave (total) since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 665 --><ScalarVariable name="profile[19].w_z_max" valueReference="664" description="Profile station 19: running maximum of heave (total) since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 666 --><ScalarVariable name="profile[19].phi" valueReference="665" description="Profile station 19: torsion" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 667 --><ScalarVariable name="profile[19].phi_min" valueReference="666" description="Profile station 19: running minimum of torsion since initialization" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 668 --><ScalarVariable name="profile[19].phi_max" valueReference="667" description="Profile station 19: running maximum of torsion since initialization" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 669 --><ScalarVariable name="profile[19].M_y" valueReference="668" description="Profile station 19: bending moment of the sway deflection" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 670 --><ScalarVariable name="profile[19].M_y_min" valueReference="669" description="Profile station 19: running minimum of bending moment of the sway deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 671 --><ScalarVariable name="profile[19].M_y_max" valueReference="670" description="Profile station 19: running maximum of bending moment of the sway deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 672 --><ScalarVariable name="profile[19].M_z" valueReference="671" description="Profile station 19: bending moment of the heave deflection" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 673 --><ScalarVariable name="profile[19].M_z_min" valueReference="672" description="Profile station 19: running minimum of bending moment of the heave deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 674 --><ScalarVariable name="profile[19].M_z_max" valueReference="673" description="Profile station 19: running maximum of bending moment of the heave deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 675 --><ScalarVariable name="profile[20].w_y" valueReference="674" description="Profile station 20: sway" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 676 --><ScalarVariable name="profile[20].w_y_min" valueReference="675" description="Profile station 20: running minimum of sway since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 677 --><ScalarVariable name="profile[20].w_y_max" valueReference="676" description="Profile station 20: running maximum of sway since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 678 --><ScalarVariable name="profile[20].w_z" valueReference="677" description="Profile station 20: heave (total)" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 679 --><ScalarVariable name="profile[20].w_z_min" valueReference="678" description="Profile station 20: running minimum of heave (total) since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 680 --><ScalarVariable name="profile[20].w_z_max" valueReference="679" description="Profile station 20: running maximum of heave (total) since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 681 --><ScalarVariable name="profile[20].phi" valueReference="680" description="Profile station 20: torsion" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 682 --><ScalarVariable name="profile[20].phi_min" valueReference="681" description="Profile station 20: running minimum of torsion since initialization" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 683 --><ScalarVariable name="profile[20].phi_max" valueReference="682" description="Profile station 20: running maximum of torsion since initialization" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 684 --><ScalarVariable name="profile[20].M_y" valueReference="683" description="Profile station 20: bending moment of the sway deflection" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 685 --><ScalarVariable name="profile[20].M_y_min" valueReference="684" description="Profile station 20: running minimum of bending moment of the sway deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 686 --><ScalarVariable name="profile[20].M_y_max" valueReference="685" description="Profile station 20: running maximum of bending moment of the sway deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 687 --><ScalarVariable name="profile[20].M_z" valueReference="686" description="Profile station 20: bending moment of the heave deflection" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 688 --><ScalarVariable name="profile[20].M_z_min" valueReference="687" description="Profile station 20: running minimum of bending moment of the heave deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 689 --><ScalarVariable name="profile[20].M_z_max" valueReference="688" description="Profile station 20: running maximum of bending moment of the heave deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 690 --><ScalarVariable name="profile[21].w_y" valueReference="689" description="Profile station 21: sway" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 691 --><ScalarVariable name="profile[21].w_y_min" valueReference="690" description="Profile station 21: running minimum of sway since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 692 --><ScalarVariable name="profile[21].w_y_max" valueReference="691" description="Profile station 21: running maximum of sway since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 693 --><ScalarVariable name="profile[21].w_z" valueReference="692" description="Profile station 21: heave (total)" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 694 --><ScalarVariable name="profile[21].w_z_min" valueReference="693" description="Profile station 21: running minimum of heave (total) since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 695 --><ScalarVariable name="profile[21].w_z_max" valueReference="694" description="Profile station 21: running maximum of heave (total) since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 696 --><ScalarVariable name="profile[21].phi" valueReference="695" description="Profile station 21: torsion" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 697 --><ScalarVariable name="profile[21].phi_min" valueReference="696" description="Profile station 21: running minimum of torsion since initialization" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 698 --><ScalarVariable name="profile[21].phi_max" valueReference="697" description="Profile station 21: running maximum of torsion since initialization" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 699 --><ScalarVariable name="profile[21].M_y" valueReference="698" description="Profile station 21: bending moment of the sway deflection" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 700 --><ScalarVariable name="profile[21].M_y_min" valueReference="699" description="Profile station 21: running minimum of bending moment of the sway deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 701 --><ScalarVariable name="profile[21].M_y_max" valueReference="700" description="Profile station 21: running maximum of bending moment of the sway deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 702 --><ScalarVariable name="profile[21].M_z" valueReference="701" description="Profile station 21: bending moment of the heave deflection" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 703 --><ScalarVariable name="profile[21].M_z_min" valueReference="702" description="Profile station 21: running minimum of bending moment of the heave deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 704 --><ScalarVariable name="profile[21].M_z_max" valueReference="703" description="Profile station 21: running maximum of bending moment of the heave deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 705 --><ScalarVariable name="profile[22].w_y" valueReference="704" description="Profile station 22: sway" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 706 --><ScalarVariable name="profile[22].w_y_min" valueReference="705" description="Profile station 22: running minimum of sway since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 707 --><ScalarVariable name="profile[22].w_y_max" valueReference="706" description="Profile station 22: running maximum of sway since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 708 --><ScalarVariable name="profile[22].w_z" valueReference="707" description="Profile station 22: heave (total)" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 709 --><ScalarVariable name="profile[22].w_z_min" valueReference="708" description="Profile station 22: running minimum of heave (total) since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 710 --><ScalarVariable name="profile[22].w_z_max" valueReference="709" description="Profile station 22: running maximum of heave (total) since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 711 --><ScalarVariable name="profile[22].phi" valueReference="710" description="Profile station 22: torsion" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 712 --><ScalarVariable name="profile[22].phi_min" valueReference="711" description="Profile station 22: running minimum of torsion since initialization" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 713 --><ScalarVariable name="profile[22].phi_max" valueReference="712" description="Profile station 22: running maximum of torsion since initialization" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 714 --><ScalarVariable name="profile[22].M_y" valueReference="713" description="Profile station 22: bending moment of the sway deflection" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 715 --><ScalarVariable name="profile[22].M_y_min" valueReference="714" description="Profile station 22: running minimum of bending moment of the sway deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 716 --><ScalarVariable name="profile[22].M_y_max" valueReference="715" description="Profile station 22: running maximum of bending moment of the sway deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 717 --><ScalarVariable name="profile[22].M_z" valueReference="716" description="Profile station 22: bending moment of the heave deflection" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 718 --><ScalarVariable name="profile[22].M_z_min" valueReference="717" description="Profile station 22: running minimum of bending moment of the heave deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 719 --><ScalarVariable name="profile[22].M_z_max" valueReference="718" description="Profile station 22: running maximum of bending moment of the heave deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 720 --><ScalarVariable name="profile[23].w_y" valueReference="719" description="Profile station 23: sway" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 721 --><ScalarVariable name="profile[23].w_y_min" valueReference="720" description="Profile station 23: running minimum of sway since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 722 --><ScalarVariable name="profile[23].w_y_max" valueReference="721" description="Profile station 23: running maximum of sway since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 723 --><ScalarVariable name="profile[23].w_z" valueReference="722" description="Profile station 23: heave (total)" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 724 --><ScalarVariable name="profile[23].w_z_min" valueReference="723" description="Profile station 23: running minimum of heave (total) since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 725 --><ScalarVariable name="profile[23].w_z_max" valueReference="724" description="Profile station 23: running maximum of heave (total) since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 726 --><ScalarVariable name="profile[23].phi" valueReference="725" description="Profile station 23: torsion" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 727 --><ScalarVariable name="profile[23].phi_min" valueReference="726" description="Profile station 23: running minimum of torsion since initialization" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 728 --><ScalarVariable name="profile[23].phi_max" valueReference="727" description="Profile station 23: running maximum of torsion since initialization" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 729 --><ScalarVariable name="profile[23].M_y" valueReference="728" description="Profile station 23: bending moment of the sway deflection" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 730 --><ScalarVariable name="profile[23].M_y_min" valueReference="729" description="Profile station 23: running minimum of bending moment of the sway deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 731 --><ScalarVariable name="profile[23].M_y_max" valueReference="730" description="Profile station 23: running maximum of bending moment of the sway deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 732 --><ScalarVariable name="profile[23].M_z" valueReference="731" description="Profile station 23: bending moment of the heave deflection" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 733 --><ScalarVariable name="profile[23].M_z_min" valueReference="732" description="Profile station 23: running minimum of bending moment of the heave deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 734 --><ScalarVariable name="profile[23].M_z_max" valueReference="733" description="Profile station 23: running maximum of bending moment of the heave deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 735 --><ScalarVariable name="profile[24].w_y" valueReference="734" description="Profile station 24: sway" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 736 --><ScalarVariable name="profile[24].w_y_min" valueReference="735" description="Profile station 24: running minimum of sway since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 737 --><ScalarVariable name="profile[24].w_y_max" valueReference="736" description="Profile station 24: running maximum of sway since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 738 --><ScalarVariable name="profile[24].w_z" valueReference="737" description="Profile station 24: heave (total)" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 739 --><ScalarVariable name="profile[24].w_z_min" valueReference="738" description="Profile station 24: running minimum of heave (total) since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 740 --><ScalarVariable name="profile[24].w_z_max" valueReference="739" description="Profile station 24: running maximum of heave (total) since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 741 --><ScalarVariable name="profile[24].phi" valueReference="740" description="Profile station 24: torsion" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 742 --><ScalarVariable name="profile[24].phi_min" valueReference="741" description="Profile station 24: running minimum of torsion since initialization" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 743 --><ScalarVariable name="profile[24].phi_max" valueReference="742" description="Profile station 24: running maximum of torsion since initialization" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 744 --><ScalarVariable name="profile[24].M_y" valueReference="743" description="Profile station 24: bending moment of the sway deflection" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 745 --><ScalarVariable name="profile[24].M_y_min" valueReference="744" description="Profile station 24: running minimum of bending moment of the sway deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 746 --><ScalarVariable name="profile[24].M_y_max" valueReference="745" description="Profile station 24: running maximum of bending moment of the sway deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 747 --><ScalarVariable name="profile[24].M_z" valueReference="746" description="Profile station 24: bending moment of the heave deflection" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 748 --><ScalarVariable name="profile[24].M_z_min" valueReference="747" description="Profile station 24: running minimum of bending moment of the heave deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 749 --><ScalarVariable name="profile[24].M_z_max" valueReference="748" description="Profile station 24: running maximum of bending moment of the heave deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 750 --><ScalarVariable name="profile[25].w_y" valueReference="749" description="Profile station 25: sway" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 751 --><ScalarVariable name="profile[25].w_y_min" valueReference="750" description="Profile station 25: running minimum of sway since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 752 --><ScalarVariable name="profile[25].w_y_max" valueReference="751" description="Profile station 25: running maximum of sway since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 753 --><ScalarVariable name="profile[25].w_z" valueReference="752" description="Profile station 25: heave (total)" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 754 --><ScalarVariable name="profile[25].w_z_min" valueReference="753" description="Profile station 25: running minimum of heave (total) since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 755 --><ScalarVariable name="profile[25].w_z_max" valueReference="754" description="Profile station 25: running maximum of heave (total) since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 756 --><ScalarVariable name="profile[25].phi" valueReference="755" description="Profile station 25: torsion" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 757 --><ScalarVariable name="profile[25].phi_min" valueReference="756" description="Profile station 25: running minimum of torsion since initialization" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 758 --><ScalarVariable name="profile[25].phi_max" valueReference="757" description="Profile station 25: running maximum of torsion since initialization" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 759 --><ScalarVariable name="profile[25].M_y" valueReference="758" description="Profile station 25: bending moment of the sway deflection" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 760 --><ScalarVariable name="profile[25].M_y_min" valueReference="759" description="Profile station 25: running minimum of bending moment of the sway deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 761 --><ScalarVariable name="profile[25].M_y_max" valueReference="760" description="Profile station 25: running maximum of bending moment of the sway deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 762 --><ScalarVariable name="profile[25].M_z" valueReference="761" description="Profile station 25: bending moment of the heave deflection" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 763 --><ScalarVariable name="profile[25].M_z_min" valueReference="762" description="Profile station 25: running minimum of bending moment of the heave deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 764 --><ScalarVariable name="profile[25].M_z_max" valueReference="763" description="Profile station 25: running maximum of bending moment of the heave deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 765 --><ScalarVariable name="profile[26].w_y" valueReference="764" description="Profile station 26: sway" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 766 --><ScalarVariable name="profile[26].w_y_min" valueReference="765" description="Profile station 26: running minimum of sway since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 767 --><ScalarVariable name="profile[26].w_y_max" valueReference="766" description="Profile station 26: running maximum of sway since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 768 --><ScalarVariable name="profile[26].w_z" valueReference="767" description="Profile station 26: heave (total)" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 769 --><ScalarVariable name="profile[26].w_z_min" valueReference="768" description="Profile station 26: running minimum of heave (total) since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 770 --><ScalarVariable name="profile[26].w_z_max" valueReference="769" description="Profile station 26: running maximum of heave (total) since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 771 --><ScalarVariable name="profile[26].phi" valueReference="770" description="Profile station 26: torsion" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 772 --><ScalarVariable name="profile[26].phi_min" valueReference="771" description="Profile station 26: running minimum of torsion since initialization" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 773 --><ScalarVariable name="profile[26].phi_max" valueReference="772" description="Profile station 26: running maximum of torsion since initialization" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 774 --><ScalarVariable name="profile[26].M_y" valueReference="773" description="Profile station 26: bending moment of the sway deflection" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 775 --><ScalarVariable name="profile[26].M_y_min" valueReference="774" description="Profile station 26: running minimum of bending moment of the sway deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 776 --><ScalarVariable name="profile[26].M_y_max" valueReference="775" description="Profile station 26: running maximum of bending moment of the sway deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 777 --><ScalarVariable name="profile[26].M_z" valueReference="776" description="Profile station 26: bending moment of the heave deflection" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 778 --><ScalarVariable name="profile[26].M_z_min" valueReference="777" description="Profile station 26: running minimum of bending moment of the heave deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 779 --><ScalarVariable name="profile[26].M_z_max" valueReference="778" description="Profile station 26: running maximum of bending moment of the heave deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 780 --><ScalarVariable name="profile[27].w_y" valueReference="779" description="Profile station 27: sway" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 781 --><ScalarVariable name="profile[27].w_y_min" valueReference="780" description="Profile station 27: running minimum of sway since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 782 --><ScalarVariable name="profile[27].w_y_max" valueReference="781" description="Profile station 27: running maximum of sway since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 783 --><ScalarVariable name="profile[27].w_z" valueReference="782" description="Profile station 27: heave (total)" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 784 --><ScalarVariable name="profile[27].w_z_min" valueReference="783" description="Profile station 27: running minimum of heave (total) since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 785 --><ScalarVariable name="profile[27].w_z_max" valueReference="784" description="Profile station 27: running maximum of heave (total) since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 786 --><ScalarVariable name="profile[27].phi" valueReference="785" description="Profile station 27: torsion" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 787 --><ScalarVariable name="profile[27].phi_min" valueReference="786" description="Profile station 27: running minimum of torsion since initialization" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 788 --><ScalarVariable name="profile[27].phi_max" valueReference="787" description="Profile station 27: running maximum of torsion since initialization" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 789 --><ScalarVariable name="profile[27].M_y" valueReference="788" description="Profile station 27: bending moment of the sway deflection" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 790 --><ScalarVariable name="profile[27].M_y_min" valueReference="789" description="Profile station 27: running minimum of bending moment of the sway deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 791 --><ScalarVariable name="profile[27].M_y_max" valueReference="790" description="Profile station 27: running maximum of bending moment of the sway deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 792 --><ScalarVariable name="profile[27].M_z" valueReference="791" description="Profile station 27: bending moment of the heave deflection" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 793 --><ScalarVariable name="profile[27].M_z_min" valueReference="792" description="Profile station 27: running minimum of bending moment of the heave deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 794 --><ScalarVariable name="profile[27].M_z_max" valueReference="793" description="Profile station 27: running maximum of bending moment of the heave deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 795 --><ScalarVariable name="profile[28].w_y" valueReference="794" description="Profile station 28: sway" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 796 --><ScalarVariable name="profile[28].w_y_min" valueReference="795" description="Profile station 28: running minimum of sway since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 797 --><ScalarVariable name="profile[28].w_y_max" valueReference="796" description="Profile station 28: running maximum of sway since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 798 --><ScalarVariable name="profile[28].w_z" valueReference="797" description="Profile station 28: heave (total)" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 799 --><ScalarVariable name="profile[28].w_z_min" valueReference="798" description="Profile station 28: running minimum of heave (total) since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 800 --><ScalarVariable name="profile[28].w_z_max" valueReference="799" description="Profile station 28: running maximum of heave (total) since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 801 --><ScalarVariable name="profile[28].phi" valueReference="800" description="Profile station 28: torsion" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 802 --><ScalarVariable name="profile[28].phi_min" valueReference="801" description="Profile station 28: running minimum of torsion since initialization" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 803 --><ScalarVariable name="profile[28].phi_max" valueReference="802" description="Profile station 28: running maximum of torsion since initialization" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 804 --><ScalarVariable name="profile[28].M_y" valueReference="803" description="Profile station 28: bending moment of the sway deflection" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 805 --><ScalarVariable name="profile[28].M_y_min" valueReference="804" description="Profile station 28: running minimum of bending moment of the sway deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 806 --><ScalarVariable name="profile[28].M_y_max" valueReference="805" description="Profile station 28: running maximum of bending moment of the sway deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 807 --><ScalarVariable name="profile[28].M_z" valueReference="806" description="Profile station 28: bending moment of the heave deflection" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 808 --><ScalarVariable name="profile[28].M_z_min" valueReference="807" description="Profile station 28: running minimum of bending moment of the heave deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 809 --><ScalarVariable name="profile[28].M_z_max" valueReference="808" description="Profile station 28: running maximum of bending moment of the heave deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 810 --><ScalarVariable name="profile[29].w_y" valueReference="809" description="Profile station 29: sway" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 811 --><ScalarVariable name="profile[29].w_y_min" valueReference="810" description="Profile station 29: running minimum of sway since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 812 --><ScalarVariable name="profile[29].w_y_max" valueReference="811" description="Profile station 29: running maximum of sway since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 813 --><ScalarVariable name="profile[29].w_z" valueReference="812" description="Profile station 29: heave (total)" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 814 --><ScalarVariable name="profile[29].w_z_min" valueReference="813" description="Profile station 29: running minimum of heave (total) since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 815 --><ScalarVariable name="profile[29].w_z_max" valueReference="814" description="Profile station 29: running maximum of heave (total) since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 816 --><ScalarVariable name="profile[29].phi" valueReference="815" description="Profile station 29: torsion" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 817 --><ScalarVariable name="profile[29].phi_min" valueReference="816" description="Profile station 29: running minimum of torsion since initialization" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 818 --><ScalarVariable name="profile[29].phi_max" valueReference="817" description="Profile station 29: running maximum of torsion since initialization" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 819 --><ScalarVariable name="profile[29].M_y" valueReference="818" description="Profile station 29: bending moment of the sway deflection" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 820 --><ScalarVariable name="profile[29].M_y_min" valueReference="819" description="Profile station 29: running minimum of bending moment of the sway deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 821 --><ScalarVariable name="profile[29].M_y_max" valueReference="820" description="Profile station 29: running maximum of bending moment of the sway deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 822 --><ScalarVariable name="profile[29].M_z" valueReference="821" description="Profile station 29: bending moment of the heave deflection" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 823 --><ScalarVariable name="profile[29].M_z_min" valueReference="822" description="Profile station 29: running minimum of bending moment of the heave deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 824 --><ScalarVariable name="profile[29].M_z_max" valueReference="823" description="Profile station 29: running maximum of bending moment of the heave deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 825 --><ScalarVariable name="profile[30].w_y" valueReference="824" description="Profile station 30: sway" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 826 --><ScalarVariable name="profile[30].w_y_min" valueReference="825" description="Profile station 30: running minimum of sway since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 827 --><ScalarVariable name="profile[30].w_y_max" valueReference="826" description="Profile station 30: running maximum of sway since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 828 --><ScalarVariable name="profile[30].w_z" valueReference="827" description="Profile station 30: heave (total)" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 829 --><ScalarVariable name="profile[30].w_z_min" valueReference="828" description="Profile station 30: running minimum of heave (total) since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 830 --><ScalarVariable name="profile[30].w_z_max" valueReference="829" description="Profile station 30: running maximum of heave (total) since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 831 --><ScalarVariable name="profile[30].phi" valueReference="830" description="Profile station 30: torsion" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 832 --><ScalarVariable name="profile[30].phi_min" valueReference="831" description="Profile station 30: running minimum of torsion since initialization" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 833 --><ScalarVariable name="profile[30].phi_max" valueReference="832" description="Profile station 30: running maximum of torsion since initialization" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 834 --><ScalarVariable name="profile[30].M_y" valueReference="833" description="Profile station 30: bending moment of the sway deflection" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 835 --><ScalarVariable name="profile[30].M_y_min" valueReference="834" description="Profile station 30: running minimum of bending moment of the sway deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 836 --><ScalarVariable name="profile[30].M_y_max" valueReference="835" description="Profile station 30: running maximum of bending moment of the sway deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 837 --><ScalarVariable name="profile[30].M_z" valueReference="836" description="Profile station 30: bending moment of the heave deflection" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 838 --><ScalarVariable name="profile[30].M_z_min" valueReference="837" description="Profile station 30: running minimum of bending moment of the heave deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 839 --><ScalarVariable name="profile[30].M_z_max" valueReference="838" description="Profile station 30: running maximum of bending moment of the heave deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 840 --><ScalarVariable name="profile[31].w_y" valueReference="839" description="Profile station 31: sway" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 841 --><ScalarVariable name="profile[31].w_y_min" valueReference="840" description="Profile station 31: running minimum of sway since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 842 --><ScalarVariable name="profile[31].w_y_max" valueReference="841" description="Profile station 31: running maximum of sway since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 843 --><ScalarVariable name="profile[31].w_z" valueReference="842" description="Profile station 31: heave (total)" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 844 --><ScalarVariable name="profile[31].w_z_min" valueReference="843" description="Profile station 31: running minimum of heave (total) since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 845 --><ScalarVariable name="profile[31].w_z_max" valueReference="844" description="Profile station 31: running maximum of heave (total) since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 846 --><ScalarVariable name="profile[31].phi" valueReference="845" description="Profile station 31: torsion" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 847 --><ScalarVariable name="profile[31].phi_min" valueReference="846" description="Profile station 31: running minimum of torsion since initialization" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 848 --><ScalarVariable name="profile[31].phi_max" valueReference="847" description="Profile station 31: running maximum of torsion since initialization" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 849 --><ScalarVariable name="profile[31].M_y" valueReference="848" description="Profile station 31: bending moment of the sway deflection" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 850 --><ScalarVariable name="profile[31].M_y_min" valueReference="849" description="Profile station 31: running minimum of bending moment of the sway deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 851 --><ScalarVariable name="profile[31].M_y_max" valueReference="850" description="Profile station 31: running maximum of bending moment of the sway deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 852 --><ScalarVariable name="profile[31].M_z" valueReference="851" description="Profile station 31: bending moment of the heave deflection" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 853 --><ScalarVariable name="profile[31].M_z_min" valueReference="852" description="Profile station 31: running minimum of bending moment of the heave deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 854 --><ScalarVariable name="profile[31].M_z_max" valueReference="853" description="Profile station 31: running maximum of bending moment of the heave deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 855 --><ScalarVariable name="profile[32].w_y" valueReference="854" description="Profile station 32: sway" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 856 --><ScalarVariable name="profile[32].w_y_min" valueReference="855" description="Profile station 32: running minimum of sway since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 857 --><ScalarVariable name="profile[32].w_y_max" valueReference="856" description="Profile station 32: running maximum of sway since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 858 --><ScalarVariable name="profile[32].w_z" valueReference="857" description="Profile station 32: heave (total)" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 859 --><ScalarVariable name="profile[32].w_z_min" valueReference="858" description="Profile station 32: running minimum of heave (total) since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 860 --><ScalarVariable name="profile[32].w_z_max" valueReference="859" description="Profile station 32: running maximum of heave (total) since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 861 --><ScalarVariable name="profile[32].phi" valueReference="860" description="Profile station 32: torsion" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 862 --><ScalarVariable name="profile[32].phi_min" valueReference="861" description="Profile station 32: running minimum of torsion since initialization" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 863 --><ScalarVariable name="profile[32].phi_max" valueReference="862" description="Profile station 32: running maximum of torsion since initialization" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 864 --><ScalarVariable name="profile[32].M_y" valueReference="863" description="Profile station 32: bending moment of the sway deflection" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 865 --><ScalarVariable name="profile[32].M_y_min" valueReference="864" description="Profile station 32: running minimum of bending moment of the sway deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 866 --><ScalarVariable name="profile[32].M_y_max" valueReference="865" description="Profile station 32: running maximum of bending moment of the sway deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 867 --><ScalarVariable name="profile[32].M_z" valueReference="866" description="Profile station 32: bending moment of the heave deflection" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 868 --><ScalarVariable name="profile[32].M_z_min" valueReference="867" description="Profile station 32: running minimum of bending moment of the heave deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 869 --><ScalarVariable name="profile[32].M_z_max" valueReference="868" description="Profile station 32: running maximum of bending moment of the heave deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 870 --><ScalarVariable name="profile[33].w_y" valueReference="869" description="Profile station 33: sway" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 871 --><ScalarVariable name="profile[33].w_y_min" valueReference="870" description="Profile station 33: running minimum of sway since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 872 --><ScalarVariable name="profile[33].w_y_max" valueReference="871" description="Profile station 33: running maximum of sway since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 873 --><ScalarVariable name="profile[33].w_z" valueReference="872" description="Profile station 33: heave (total)" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 874 --><ScalarVariable name="profile[33].w_z_min" valueReference="873" description="Profile station 33: running minimum of heave (total) since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 875 --><ScalarVariable name="profile[33].w_z_max" valueReference="874" description="Profile station 33: running maximum of heave (total) since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 876 --><ScalarVariable name="profile[33].phi" valueReference="875" description="Profile station 33: torsion" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 877 --><ScalarVariable name="profile[33].phi_min" valueReference="876" description="Profile station 33: running minimum of torsion since initialization" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 878 --><ScalarVariable name="profile[33].phi_max" valueReference="877" description="Profile station 33: running maximum of torsion since initialization" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 879 --><ScalarVariable name="profile[33].M_y" valueReference="878" description="Profile station 33: bending moment of the sway deflection" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 880 --><ScalarVariable name="profile[33].M_y_min" valueReference="879" description="Profile station 33: running minimum of bending moment of the sway deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 881 --><ScalarVariable name="profile[33].M_y_max" valueReference="880" description="Profile station 33: running maximum of bending moment of the sway deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 882 --><ScalarVariable name="profile[33].M_z" valueReference="881" description="Profile station 33: bending moment of the heave deflection" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 883 --><ScalarVariable name="profile[33].M_z_min" valueReference="882" description="Profile station 33: running minimum of bending moment of the heave deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 884 --><ScalarVariable name="profile[33].M_z_max" valueReference="883" description="Profile station 33: running maximum of bending moment of the heave deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 885 --><ScalarVariable name="profile[34].w_y" valueReference="884" description="Profile station 34: sway" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 886 --><ScalarVariable name="profile[34].w_y_min" valueReference="885" description="Profile station 34: running minimum of sway since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 887 --><ScalarVariable name="profile[34].w_y_max" valueReference="886" description="Profile station 34: running maximum of sway since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 888 --><ScalarVariable name="profile[34].w_z" valueReference="887" description="Profile station 34: heave (total)" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 889 --><ScalarVariable name="profile[34].w_z_min" valueReference="888" description="Profile station 34: running minimum of heave (total) since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 890 --><ScalarVariable name="profile[34].w_z_max" valueReference="889" description="Profile station 34: running maximum of heave (total) since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 891 --><ScalarVariable name="profile[34].phi" valueReference="890" description="Profile station 34: torsion" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 892 --><ScalarVariable name="profile[34].phi_min" valueReference="891" description="Profile station 34: running minimum of torsion since initialization" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 893 --><ScalarVariable name="profile[34].phi_max" valueReference="892" description="Profile station 34: running maximum of torsion since initialization" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 894 --><ScalarVariable name="profile[34].M_y" valueReference="893" description="Profile station 34: bending moment of the sway deflection" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 895 --><ScalarVariable name="profile[34].M_y_min" valueReference="894" description="Profile station 34: running minimum of bending moment of the sway deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 896 --><ScalarVariable name="profile[34].M_y_max" valueReference="895" description="Profile station 34: running maximum of bending moment of the sway deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 897 --><ScalarVariable name="profile[34].M_z" valueReference="896" description="Profile station 34: bending moment of the heave deflection" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 898 --><ScalarVariable name="profile[34].M_z_min" valueReference="897" description="Profile station 34: running minimum of bending moment of the heave deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 899 --><ScalarVariable name="profile[34].M_z_max" valueReference="898" description="Profile station 34: running maximum of bending moment of the heave deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 900 --><ScalarVariable name="profile[35].w_y" valueReference="899" description="Profile station 35: sway" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 901 --><ScalarVariable name="profile[35].w_y_min" valueReference="900" description="Profile station 35: running minimum of sway since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 902 --><ScalarVariable name="profile[35].w_y_max" valueReference="901" description="Profile station 35: running maximum of sway since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 903 --><ScalarVariable name="profile[35].w_z" valueReference="902" description="Profile station 35: heave (total)" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 904 --><ScalarVariable name="profile[35].w_z_min" valueReference="903" description="Profile station 35: running minimum of heave (total) since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 905 --><ScalarVariable name="profile[35].w_z_max" valueReference="904" description="Profile station 35: running maximum of heave (total) since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 906 --><ScalarVariable name="profile[35].phi" valueReference="905" description="Profile station 35: torsion" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 907 --><ScalarVariable name="profile[35].phi_min" valueReference="906" description="Profile station 35: running minimum of torsion since initialization" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 908 --><ScalarVariable name="profile[35].phi_max" valueReference="907" description="Profile station 35: running maximum of torsion since initialization" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 909 --><ScalarVariable name="profile[35].M_y" valueReference="908" description="Profile station 35: bending moment of the sway deflection" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 910 --><ScalarVariable name="profile[35].M_y_min" valueReference="909" description="Profile station 35: running minimum of bending moment of the sway deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 911 --><ScalarVariable name="profile[35].M_y_max" valueReference="910" description="Profile station 35: running maximum of bending moment of the sway deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 912 --><ScalarVariable name="profile[35].M_z" valueReference="911" description="Profile station 35: bending moment of the heave deflection" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 913 --><ScalarVariable name="profile[35].M_z_min" valueReference="912" description="Profile station 35: running minimum of bending moment of the heave deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 914 --><ScalarVariable name="profile[35].M_z_max" valueReference="913" description="Profile station 35: running maximum of bending moment of the heave deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 915 --><ScalarVariable name="profile[36].w_y" valueReference="914" description="Profile station 36: sway" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 916 --><ScalarVariable name="profile[36].w_y_min" valueReference="915" description="Profile station 36: running minimum of sway since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 917 --><ScalarVariable name="profile[36].w_y_max" valueReference="916" description="Profile station 36: running maximum of sway since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 918 --><ScalarVariable name="profile[36].w_z" valueReference="917" description="Profile station 36: heave (total)" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 919 --><ScalarVariable name="profile[36].w_z_min" valueReference="918" description="Profile station 36: running minimum of heave (total) since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 920 --><ScalarVariable name="profile[36].w_z_max" valueReference="919" description="Profile station 36: running maximum of heave (total) since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 921 --><ScalarVariable name="profile[36].phi" valueReference="920" description="Profile station 36: torsion" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 922 --><ScalarVariable name="profile[36].phi_min" valueReference="921" description="Profile station 36: running minimum of torsion since initialization" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 923 --><ScalarVariable name="profile[36].phi_max" valueReference="922" description="Profile station 36: running maximum of torsion since initialization" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 924 --><ScalarVariable name="profile[36].M_y" valueReference="923" description="Profile station 36: bending moment of the sway deflection" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 925 --><ScalarVariable name="profile[36].M_y_min" valueReference="924" description="Profile station 36: running minimum of bending moment of the sway deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 926 --><ScalarVariable name="profile[36].M_y_max" valueReference="925" description="Profile station 36: running maximum of bending moment of the sway deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 927 --><ScalarVariable name="profile[36].M_z" valueReference="926" description="Profile station 36: bending moment of the heave deflection" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 928 --><ScalarVariable name="profile[36].M_z_min" valueReference="927" description="Profile station 36: running minimum of bending moment of the heave deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 929 --><ScalarVariable name="profile[36].M_z_max" valueReference="928" description="Profile station 36: running maximum of bending moment of the heave deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 930 --><ScalarVariable name="profile[37].w_y" valueReference="929" description="Profile station 37: sway" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 931 --><ScalarVariable name="profile[37].w_y_min" valueReference="930" description="Profile station 37: running minimum of sway since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 932 --><ScalarVariable name="profile[37].w_y_max" valueReference="931" description="Profile station 37: running maximum of sway since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 933 --><ScalarVariable name="profile[37].w_z" valueReference="932" description="Profile station 37: heave (total)" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 934 --><ScalarVariable name="profile[37].w_z_min" valueReference="933" description="Profile station 37: running minimum of heave (total) since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 935 --><ScalarVariable name="profile[37].w_z_max" valueReference="934" description="Profile station 37: running maximum of heave (total) since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 936 --><ScalarVariable name="profile[37].phi" valueReference="935" description="Profile station 37: torsion" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 937 --><ScalarVariable name="profile[37].phi_min" valueReference="936" description="Profile station 37: running minimum of torsion since initialization" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 938 --><ScalarVariable name="profile[37].phi_max" valueReference="937" description="Profile station 37: running maximum of torsion since initialization" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 939 --><ScalarVariable name="profile[37].M_y" valueReference="938" description="Profile station 37: bending moment of the sway deflection" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 940 --><ScalarVariable name="profile[37].M_y_min" valueReference="939" description="Profile station 37: running minimum of bending moment of the sway deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 941 --><ScalarVariable name="profile[37].M_y_max" valueReference="940" description="Profile station 37: running maximum of bending moment of the sway deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 942 --><ScalarVariable name="profile[37].M_z" valueReference="941" description="Profile station 37: bending moment of the heave deflection" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 943 --><ScalarVariable name="profile[37].M_z_min" valueReference="942" description="Profile station 37: running minimum of bending moment of the heave deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 944 --><ScalarVariable name="profile[37].M_z_max" valueReference="943" description="Profile station 37: running maximum of bending moment of the heave deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 945 --><ScalarVariable name="profile[38].w_y" valueReference="944" description="Profile station 38: sway" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 946 --><ScalarVariable name="profile[38].w_y_min" valueReference="945" description="Profile station 38: running minimum of sway since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 947 --><ScalarVariable name="profile[38].w_y_max" valueReference="946" description="Profile station 38: running maximum of sway since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 948 --><ScalarVariable name="profile[38].w_z" valueReference="947" description="Profile station 38: heave (total)" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 949 --><ScalarVariable name="profile[38].w_z_min" valueReference="948" description="Profile station 38: running minimum of heave (total) since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 950 --><ScalarVariable name="profile[38].w_z_max" valueReference="949" description="Profile station 38: running maximum of heave (total) since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 951 --><ScalarVariable name="profile[38].phi" valueReference="950" description="Profile station 38: torsion" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 952 --><ScalarVariable name="profile[38].phi_min" valueReference="951" description="Profile station 38: running minimum of torsion since initialization" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 953 --><ScalarVariable name="profile[38].phi_max" valueReference="952" description="Profile station 38: running maximum of torsion since initialization" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 954 --><ScalarVariable name="profile[38].M_y" valueReference="953" description="Profile station 38: bending moment of the sway deflection" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 955 --><ScalarVariable name="profile[38].M_y_min" valueReference="954" description="Profile station 38: running minimum of bending moment of the sway deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 956 --><ScalarVariable name="profile[38].M_y_max" valueReference="955" description="Profile station 38: running maximum of bending moment of the sway deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 957 --><ScalarVariable name="profile[38].M_z" valueReference="956" description="Profile station 38: bending moment of the heave deflection" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 958 --><ScalarVariable name="profile[38].M_z_min" valueReference="957" description="Profile station 38: running minimum of bending moment of the heave deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 959 --><ScalarVariable name="profile[38].M_z_max" valueReference="958" description="Profile station 38: running maximum of bending moment of the heave deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 960 --><ScalarVariable name="profile[39].w_y" valueReference="959" description="Profile station 39: sway" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 961 --><ScalarVariable name="profile[39].w_y_min" valueReference="960" description="Profile station 39: running minimum of sway since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 962 --><ScalarVariable name="profile[39].w_y_max" valueReference="961" description="Profile station 39: running maximum of sway since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 963 --><ScalarVariable name="profile[39].w_z" valueReference="962" description="Profile station 39: heave (total)" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 964 --><ScalarVariable name="profile[39].w_z_min" valueReference="963" description="Profile station 39: running minimum of heave (total) since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 965 --><ScalarVariable name="profile[39].w_z_max" valueReference="964" description="Profile station 39: running maximum of heave (total) since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 966 --><ScalarVariable name="profile[39].phi" valueReference="965" description="Profile station 39: torsion" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 967 --><ScalarVariable name="profile[39].phi_min" valueReference="966" description="Profile station 39: running minimum of torsion since initialization" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 968 --><ScalarVariable name="profile[39].phi_max" valueReference="967" description="Profile station 39: running maximum of torsion since initialization" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 969 --><ScalarVariable name="profile[39].M_y" valueReference="968" description="Profile station 39: bending moment of the sway deflection" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 970 --><ScalarVariable name="profile[39].M_y_min" valueReference="969" description="Profile station 39: running minimum of bending moment of the sway deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 971 --><ScalarVariable name="profile[39].M_y_max" valueReference="970" description="Profile station 39: running maximum of bending moment of the sway deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 972 --><ScalarVariable name="profile[39].M_z" valueReference="971" description="Profile station 39: bending moment of the heave deflection" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 973 --><ScalarVariable name="profile[39].M_z_min" valueReference="972" description="Profile station 39: running minimum of bending moment of the heave deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 974 --><ScalarVariable name="profile[39].M_z_max" valueReference="973" description="Profile station 39: running maximum of bending moment of the heave deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 975 --><ScalarVariable name="profile[40].w_y" valueReference="974" description="Profile station 40: sway" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 976 --><ScalarVariable name="profile[40].w_y_min" valueReference="975" description="Profile station 40: running minimum of sway since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 977 --><ScalarVariable name="profile[40].w_y_max" valueReference="976" description="Profile station 40: running maximum of sway since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 978 --><ScalarVariable name="profile[40].w_z" valueReference="977" description="Profile station 40: heave (total)" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 979 --><ScalarVariable name="profile[40].w_z_min" valueReference="978" description="Profile station 40: running minimum of heave (total) since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 980 --><ScalarVariable name="profile[40].w_z_max" valueReference="979" description="Profile station 40: running maximum of heave (total) since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 981 --><ScalarVariable name="profile[40].phi" valueReference="980" description="Profile station 40: torsion" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 982 --><ScalarVariable name="profile[40].phi_min" valueReference="981" description="Profile station 40: running minimum of torsion since initialization" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 983 --><ScalarVariable name="profile[40].phi_max" valueReference="982" description="Profile station 40: running maximum of torsion since initialization" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 984 --><ScalarVariable name="profile[40].M_y" valueReference="983" description="Profile station 40: bending moment of the sway deflection" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 985 --><ScalarVariable name="profile[40].M_y_min" valueReference="984" description="Profile station 40: running minimum of bending moment of the sway deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 986 --><ScalarVariable name="profile[40].M_y_max" valueReference="985" description="Profile station 40: running maximum of bending moment of the sway deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 987 --><ScalarVariable name="profile[40].M_z" valueReference="986" description="Profile station 40: bending moment of the heave deflection" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 988 --><ScalarVariable name="profile[40].M_z_min" valueReference="987" description="Profile station 40: running minimum of bending moment of the heave deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 989 --><ScalarVariable name="profile[40].M_z_max" valueReference="988" description="Profile station 40: running maximum of bending moment of the heave deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 990 --><ScalarVariable name="profile[41].w_y" valueReference="989" description="Profile station 41: sway" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 991 --><ScalarVariable name="profile[41].w_y_min" valueReference="990" description="Profile station 41: running minimum of sway since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 992 --><ScalarVariable name="profile[41].w_y_max" valueReference="991" description="Profile station 41: running maximum of sway since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 993 --><ScalarVariable name="profile[41].w_z" valueReference="992" description="Profile station 41: heave (total)" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 994 --><ScalarVariable name="profile[41].w_z_min" valueReference="993" description="Profile station 41: running minimum of heave (total) since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 995 --><ScalarVariable name="profile[41].w_z_max" valueReference="994" description="Profile station 41: running maximum of heave (total) since initialization" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 996 --><ScalarVariable name="profile[41].phi" valueReference="995" description="Profile station 41: torsion" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 997 --><ScalarVariable name="profile[41].phi_min" valueReference="996" description="Profile station 41: running minimum of torsion since initialization" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 998 --><ScalarVariable name="profile[41].phi_max" valueReference="997" description="Profile station 41: running maximum of torsion since initialization" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 999 --><ScalarVariable name="profile[41].M_y" valueReference="998" description="Profile station 41: bending moment of the sway deflection" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 1000 --><ScalarVariable name="profile[41].M_y_min" valueReference="999" description="Profile station 41: running minimum of bending moment of the sway deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 1001 --><ScalarVariable name="profile[41].M_y_max" valueReference="1000" description="Profile station 41: running maximum of bending moment of the sway deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 1002 --><ScalarVariable name="profile[41].M_z" valueReference="1001" description="Profile station 41: bending moment of the heave deflection" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 1003 --><ScalarVariable name="profile[41].M_z_min" valueReference="1002" description="Profile station 41: running minimum of bending moment of the heave deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 1004 --><ScalarVariable name="profile[41].M_z_max" valueReference="1003" description="Profile station 41: running maximum of bending moment of the heave deflection since initialization" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 1005 --><ScalarVariable name="cables.min_tension" valueReference="1004" description="Smallest cable tension now (+inf would mean no cables: reported as 0 then)" causality="output" variability="continuous"><Real unit="N"/></ScalarVariable>
    <!-- 1006 --><ScalarVariable name="cables.slack" valueReference="1005" description="Some cable is slack now (tension &lt;= 0; the linear model keeps its stiffness)" causality="output" variability="discrete"><Boolean/></ScalarVariable>
    <!-- 1007 --><ScalarVariable name="cables.min_tension_ever" valueReference="1006" description="Smallest cable tension since initialization" causality="output" variability="continuous"><Real unit="N"/></ScalarVariable>
    <!-- 1008 --><ScalarVariable name="cables.slack_ever" valueReference="1007" description="Some cable was slack since initialization" causality="output" variability="discrete"><Boolean/></ScalarVariable>
    <!-- 1009 --><ScalarVariable name="monitor[1].x" valueReference="1008" description="Position of monitor station 1" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 1010 --><ScalarVariable name="monitor[2].x" valueReference="1009" description="Position of monitor station 2" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 1011 --><ScalarVariable name="monitor[3].x" valueReference="1010" description="Position of monitor station 3" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 1012 --><ScalarVariable name="profile[1].x" valueReference="1011" description="Position of profile station 1 (evenly spaced, both ends included)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 1013 --><ScalarVariable name="profile[2].x" valueReference="1012" description="Position of profile station 2 (evenly spaced, both ends included)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 1014 --><ScalarVariable name="profile[3].x" valueReference="1013" description="Position of profile station 3 (evenly spaced, both ends included)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 1015 --><ScalarVariable name="profile[4].x" valueReference="1014" description="Position of profile station 4 (evenly spaced, both ends included)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 1016 --><ScalarVariable name="profile[5].x" valueReference="1015" description="Position of profile station 5 (evenly spaced, both ends included)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 1017 --><ScalarVariable name="profile[6].x" valueReference="1016" description="Position of profile station 6 (evenly spaced, both ends included)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 1018 --><ScalarVariable name="profile[7].x" valueReference="1017" description="Position of profile station 7 (evenly spaced, both ends included)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 1019 --><ScalarVariable name="profile[8].x" valueReference="1018" description="Position of profile station 8 (evenly spaced, both ends included)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 1020 --><ScalarVariable name="profile[9].x" valueReference="1019" description="Position of profile station 9 (evenly spaced, both ends included)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 1021 --><ScalarVariable name="profile[10].x" valueReference="1020" description="Position of profile station 10 (evenly spaced, both ends included)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 1022 --><ScalarVariable name="profile[11].x" valueReference="1021" description="Position of profile station 11 (evenly spaced, both ends included)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 1023 --><ScalarVariable name="profile[12].x" valueReference="1022" description="Position of profile station 12 (evenly spaced, both ends included)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 1024 --><ScalarVariable name="profile[13].x" valueReference="1023" description="Position of profile station 13 (evenly spaced, both ends included)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 1025 --><ScalarVariable name="profile[14].x" valueReference="1024" description="Position of profile station 14 (evenly spaced, both ends included)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 1026 --><ScalarVariable name="profile[15].x" valueReference="1025" description="Position of profile station 15 (evenly spaced, both ends included)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 1027 --><ScalarVariable name="profile[16].x" valueReference="1026" description="Position of profile station 16 (evenly spaced, both ends included)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 1028 --><ScalarVariable name="profile[17].x" valueReference="1027" description="Position of profile station 17 (evenly spaced, both ends included)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 1029 --><ScalarVariable name="profile[18].x" valueReference="1028" description="Position of profile station 18 (evenly spaced, both ends included)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 1030 --><ScalarVariable name="profile[19].x" valueReference="1029" description="Position of profile station 19 (evenly spaced, both ends included)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 1031 --><ScalarVariable name="profile[20].x" valueReference="1030" description="Position of profile station 20 (evenly spaced, both ends included)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 1032 --><ScalarVariable name="profile[21].x" valueReference="1031" description="Position of profile station 21 (evenly spaced, both ends included)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 1033 --><ScalarVariable name="profile[22].x" valueReference="1032" description="Position of profile station 22 (evenly spaced, both ends included)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 1034 --><ScalarVariable name="profile[23].x" valueReference="1033" description="Position of profile station 23 (evenly spaced, both ends included)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 1035 --><ScalarVariable name="profile[24].x" valueReference="1034" description="Position of profile station 24 (evenly spaced, both ends included)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 1036 --><ScalarVariable name="profile[25].x" valueReference="1035" description="Position of profile station 25 (evenly spaced, both ends included)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 1037 --><ScalarVariable name="profile[26].x" valueReference="1036" description="Position of profile station 26 (evenly spaced, both ends included)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 1038 --><ScalarVariable name="profile[27].x" valueReference="1037" description="Position of profile station 27 (evenly spaced, both ends included)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 1039 --><ScalarVariable name="profile[28].x" valueReference="1038" description="Position of profile station 28 (evenly spaced, both ends included)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 1040 --><ScalarVariable name="profile[29].x" valueReference="1039" description="Position of profile station 29 (evenly spaced, both ends included)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 1041 --><ScalarVariable name="profile[30].x" valueReference="1040" description="Position of profile station 30 (evenly spaced, both ends included)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 1042 --><ScalarVariable name="profile[31].x" valueReference="1041" description="Position of profile station 31 (evenly spaced, both ends included)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 1043 --><ScalarVariable name="profile[32].x" valueReference="1042" description="Position of profile station 32 (evenly spaced, both ends included)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 1044 --><ScalarVariable name="profile[33].x" valueReference="1043" description="Position of profile station 33 (evenly spaced, both ends included)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 1045 --><ScalarVariable name="profile[34].x" valueReference="1044" description="Position of profile station 34 (evenly spaced, both ends included)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 1046 --><ScalarVariable name="profile[35].x" valueReference="1045" description="Position of profile station 35 (evenly spaced, both ends included)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 1047 --><ScalarVariable name="profile[36].x" valueReference="1046" description="Position of profile station 36 (evenly spaced, both ends included)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 1048 --><ScalarVariable name="profile[37].x" valueReference="1047" description="Position of profile station 37 (evenly spaced, both ends included)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 1049 --><ScalarVariable name="profile[38].x" valueReference="1048" description="Position of profile station 38 (evenly spaced, both ends included)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 1050 --><ScalarVariable name="profile[39].x" valueReference="1049" description="Position of profile station 39 (evenly spaced, both ends included)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 1051 --><ScalarVariable name="profile[40].x" valueReference="1050" description="Position of profile station 40 (evenly spaced, both ends included)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 1052 --><ScalarVariable name="profile[41].x" valueReference="1051" description="Position of profile station 41 (evenly spaced, both ends included)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 1053 --><ScalarVariable name="sway.frequency_wet[1]" valueReference="1052" description="1. sway-dominated natural frequency, with added mass (0 when fewer are computed)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="Hz"/></ScalarVariable>
    <!-- 1054 --><ScalarVariable name="sway.frequency_wet[2]" valueReference="1053" description="2. sway-dominated natural frequency, with added mass (0 when fewer are computed)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="Hz"/></ScalarVariable>
    <!-- 1055 --><ScalarVariable name="sway.frequency_wet[3]" valueReference="1054" description="3. sway-dominated natural frequency, with added mass (0 when fewer are computed)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="Hz"/></ScalarVariable>
    <!-- 1056 --><ScalarVariable name="sway.frequency_wet[4]" valueReference="1055" description="4. sway-dominated natural frequency, with added mass (0 when fewer are computed)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="Hz"/></ScalarVariable>
    <!-- 1057 --><ScalarVariable name="sway.frequency_wet[5]" valueReference="1056" description="5. sway-dominated natural frequency, with added mass (0 when fewer are computed)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="Hz"/></ScalarVariable>
    <!-- 1058 --><ScalarVariable name="sway.frequency_wet[6]" valueReference="1057" description="6. sway-dominated natural frequency, with added mass (0 when fewer are computed)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="Hz"/></ScalarVariable>
    <!-- 1059 --><ScalarVariable name="sway.frequency_wet[7]" valueReference="1058" description="7. sway-dominated natural frequency, with added mass (0 when fewer are computed)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="Hz"/></ScalarVariable>
    <!-- 1060 --><ScalarVariable name="sway.frequency_wet[8]" valueReference="1059" description="8. sway-dominated natural frequency, with added mass (0 when fewer are computed)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="Hz"/></ScalarVariable>
    <!-- 1061 --><ScalarVariable name="sway.frequency_wet[9]" valueReference="1060" description="9. sway-dominated natural frequency, with added mass (0 when fewer are computed)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="Hz"/></ScalarVariable>
    <!-- 1062 --><ScalarVariable name="sway.frequency_wet[10]" valueReference="1061" description="10. sway-dominated natural frequency, with added mass (0 when fewer are computed)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="Hz"/></ScalarVariable>
    <!-- 1063 --><ScalarVariable name="heave.frequency_wet[1]" valueReference="1062" description="1. heave-dominated natural frequency, with added mass (0 when fewer are computed)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="Hz"/></ScalarVariable>
    <!-- 1064 --><ScalarVariable name="heave.frequency_wet[2]" valueReference="1063" description="2. heave-dominated natural frequency, with added mass (0 when fewer are computed)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="Hz"/></ScalarVariable>
    <!-- 1065 --><ScalarVariable name="heave.frequency_wet[3]" valueReference="1064" description="3. heave-dominated natural frequency, with added mass (0 when fewer are computed)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="Hz"/></ScalarVariable>
    <!-- 1066 --><ScalarVariable name="heave.frequency_wet[4]" valueReference="1065" description="4. heave-dominated natural frequency, with added mass (0 when fewer are computed)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="Hz"/></ScalarVariable>
    <!-- 1067 --><ScalarVariable name="heave.frequency_wet[5]" valueReference="1066" description="5. heave-dominated natural frequency, with added mass (0 when fewer are computed)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="Hz"/></ScalarVariable>
    <!-- 1068 --><ScalarVariable name="heave.frequency_wet[6]" valueReference="1067" description="6. heave-dominated natural frequency, with added mass (0 when fewer are computed)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="Hz"/></ScalarVariable>
    <!-- 1069 --><ScalarVariable name="heave.frequency_wet[7]" valueReference="1068" description="7. heave-dominated natural frequency, with added mass (0 when fewer are computed)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="Hz"/></ScalarVariable>
    <!-- 1070 --><ScalarVariable name="heave.frequency_wet[8]" valueReference="1069" description="8. heave-dominated natural frequency, with added mass (0 when fewer are computed)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="Hz"/></ScalarVariable>
    <!-- 1071 --><ScalarVariable name="heave.frequency_wet[9]" valueReference="1070" description="9. heave-dominated natural frequency, with added mass (0 when fewer are computed)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="Hz"/></ScalarVariable>
    <!-- 1072 --><ScalarVariable name="heave.frequency_wet[10]" valueReference="1071" description="10. heave-dominated natural frequency, with added mass (0 when fewer are computed)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="Hz"/></ScalarVariable>
    <!-- 1073 --><ScalarVariable name="sway.frequency_dry[1]" valueReference="1072" description="1. sway-dominated natural frequency, without added mass (0 when fewer are computed)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="Hz"/></ScalarVariable>
    <!-- 1074 --><ScalarVariable name="sway.frequency_dry[2]" valueReference="1073" description="2. sway-dominated natural frequency, without added mass (0 when fewer are computed)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="Hz"/></ScalarVariable>
    <!-- 1075 --><ScalarVariable name="sway.frequency_dry[3]" valueReference="1074" description="3. sway-dominated natural frequency, without added mass (0 when fewer are computed)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="Hz"/></ScalarVariable>
    <!-- 1076 --><ScalarVariable name="sway.frequency_dry[4]" valueReference="1075" description="4. sway-dominated natural frequency, without added mass (0 when fewer are computed)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="Hz"/></ScalarVariable>
    <!-- 1077 --><ScalarVariable name="sway.frequency_dry[5]" valueReference="1076" description="5. sway-dominated natural frequency, without added mass (0 when fewer are computed)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="Hz"/></ScalarVariable>
    <!-- 1078 --><ScalarVariable name="sway.frequency_dry[6]" valueReference="1077" description="6. sway-dominated natural frequency, without added mass (0 when fewer are computed)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="Hz"/></ScalarVariable>
    <!-- 1079 --><ScalarVariable name="sway.frequency_dry[7]" valueReference="1078" description="7. sway-dominated natural frequency, without added mass (0 when fewer are computed)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="Hz"/></ScalarVariable>
    <!-- 1080 --><ScalarVariable name="sway.frequency_dry[8]" valueReference="1079" description="8. sway-dominated natural frequency, without added mass (0 when fewer are computed)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="Hz"/></ScalarVariable>
    <!-- 1081 --><ScalarVariable name="sway.frequency_dry[9]" valueReference="1080" description="9. sway-dominated natural frequency, without added mass (0 when fewer are computed)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="Hz"/></ScalarVariable>
    <!-- 1082 --><ScalarVariable name="sway.frequency_dry[10]" valueReference="1081" description="10. sway-dominated natural frequency, without added mass (0 when fewer are computed)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="Hz"/></ScalarVariable>
    <!-- 1083 --><ScalarVariable name="heave.frequency_dry[1]" valueReference="1082" description="1. heave-dominated natural frequency, without added mass (0 when fewer are computed)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="Hz"/></ScalarVariable>
    <!-- 1084 --><ScalarVariable name="heave.frequency_dry[2]" valueReference="1083" description="2. heave-dominated natural frequency, without added mass (0 when fewer are computed)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="Hz"/></ScalarVariable>
    <!-- 1085 --><ScalarVariable name="heave.frequency_dry[3]" valueReference="1084" description="3. heave-dominated natural frequency, without added mass (0 when fewer are computed)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="Hz"/></ScalarVariable>
    <!-- 1086 --><ScalarVariable name="heave.frequency_dry[4]" valueReference="1085" description="4. heave-dominated natural frequency, without added mass (0 when fewer are computed)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="Hz"/></ScalarVariable>
    <!-- 1087 --><ScalarVariable name="heave.frequency_dry[5]" valueReference="1086" description="5. heave-dominated natural frequency, without added mass (0 when fewer are computed)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="Hz"/></ScalarVariable>
    <!-- 1088 --><ScalarVariable name="heave.frequency_dry[6]" valueReference="1087" description="6. heave-dominated natural frequency, without added mass (0 when fewer are computed)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="Hz"/></ScalarVariable>
    <!-- 1089 --><ScalarVariable name="heave.frequency_dry[7]" valueReference="1088" description="7. heave-dominated natural frequency, without added mass (0 when fewer are computed)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="Hz"/></ScalarVariable>
    <!-- 1090 --><ScalarVariable name="heave.frequency_dry[8]" valueReference="1089" description="8. heave-dominated natural frequency, without added mass (0 when fewer are computed)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="Hz"/></ScalarVariable>
    <!-- 1091 --><ScalarVariable name="heave.frequency_dry[9]" valueReference="1090" description="9. heave-dominated natural frequency, without added mass (0 when fewer are computed)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="Hz"/></ScalarVariable>
    <!-- 1092 --><ScalarVariable name="heave.frequency_dry[10]" valueReference="1091" description="10. heave-dominated natural frequency, without added mass (0 when fewer are computed)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="Hz"/></ScalarVariable>
    <!-- 1093 --><ScalarVariable name="torsion.frequency[1]" valueReference="1092" description="1. torsion-dominated natural frequency (0 when fewer are computed)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="Hz"/></ScalarVariable>
    <!-- 1094 --><ScalarVariable name="torsion.frequency[2]" valueReference="1093" description="2. torsion-dominated natural frequency (0 when fewer are computed)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="Hz"/></ScalarVariable>
    <!-- 1095 --><ScalarVariable name="torsion.frequency[3]" valueReference="1094" description="3. torsion-dominated natural frequency (0 when fewer are computed)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="Hz"/></ScalarVariable>
    <!-- 1096 --><ScalarVariable name="torsion.frequency[4]" valueReference="1095" description="4. torsion-dominated natural frequency (0 when fewer are computed)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="Hz"/></ScalarVariable>
    <!-- 1097 --><ScalarVariable name="torsion.frequency[5]" valueReference="1096" description="5. torsion-dominated natural frequency (0 when fewer are computed)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="Hz"/></ScalarVariable>
    <!-- 1098 --><ScalarVariable name="torsion.frequency[6]" valueReference="1097" description="6. torsion-dominated natural frequency (0 when fewer are computed)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="Hz"/></ScalarVariable>
    <!-- 1099 --><ScalarVariable name="torsion.frequency[7]" valueReference="1098" description="7. torsion-dominated natural frequency (0 when fewer are computed)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="Hz"/></ScalarVariable>
    <!-- 1100 --><ScalarVariable name="torsion.frequency[8]" valueReference="1099" description="8. torsion-dominated natural frequency (0 when fewer are computed)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="Hz"/></ScalarVariable>
    <!-- 1101 --><ScalarVariable name="torsion.frequency[9]" valueReference="1100" description="9. torsion-dominated natural frequency (0 when fewer are computed)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="Hz"/></ScalarVariable>
    <!-- 1102 --><ScalarVariable name="torsion.frequency[10]" valueReference="1101" description="10. torsion-dominated natural frequency (0 when fewer are computed)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="Hz"/></ScalarVariable>
    <!-- 1103 --><ScalarVariable name="section.EI" valueReference="1102" description="Bending stiffness EI" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="N.m2"/></ScalarVariable>
    <!-- 1104 --><ScalarVariable name="section.GJ" valueReference="1103" description="Torsional stiffness GJ" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="N.m2"/></ScalarVariable>
    <!-- 1105 --><ScalarVariable name="section.mass_per_length" valueReference="1104" description="Structural mass per length" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="kg/m"/></ScalarVariable>
    <!-- 1106 --><ScalarVariable name="section.added_mass" valueReference="1105" description="Added mass per length Ca rho pi D^2/4" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="kg/m"/></ScalarVariable>
    <!-- 1107 --><ScalarVariable name="section.torsional_mass_moment" valueReference="1106" description="Torsional mass moment per length" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="kg.m2/m"/></ScalarVariable>
    <!-- 1108 --><ScalarVariable name="section.weight" valueReference="1107" description="Weight per length" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="N/m"/></ScalarVariable>
    <!-- 1109 --><ScalarVariable name="section.buoyancy" valueReference="1108" description="Buoyancy per length" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="N/m"/></ScalarVariable>
    <!-- 1110 --><ScalarVariable name="section.residual_buoyancy" valueReference="1109" description="Residual buoyancy (buoyancy - weight) per length" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="N/m"/></ScalarVariable>
    <!-- 1111 --><ScalarVariable name="section.BWR" valueReference="1110" description="Buoyancy-weight ratio" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="1"/></ScalarVariable>
    <!-- 1112 --><ScalarVariable name="section.outer_diameter" valueReference="1111" description="Outer diameter" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 1113 --><ScalarVariable name="static.heave_midspan" valueReference="1112" description="Heave at midspan in the static equilibrium under the permanent loads" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 1114 --><ScalarVariable name="static.heave_max" valueReference="1113" description="Largest static heave along the tunnel" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 1115 --><ScalarVariable name="static.sway_midspan" valueReference="1114" description="Sway at midspan in the static equilibrium with the mean current" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 1116 --><ScalarVariable name="cables.n_stations_calc" valueReference="1115" description="Number of cable stations" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="1"/></ScalarVariable>
    <!-- 1117 --><ScalarVariable name="cables.n_cables" valueReference="1116" description="Number of cables" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="1"/></ScalarVariable>
    <!-- 1118 --><ScalarVariable name="cables.station_spacing" valueReference="1117" description="Mean distance between neighbouring stations" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 1119 --><ScalarVariable name="cables.static_tension_min" valueReference="1118" description="Smallest cable tension in the static equilibrium" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- 1120 --><ScalarVariable name="cables.static_tension_max" valueReference="1119" description="Largest cable tension in the static equilibrium" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- 1121 --><ScalarVariable name="foundation.kf_y" valueReference="1120" description="Smeared support stiffness in sway" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="N/m2"/></ScalarVariable>
    <!-- 1122 --><ScalarVariable name="foundation.kf_z" valueReference="1121" description="Smeared support stiffness in heave" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="N/m2"/></ScalarVariable>
    <!-- 1123 --><ScalarVariable name="foundation.kf_phi" valueReference="1122" description="Smeared support stiffness in torsion (N m/m)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- 1124 --><ScalarVariable name="foundation.sato_Kv_y" valueReference="1123" description="Sato relative stiffness K_v (eq. 4.7), sway" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="1"/></ScalarVariable>
    <!-- 1125 --><ScalarVariable name="foundation.sato_Kv_z" valueReference="1124" description="Sato relative stiffness K_v (eq. 4.7), heave" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="1"/></ScalarVariable>
    <!-- 1126 --><ScalarVariable name="morison.wavelength" valueReference="1125" description="Wavelength of the regular wave or at the spectral peak" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 1127 --><ScalarVariable name="morison.D_over_lambda" valueReference="1126" description="D / lambda (Table 5.9)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="1"/></ScalarVariable>
    <!-- 1128 --><ScalarVariable name="morison.KC" valueReference="1127" description="Keulegan-Carpenter number at the axis depth" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="1"/></ScalarVariable>
    <!-- 1129 --><ScalarVariable name="current.at_axis" valueReference="1128" description="Current velocity at the axis depth" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- 1130 --><ScalarVariable name="hydro.quadrature_points_per_wavelength" valueReference="1129" description="Quadrature points per wavelength of the highest sway or heave mode" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="1"/></ScalarVariable>
    <!-- 1131 --><ScalarVariable name="morison.valid" valueReference="1130" description="Morison's formula applies (D / lambda &lt;= 0.2, Table 5.9)" causality="calculatedParameter" variability="fixed" initial="calculated"><Boolean/></ScalarVariable>
    <!-- 1132 --><ScalarVariable name="morison.note" valueReference="1131" description="The Morison regime, in words" causality="calculatedParameter" variability="fixed" initial="calculated"><String/></ScalarVariable>
    <!-- 1133 --><ScalarVariable name="hydro.quadrature" valueReference="1132" description="The quadrature along x of the hydrodynamic loads" causality="calculatedParameter" variability="fixed" initial="calculated"><String/></ScalarVariable>
    <!-- 1134 --><ScalarVariable name="solver.linear_algebra_used" valueReference="1133" description="Linear algebra in use" causality="calculatedParameter" variability="fixed" initial="calculated"><String/></ScalarVariable>
    <!-- 1135 --><ScalarVariable name="waves.spreading" valueReference="1134" description="Spreading, enum: spreading none (long-crested, default), spreading cos 2s, spreading wrapped normal; about waves.direction_deg, irregular seas only" causality="parameter" variability="fixed" initial="exact"><Enumeration declaredType="WaveSpreading" start="0"/></ScalarVariable>
    <!-- 1136 --><ScalarVariable name="waves.spreading_s" valueReference="1135" description="Spreading s, -: exponent s of the cos-2s spreading D ~ cos^2s((theta - theta0)/2) (10)" causality="parameter" variability="fixed" initial="exact"><Real unit="1" start="10.0" min="5e-324" max="1e6"/></ScalarVariable>
    <!-- 1137 --><ScalarVariable name="waves.spreading_sigma_deg" valueReference="1136" description="Spreading sigma deg, deg: standard deviation of the wrapped normal spreading (15)" causality="parameter" variability="fixed" initial="exact"><Real unit="deg" start="15.0" min="5e-324" max="360"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="226" dependencies="98 99"/>
      <Unknown index="227" dependencies="98 99"/>
      <Unknown index="228" dependencies="98 99"/>
      <Unknown index="229" dependencies="98 99"/>
      <Unknown index="230" dependencies="102 103"/>
      <Unknown index="231" dependencies="102 103"/>
      <Unknown index="232" dependencies="102 103"/>
      <Unknown index="233" dependencies="102 103"/>
      <Unknown index="234" dependencies="106 107"/>
      <Unknown index="235" dependencies="106 107"/>
      <Unknown index="236" dependencies="106 107"/>
      <Unknown index="237" dependencies="106 107"/>
      <Unknown index="238" dependencies="110 111"/>
      <Unknown index="239" dependencies="110 111"/>
      <Unknown index="240" dependencies="110 111"/>
      <Unknown index="241" dependencies="110 111"/>
      <Unknown index="242" dependencies="114 115"/>
      <Unknown index="243" dependencies="114 115"/>
      <Unknown index="244" dependencies="114 115"/>
      <Unknown index="245" dependencies="114 115"/>
      <Unknown index="246" dependencies="118 119"/>
      <Unknown index="247" dependencies="118 119"/>
      <Unknown index="248" dependencies="118 119"/>
      <Unknown index="249" dependencies="118 119"/>
      <Unknown index="250" dependencies="122 123"/>
      <Unknown index="251" dependencies="122 123"/>
      <Unknown index="252" dependencies="122 123"/>
      <Unknown index="253" dependencies="122 123"/>
      <Unknown index="254" dependencies="126 127"/>
      <Unknown index="255" dependencies="126 127"/>
      <Unknown index="256" dependencies="126 127"/>
      <Unknown index="257" dependencies="126 127"/>
      <Unknown index="258" dependencies="130 131"/>
      <Unknown index="259" dependencies="130 131"/>
      <Unknown index="260" dependencies="130 131"/>
      <Unknown index="261" dependencies="130 131"/>
      <Unknown index="262" dependencies="134 135"/>
      <Unknown index="263" dependencies="134 135"/>
      <Unknown index="264" dependencies="134 135"/>
      <Unknown index="265" dependencies="134 135"/>
      <Unknown index="266" dependencies="138 139"/>
      <Unknown index="267" dependencies="138 139"/>
      <Unknown index="268" dependencies="138 139"/>
      <Unknown index="269" dependencies="138 139"/>
      <Unknown index="270" dependencies="142 143"/>
      <Unknown index="271" dependencies="142 143"/>
      <Unknown index="272" dependencies="142 143"/>
      <Unknown index="273" dependencies="142 143"/>
      <Unknown index="274" dependencies="146 147"/>
      <Unknown index="275" dependencies="146 147"/>
      <Unknown index="276" dependencies="146 147"/>
      <Unknown index="277" dependencies="146 147"/>
      <Unknown index="278" dependencies="150 151"/>
      <Unknown index="279" dependencies="150 151"/>
      <Unknown index="280" dependencies="150 151"/>
      <Unknown index="281" dependencies="150 151"/>
      <Unknown index="282" dependencies="154 155"/>
      <Unknown index="283" dependencies="154 155"/>
      <Unknown index="284" dependencies="154 155"/>
      <Unknown index="285" dependencies="154 155"/>
      <Unknown index="286" dependencies="158 159"/>
      <Unknown index="287" dependencies="158 159"/>
      <Unknown index="288" dependencies="158 159"/>
      <Unknown index="289" dependencies="158 159"/>
      <Unknown index="290" dependencies="162 163"/>
      <Unknown index="291" dependencies="162 163"/>
      <Unknown index="292" dependencies="162 163"/>
      <Unknown index="293" dependencies="162 163"/>
      <Unknown index="294" dependencies="166 167"/>
      <Unknown index="295" dependencies="166 167"/>
      <Unknown index="296" dependencies="166 167"/>
      <Unknown index="297" dependencies="166 167"/>
      <Unknown index="298" dependencies="170 171"/>
      <Unknown index="299" dependencies="170 171"/>
      <Unknown index="300" dependencies="170 171"/>
      <Unknown index="301" dependencies="170 171"/>
      <Unknown index="302" dependencies="174 175"/>
      <Unknown index="303" dependencies="174 175"/>
      <Unknown index="304" dependencies="174 175"/>
      <Unknown index="305" dependencies="174 175"/>
      <Unknown index="306" dependencies="178 179"/>
      <Unknown index="307" dependencies="178 179"/>
      <Unknown index="308" dependencies="178 179"/>
      <Unknown index="309" dependencies="178 179"/>
      <Unknown index="310" dependencies="182 183"/>
      <Unknown index="311" dependencies="182 183"/>
      <Unknown index="312" dependencies="182 183"/>
      <Unknown index="313" dependencies="182 183"/>
      <Unknown index="314" dependencies="186 187"/>
      <Unknown index="315" dependencies="186 187"/>
      <Unknown index="316" dependencies="186 187"/>
      <Unknown index="317" dependencies="186 187"/>
      <Unknown index="318" dependencies="190 191"/>
      <Unknown index="319" dependencies="190 191"/>
      <Unknown index="320" dependencies="190 191"/>
      <Unknown index="321" dependencies="190 191"/>
      <Unknown index="322" dependencies="194 195"/>
      <Unknown index="323" dependencies="194 195"/>
      <Unknown index="324" dependencies="194 195"/>
      <Unknown index="325" dependencies="194 195"/>
      <Unknown index="326" dependencies="198 199"/>
      <Unknown index="327" dependencies="198 199"/>
      <Unknown index="328" dependencies="198 199"/>
      <Unknown index="329" dependencies="198 199"/>
      <Unknown index="330" dependencies="202 203"/>
      <Unknown index="331" dependencies="202 203"/>
      <Unknown index="332" dependencies="202 203"/>
      <Unknown index="333" dependencies="202 203"/>
      <Unknown index="334" dependencies="206 207"/>
      <Unknown index="335" dependencies="206 207"/>
      <Unknown index="336" dependencies="206 207"/>
      <Unknown index="337" dependencies="206 207"/>
      <Unknown index="338" dependencies="210 211"/>
      <Unknown index="339" dependencies="210 211"/>
      <Unknown index="340" dependencies="210 211"/>
      <Unknown index="341" dependencies="210 211"/>
      <Unknown index="342" dependencies="214 215"/>
      <Unknown index="343" dependencies="214 215"/>
      <Unknown index="344" dependencies="214 215"/>
      <Unknown index="345" dependencies="214 215"/>
      <Unknown index="346" dependencies="218 219"/>
      <Unknown index="347" dependencies="218 219"/>
      <Unknown index="348" dependencies="218 219"/>
      <Unknown index="349" dependencies="218 219"/>
      <Unknown index="350" dependencies="222 223"/>
      <Unknown index="351" dependencies="222 223"/>
      <Unknown index="352" dependencies="222 223"/>
      <Unknown index="353" dependencies="222 223"/>
      <Unknown index="354" dependencies=""/>
      <Unknown index="355" dependencies=""/>
      <Unknown index="356" dependencies=""/>
      <Unknown index="357" dependencies=""/>
      <Unknown index="358" dependencies=""/>
      <Unknown index="359" dependencies=""/>
      <Unknown index="360" dependencies=""/>
      <Unknown index="361" dependencies=""/>
      <Unknown index="362" dependencies=""/>
      <Unknown index="363" dependencies=""/>
      <Unknown index="364" dependencies=""/>
      <Unknown index="365" dependencies=""/>
      <Unknown index="366" dependencies=""/>
      <Unknown index="367" dependencies=""/>
      <Unknown index="368" dependencies=""/>
      <Unknown index="369" dependencies=""/>
      <Unknown index="370" dependencies=""/>
      <Unknown index="371" dependencies=""/>
      <Unknown index="372" dependencies=""/>
      <Unknown index="373" dependencies=""/>
      <Unknown index="374" dependencies=""/>
      <Unknown index="375" dependencies=""/>
      <Unknown index="376" dependencies=""/>
      <Unknown index="377" dependencies=""/>
      <Unknown index="378" dependencies=""/>
      <Unknown index="379" dependencies=""/>
      <Unknown index="380" dependencies=""/>
      <Unknown index="381" dependencies=""/>
      <Unknown index="382" dependencies=""/>
      <Unknown index="383" dependencies=""/>
      <Unknown index="384" dependencies=""/>
      <Unknown index="385" dependencies=""/>
      <Unknown index="386" dependencies=""/>
      <Unknown index="387" dependencies=""/>
      <Unknown index="388" dependencies=""/>
      <Unknown index="389" dependencies=""/>
      <Unknown index="390" dependencies=""/>
      <Unknown index="391" dependencies=""/>
      <Unknown index="392" dependencies=""/>
      <Unknown index="393" dependencies=""/>
      <Unknown index="394" dependencies=""/>
      <Unknown index="395" dependencies=""/>
      <Unknown index="396" dependencies=""/>
      <Unknown index="397" dependencies=""/>
      <Unknown index="398" dependencies=""/>
      <Unknown index="399" dependencies=""/>
      <Unknown index="400" dependencies=""/>
      <Unknown index="401" dependencies=""/>
      <Unknown index="402" dependencies=""/>
      <Unknown index="403" dependencies=""/>
      <Unknown index="404" dependencies=""/>
      <Unknown index="405" dependencies=""/>
      <Unknown index="406" dependencies=""/>
      <Unknown index="407" dependencies=""/>
      <Unknown index="408" dependencies=""/>
      <Unknown index="409" dependencies=""/>
      <Unknown index="410" dependencies=""/>
      <Unknown index="411" dependencies=""/>
      <Unknown index="412" dependencies=""/>
      <Unknown index="413" dependencies=""/>
      <Unknown index="414" dependencies=""/>
      <Unknown index="415" dependencies=""/>
      <Unknown index="416" dependencies=""/>
      <Unknown index="417" dependencies=""/>
      <Unknown index="418" dependencies=""/>
      <Unknown index="419" dependencies=""/>
      <Unknown index="420" dependencies=""/>
      <Unknown index="421" dependencies=""/>
      <Unknown index="422" dependencies=""/>
      <Unknown index="423" dependencies=""/>
      <Unknown index="424" dependencies=""/>
      <Unknown index="425" dependencies=""/>
      <Unknown index="426" dependencies=""/>
      <Unknown index="427" dependencies=""/>
      <Unknown index="428" dependencies=""/>
      <Unknown index="429" dependencies=""/>
      <Unknown index="430" dependencies=""/>
      <Unknown index="431" dependencies=""/>
      <Unknown index="432" dependencies=""/>
      <Unknown index="433" dependencies=""/>
      <Unknown index="434" dependencies=""/>
      <Unknown index="435" dependencies=""/>
      <Unknown index="436" dependencies=""/>
      <Unknown index="437" dependencies=""/>
      <Unknown index="438" dependencies=""/>
      <Unknown index="439" dependencies=""/>
      <Unknown index="440" dependencies=""/>
      <Unknown index="441" dependencies=""/>
      <Unknown index="442" dependencies=""/>
      <Unknown index="443" dependencies=""/>
      <Unknown index="444" dependencies=""/>
      <Unknown index="445" dependencies=""/>
      <Unknown index="446" dependencies=""/>
      <Unknown index="447" dependencies=""/>
      <Unknown index="448" dependencies=""/>
      <Unknown index="449" dependencies=""/>
      <Unknown index="450" dependencies=""/>
      <Unknown index="451" dependencies=""/>
      <Unknown index="452" dependencies=""/>
      <Unknown index="453" dependencies=""/>
      <Unknown index="454" dependencies=""/>
      <Unknown index="455" dependencies=""/>
      <Unknown index="456" dependencies=""/>
      <Unknown index="457" dependencies=""/>
      <Unknown index="458" dependencies=""/>
      <Unknown index="459" dependencies=""/>
      <Unknown index="460" dependencies=""/>
      <Unknown index="461" dependencies=""/>
      <Unknown index="462" dependencies=""/>
      <Unknown index="463" dependencies=""/>
      <Unknown index="464" dependencies=""/>
      <Unknown index="465" dependencies=""/>
      <Unknown index="466" dependencies=""/>
      <Unknown index="467" dependencies=""/>
      <Unknown index="468" dependencies=""/>
      <Unknown index="469" dependencies=""/>
      <Unknown index="470" dependencies=""/>
      <Unknown index="471" dependencies=""/>
      <Unknown index="472" dependencies=""/>
      <Unknown index="473" dependencies=""/>
      <Unknown index="474" dependencies=""/>
      <Unknown index="475" dependencies=""/>
      <Unknown index="476" dependencies=""/>
      <Unknown index="477" dependencies=""/>
      <Unknown index="478" dependencies=""/>
      <Unknown index="479" dependencies=""/>
      <Unknown index="480" dependencies=""/>
      <Unknown index="481" dependencies=""/>
      <Unknown index="482" dependencies=""/>
      <Unknown index="483" dependencies=""/>
      <Unknown index="484" dependencies=""/>
      <Unknown index="485" dependencies=""/>
      <Unknown index="486" dependencies=""/>
      <Unknown index="487" dependencies=""/>
      <Unknown index="488" dependencies=""/>
      <Unknown index="489" dependencies=""/>
      <Unknown index="490" dependencies=""/>
      <Unknown index="491" dependencies=""/>
      <Unknown index="492" dependencies=""/>
      <Unknown index="493" dependencies=""/>
      <Unknown index="494" dependencies=""/>
      <Unknown index="495" dependencies=""/>
      <Unknown index="496" dependencies=""/>
      <Unknown index="497" dependencies=""/>
      <Unknown index="498" dependencies=""/>
      <Unknown index="499" dependencies=""/>
      <Unknown index="500" dependencies=""/>
      <Unknown index="501" dependencies=""/>
      <Unknown index="502" dependencies=""/>
      <Unknown index="503" dependencies=""/>
      <Unknown index="504" dependencies=""/>
      <Unknown index="505" dependencies=""/>
      <Unknown index="506" dependencies=""/>
      <Unknown index="507" dependencies=""/>
      <Unknown index="508" dependencies=""/>
      <Unknown index="509" dependencies=""/>
      <Unknown index="510" dependencies=""/>
      <Unknown index="511" dependencies=""/>
      <Unknown index="512" dependencies=""/>
      <Unknown index="513" dependencies=""/>
      <Unknown index="514" dependencies=""/>
      <Unknown index="515" dependencies=""/>
      <Unknown index="516" dependencies=""/>
      <Unknown index="517" dependencies=""/>
      <Unknown index="518" dependencies=""/>
      <Unknown index="519" dependencies=""/>
      <Unknown index="520" dependencies=""/>
      <Unknown index="521" dependencies=""/>
      <Unknown index="522" dependencies=""/>
      <Unknown index="523" dependencies=""/>
      <Unknown index="524" dependencies=""/>
      <Unknown index="525" dependencies=""/>
      <Unknown index="526" dependencies=""/>
      <Unknown index="527" dependencies=""/>
      <Unknown index="528" dependencies=""/>
      <Unknown index="529" dependencies=""/>
      <Unknown index="530" dependencies=""/>
      <Unknown index="531" dependencies=""/>
      <Unknown index="532" dependencies=""/>
      <Unknown index="533" dependencies=""/>
      <Unknown index="534" dependencies=""/>
      <Unknown index="535" dependencies=""/>
      <Unknown index="536" dependencies=""/>
      <Unknown index="537" dependencies=""/>
      <Unknown index="538" dependencies=""/>
      <Unknown index="539" dependencies=""/>
      <Unknown index="540" dependencies=""/>
      <Unknown index="541" dependencies=""/>
      <Unknown index="542" dependencies=""/>
      <Unknown index="543" dependencies=""/>
      <Unknown index="544" dependencies=""/>
      <Unknown index="545" dependencies=""/>
      <Unknown index="546" dependencies=""/>
      <Unknown index="547" dependencies=""/>
      <Unknown index="548" dependencies=""/>
      <Unknown index="549" dependencies=""/>
      <Unknown index="550" dependencies=""/>
      <Unknown index="551" dependencies=""/>
      <Unknown index="552" dependencies=""/>
      <Unknown index="553" dependencies=""/>
      <Unknown index="554" dependencies=""/>
      <Unknown index="555" dependencies=""/>
      <Unknown index="556" dependencies=""/>
      <Unknown index="557" dependencies=""/>
      <Unknown index="558" dependencies=""/>
      <Unknown index="559" dependencies=""/>
      <Unknown index="560" dependencies=""/>
      <Unknown index="561" dependencies=""/>
      <Unknown index="562" dependencies=""/>
      <Unknown index="563" dependencies=""/>
      <Unknown index="564" dependencies=""/>
      <Unknown index="565" dependencies=""/>
      <Unknown index="566" dependencies=""/>
      <Unknown index="567" dependencies=""/>
      <Unknown index="568" dependencies=""/>
      <Unknown index="569" dependencies=""/>
      <Unknown index="570" dependencies=""/>
      <Unknown index="571" dependencies=""/>
      <Unknown index="572" dependencies=""/>
      <Unknown index="573" dependencies=""/>
      <Unknown index="574" dependencies=""/>
      <Unknown index="575" dependencies=""/>
      <Unknown index="576" dependencies=""/>
      <Unknown index="577" dependencies=""/>
      <Unknown index="578" dependencies=""/>
      <Unknown index="579" dependencies=""/>
      <Unknown index="580" dependencies=""/>
      <Unknown index="581" dependencies=""/>
      <Unknown index="582" dependencies=""/>
      <Unknown index="583" dependencies=""/>
      <Unknown index="584" dependencies=""/>
      <Unknown index="585" dependencies=""/>
      <Unknown index="586" dependencies=""/>
      <Unknown index="587" dependencies=""/>
      <Unknown index="588" dependencies=""/>
      <Unknown index="589" dependencies=""/>
      <Unknown index="590" dependencies=""/>
      <Unknown index="591" dependencies=""/>
      <Unknown index="592" dependencies=""/>
      <Unknown index="593" dependencies=""/>
      <Unknown index="594" dependencies=""/>
      <Unknown index="595" dependencies=""/>
      <Unknown index="596" dependencies=""/>
      <Unknown index="597" dependencies=""/>
      <Unknown index="598" dependencies=""/>
      <Unknown index="599" dependencies=""/>
      <Unknown index="600" dependencies=""/>
      <Unknown index="601" dependencies=""/>
      <Unknown index="602" dependencies=""/>
      <Unknown index="603" dependencies=""/>
      <Unknown index="604" dependencies=""/>
      <Unknown index="605" dependencies=""/>
      <Unknown index="606" dependencies=""/>
      <Unknown index="607" dependencies=""/>
      <Unknown index="608" dependencies=""/>
      <Unknown index="609" dependencies=""/>
      <Unknown index="610" dependencies=""/>
      <Unknown index="611" dependencies=""/>
      <Unknown index="612" dependencies=""/>
      <Unknown index="613" dependencies=""/>
      <Unknown index="614" dependencies=""/>
      <Unknown index="615" dependencies=""/>
      <Unknown index="616" dependencies=""/>
      <Unknown index="617" dependencies=""/>
      <Unknown index="618" dependencies=""/>
      <Unknown index="619" dependencies=""/>
      <Unknown index="620" dependencies=""/>
      <Unknown index="621" dependencies=""/>
      <Unknown index="622" dependencies=""/>
      <Unknown index="623" dependencies=""/>
      <Unknown index="624" dependencies=""/>
      <Unknown index="625" dependencies=""/>
      <Unknown index="626" dependencies=""/>
      <Unknown index="627" dependencies=""/>
      <Unknown index="628" dependencies=""/>
      <Unknown index="629" dependencies=""/>
      <Unknown index="630" dependencies=""/>
      <Unknown index="631" dependencies=""/>
      <Unknown index="632" dependencies=""/>
      <Unknown index="633" dependencies=""/>
      <Unknown index="634" dependencies=""/>
      <Unknown index="635" dependencies=""/>
      <Unknown index="636" dependencies=""/>
      <Unknown index="637" dependencies=""/>
      <Unknown index="638" dependencies=""/>
      <Unknown index="639" dependencies=""/>
      <Unknown index="640" dependencies=""/>
      <Unknown index="641" dependencies=""/>
      <Unknown index="642" dependencies=""/>
      <Unknown index="643" dependencies=""/>
      <Unknown index="644" dependencies=""/>
      <Unknown index="645" dependencies=""/>
      <Unknown index="646" dependencies=""/>
      <Unknown index="647" dependencies=""/>
      <Unknown index="648" dependencies=""/>
      <Unknown index="649" dependencies=""/>
      <Unknown index="650" dependencies=""/>
      <Unknown index="651" dependencies=""/>
      <Unknown index="652" dependencies=""/>
      <Unknown index="653" dependencies=""/>
      <Unknown index="654" dependencies=""/>
      <Unknown index="655" dependencies=""/>
      <Unknown index="656" dependencies=""/>
      <Unknown index="657" dependencies=""/>
      <Unknown index="658" dependencies=""/>
      <Unknown index="659" dependencies=""/>
      <Unknown index="660" dependencies=""/>
      <Unknown index="661" dependencies=""/>
      <Unknown index="662" dependencies=""/>
      <Unknown index="663" dependencies=""/>
      <Unknown index="664" dependencies=""/>
      <Unknown index="665" dependencies=""/>
      <Unknown index="666" dependencies=""/>
      <Unknown index="667" dependencies=""/>
      <Unknown index="668" dependencies=""/>
      <Unknown index="669" dependencies=""/>
      <Unknown index="670" dependencies=""/>
      <Unknown index="671" dependencies=""/>
      <Unknown index="672" dependencies=""/>
      <Unknown index="673" dependencies=""/>
      <Unknown index="674" dependencies=""/>
      <Unknown index="675" dependencies=""/>
      <Unknown index="676" dependencies=""/>
      <Unknown index="677" dependencies=""/>
      <Unknown index="678" dependencies=""/>
      <Unknown index="679" dependencies=""/>
      <Unknown index="680" dependencies=""/>
      <Unknown index="681" dependencies=""/>
      <Unknown index="682" dependencies=""/>
      <Unknown index="683" dependencies=""/>
      <Unknown index="684" dependencies=""/>
      <Unknown index="685" dependencies=""/>
      <Unknown index="686" dependencies=""/>
      <Unknown index="687" dependencies=""/>
      <Unknown index="688" dependencies=""/>
      <Unknown index="689" dependencies=""/>
      <Unknown index="690" dependencies=""/>
      <Unknown index="691" dependencies=""/>
      <Unknown index="692" dependencies=""/>
      <Unknown index="693" dependencies=""/>
      <Unknown index="694" dependencies=""/>
      <Unknown index="695" dependencies=""/>
      <Unknown index="696" dependencies=""/>
      <Unknown index="697" dependencies=""/>
      <Unknown index="698" dependencies=""/>
      <Unknown index="699" dependencies=""/>
      <Unknown index="700" dependencies=""/>
      <Unknown index="701" dependencies=""/>
      <Unknown index="702" dependencies=""/>
      <Unknown index="703" dependencies=""/>
      <Unknown index="704" dependencies=""/>
      <Unknown index="705" dependencies=""/>
      <Unknown index="706" dependencies=""/>
      <Unknown index="707" dependencies=""/>
      <Unknown index="708" dependencies=""/>
      <Unknown index="709" dependencies=""/>
      <Unknown index="710" dependencies=""/>
      <Unknown index="711" dependencies=""/>
      <Unknown index="712" dependencies=""/>
      <Unknown index="713" dependencies=""/>
      <Unknown index="714" dependencies=""/>
      <Unknown index="715" dependencies=""/>
      <Unknown index="716" dependencies=""/>
      <Unknown index="717" dependencies=""/>
      <Unknown index="718" dependencies=""/>
      <Unknown index="719" dependencies=""/>
      <Unknown index="720" dependencies=""/>
      <Unknown index="721" dependencies=""/>
      <Unknown index="722" dependencies=""/>
      <Unknown index="723" dependencies=""/>
      <Unknown index="724" dependencies=""/>
      <Unknown index="725" dependencies=""/>
      <Unknown index="726" dependencies=""/>
      <Unknown index="727" dependencies=""/>
      <Unknown index="728" dependencies=""/>
      <Unknown index="729" dependencies=""/>
      <Unknown index="730" dependencies=""/>
      <Unknown index="731" dependencies=""/>
      <Unknown index="732" dependencies=""/>
      <Unknown index="733" dependencies=""/>
      <Unknown index="734" dependencies=""/>
      <Unknown index="735" dependencies=""/>
      <Unknown index="736" dependencies=""/>
      <Unknown index="737" dependencies=""/>
      <Unknown index="738" dependencies=""/>
      <Unknown index="739" dependencies=""/>
      <Unknown index="740" dependencies=""/>
      <Unknown index="741" dependencies=""/>
      <Unknown index="742" dependencies=""/>
      <Unknown index="743" dependencies=""/>
      <Unknown index="744" dependencies=""/>
      <Unknown index="745" dependencies=""/>
      <Unknown index="746" dependencies=""/>
      <Unknown index="747" dependencies=""/>
      <Unknown index="748" dependencies=""/>
      <Unknown index="749" dependencies=""/>
      <Unknown index="750" dependencies=""/>
      <Unknown index="751" dependencies=""/>
      <Unknown index="752" dependencies=""/>
      <Unknown index="753" dependencies=""/>
      <Unknown index="754" dependencies=""/>
      <Unknown index="755" dependencies=""/>
      <Unknown index="756" dependencies=""/>
      <Unknown index="757" dependencies=""/>
      <Unknown index="758" dependencies=""/>
      <Unknown index="759" dependencies=""/>
      <Unknown index="760" dependencies=""/>
      <Unknown index="761" dependencies=""/>
      <Unknown index="762" dependencies=""/>
      <Unknown index="763" dependencies=""/>
      <Unknown index="764" dependencies=""/>
      <Unknown index="765" dependencies=""/>
      <Unknown index="766" dependencies=""/>
      <Unknown index="767" dependencies=""/>
      <Unknown index="768" dependencies=""/>
      <Unknown index="769" dependencies=""/>
      <Unknown index="770" dependencies=""/>
      <Unknown index="771" dependencies=""/>
      <Unknown index="772" dependencies=""/>
      <Unknown index="773" dependencies=""/>
      <Unknown index="774" dependencies=""/>
      <Unknown index="775" dependencies=""/>
      <Unknown index="776" dependencies=""/>
      <Unknown index="777" dependencies=""/>
      <Unknown index="778" dependencies=""/>
      <Unknown index="779" dependencies=""/>
      <Unknown index="780" dependencies=""/>
      <Unknown index="781" dependencies=""/>
      <Unknown index="782" dependencies=""/>
      <Unknown index="783" dependencies=""/>
      <Unknown index="784" dependencies=""/>
      <Unknown index="785" dependencies=""/>
      <Unknown index="786" dependencies=""/>
      <Unknown index="787" dependencies=""/>
      <Unknown index="788" dependencies=""/>
      <Unknown index="789" dependencies=""/>
      <Unknown index="790" dependencies=""/>
      <Unknown index="791" dependencies=""/>
      <Unknown index="792" dependencies=""/>
      <Unknown index="793" dependencies=""/>
      <Unknown index="794" dependencies=""/>
      <Unknown index="795" dependencies=""/>
      <Unknown index="796" dependencies=""/>
      <Unknown index="797" dependencies=""/>
      <Unknown index="798" dependencies=""/>
      <Unknown index="799" dependencies=""/>
      <Unknown index="800" dependencies=""/>
      <Unknown index="801" dependencies=""/>
      <Unknown index="802" dependencies=""/>
      <Unknown index="803" dependencies=""/>
      <Unknown index="804" dependencies=""/>
      <Unknown index="805" dependencies=""/>
      <Unknown index="806" dependencies=""/>
      <Unknown index="807" dependencies=""/>
      <Unknown index="808" dependencies=""/>
      <Unknown index="809" dependencies=""/>
      <Unknown index="810" dependencies=""/>
      <Unknown index="811" dependencies=""/>
      <Unknown index="812" dependencies=""/>
      <Unknown index="813" dependencies=""/>
      <Unknown index="814" dependencies=""/>
      <Unknown index="815" dependencies=""/>
      <Unknown index="816" dependencies=""/>
      <Unknown index="817" dependencies=""/>
      <Unknown index="818" dependencies=""/>
      <Unknown index="819" dependencies=""/>
      <Unknown index="820" dependencies=""/>
      <Unknown index="821" dependencies=""/>
      <Unknown index="822" dependencies=""/>
      <Unknown index="823" dependencies=""/>
      <Unknown index="824" dependencies=""/>
      <Unknown index="825" dependencies=""/>
      <Unknown index="826" dependencies=""/>
      <Unknown index="827" dependencies=""/>
      <Unknown index="828" dependencies=""/>
      <Unknown index="829" dependencies=""/>
      <Unknown index="830" dependencies=""/>
      <Unknown index="831" dependencies=""/>
      <Unknown index="832" dependencies=""/>
      <Unknown index="833" dependencies=""/>
      <Unknown index="834" dependencies=""/>
      <Unknown index="835" dependencies=""/>
      <Unknown index="836" dependencies=""/>
      <Unknown index="837" dependencies=""/>
      <Unknown index="838" dependencies=""/>
      <Unknown index="839" dependencies=""/>
      <Unknown index="840" dependencies=""/>
      <Unknown index="841" dependencies=""/>
      <Unknown index="842" dependencies=""/>
      <Unknown index="843" dependencies=""/>
      <Unknown index="844" dependencies=""/>
      <Unknown index="845" dependencies=""/>
      <Unknown index="846" dependencies=""/>
      <Unknown index="847" dependencies=""/>
      <Unknown index="848" dependencies=""/>
      <Unknown index="849" dependencies=""/>
      <Unknown index="850" dependencies=""/>
      <Unknown index="851" dependencies=""/>
      <Unknown index="852" dependencies=""/>
      <Unknown index="853" dependencies=""/>
      <Unknown index="854" dependencies=""/>
      <Unknown index="855" dependencies=""/>
      <Unknown index="856" dependencies=""/>
      <Unknown index="857" dependencies=""/>
      <Unknown index="858" dependencies=""/>
      <Unknown index="859" dependencies=""/>
      <Unknown index="860" dependencies=""/>
      <Unknown index="861" dependencies=""/>
      <Unknown index="862" dependencies=""/>
      <Unknown index="863" dependencies=""/>
      <Unknown index="864" dependencies=""/>
      <Unknown index="865" dependencies=""/>
      <Unknown index="866" dependencies=""/>
      <Unknown index="867" dependencies=""/>
      <Unknown index="868" dependencies=""/>
      <Unknown index="869" dependencies=""/>
      <Unknown index="870" dependencies=""/>
      <Unknown index="871" dependencies=""/>
      <Unknown index="872" dependencies=""/>
      <Unknown index="873" dependencies=""/>
      <Unknown index="874" dependencies=""/>
      <Unknown index="875" dependencies=""/>
      <Unknown index="876" dependencies=""/>
      <Unknown index="877" dependencies=""/>
      <Unknown index="878" dependencies=""/>
      <Unknown index="879" dependencies=""/>
      <Unknown index="880" dependencies=""/>
      <Unknown index="881" dependencies=""/>
      <Unknown index="882" dependencies=""/>
      <Unknown index="883" dependencies=""/>
      <Unknown index="884" dependencies=""/>
      <Unknown index="885" dependencies=""/>
      <Unknown index="886" dependencies=""/>
      <Unknown index="887" dependencies=""/>
      <Unknown index="888" dependencies=""/>
      <Unknown index="889" dependencies=""/>
      <Unknown index="890" dependencies=""/>
      <Unknown index="891" dependencies=""/>
      <Unknown index="892" dependencies=""/>
      <Unknown index="893" dependencies=""/>
      <Unknown index="894" dependencies=""/>
      <Unknown index="895" dependencies=""/>
      <Unknown index="896" dependencies=""/>
      <Unknown index="897" dependencies=""/>
      <Unknown index="898" dependencies=""/>
      <Unknown index="899" dependencies=""/>
      <Unknown index="900" dependencies=""/>
      <Unknown index="901" dependencies=""/>
      <Unknown index="902" dependencies=""/>
      <Unknown index="903" dependencies=""/>
      <Unknown index="904" dependencies=""/>
      <Unknown index="905" dependencies=""/>
      <Unknown index="906" dependencies=""/>
      <Unknown index="907" dependencies=""/>
      <Unknown index="908" dependencies=""/>
      <Unknown index="909" dependencies=""/>
      <Unknown index="910" dependencies=""/>
      <Unknown index="911" dependencies=""/>
      <Unknown index="912" dependencies=""/>
      <Unknown index="913" dependencies=""/>
      <Unknown index="914" dependencies=""/>
      <Unknown index="915" dependencies=""/>
      <Unknown index="916" dependencies=""/>
      <Unknown index="917" dependencies=""/>
      <Unknown index="918" dependencies=""/>
      <Unknown index="919" dependencies=""/>
      <Unknown index="920" dependencies=""/>
      <Unknown index="921" dependencies=""/>
      <Unknown index="922" dependencies=""/>
      <Unknown index="923" dependencies=""/>
      <Unknown index="924" dependencies=""/>
      <Unknown index="925" dependencies=""/>
      <Unknown index="926" dependencies=""/>
      <Unknown index="927" dependencies=""/>
      <Unknown index="928" dependencies=""/>
      <Unknown index="929" dependencies=""/>
      <Unknown index="930" dependencies=""/>
      <Unknown index="931" dependencies=""/>
      <Unknown index="932" dependencies=""/>
      <Unknown index="933" dependencies=""/>
      <Unknown index="934" dependencies=""/>
      <Unknown index="935" dependencies=""/>
      <Unknown index="936" dependencies=""/>
      <Unknown index="937" dependencies=""/>
      <Unknown index="938" dependencies=""/>
      <Unknown index="939" dependencies=""/>
      <Unknown index="940" dependencies=""/>
      <Unknown index="941" dependencies=""/>
      <Unknown index="942" dependencies=""/>
      <Unknown index="943" dependencies=""/>
      <Unknown index="944" dependencies=""/>
      <Unknown index="945" dependencies=""/>
      <Unknown index="946" dependencies=""/>
      <Unknown index="947" dependencies=""/>
      <Unknown index="948" dependencies=""/>
      <Unknown index="949" dependencies=""/>
      <Unknown index="950" dependencies=""/>
      <Unknown index="951" dependencies=""/>
      <Unknown index="952" dependencies=""/>
      <Unknown index="953" dependencies=""/>
      <Unknown index="954" dependencies=""/>
      <Unknown index="955" dependencies=""/>
      <Unknown index="956" dependencies=""/>
      <Unknown index="957" dependencies=""/>
      <Unknown index="958" dependencies=""/>
      <Unknown index="959" dependencies=""/>
      <Unknown index="960" dependencies=""/>
      <Unknown index="961" dependencies=""/>
      <Unknown index="962" dependencies=""/>
      <Unknown index="963" dependencies=""/>
      <Unknown index="964" dependencies=""/>
      <Unknown index="965" dependencies=""/>
      <Unknown index="966" dependencies=""/>
      <Unknown index="967" dependencies=""/>
      <Unknown index="968" dependencies=""/>
      <Unknown index="969" dependencies=""/>
      <Unknown index="970" dependencies=""/>
      <Unknown index="971" dependencies=""/>
      <Unknown index="972" dependencies=""/>
      <Unknown index="973" dependencies=""/>
      <Unknown index="974" dependencies=""/>
      <Unknown index="975" dependencies=""/>
      <Unknown index="976" dependencies=""/>
      <Unknown index="977" dependencies=""/>
      <Unknown index="978" dependencies=""/>
      <Unknown index="979" dependencies=""/>
      <Unknown index="980" dependencies=""/>
      <Unknown index="981" dependencies=""/>
      <Unknown index="982" dependencies=""/>
      <Unknown index="983" dependencies=""/>
      <Unknown index="984" dependencies=""/>
      <Unknown index="985" dependencies=""/>
      <Unknown index="986" dependencies=""/>
      <Unknown index="987" dependencies=""/>
      <Unknown index="988" dependencies=""/>
      <Unknown index="989" dependencies=""/>
      <Unknown index="990" dependencies=""/>
      <Unknown index="991" dependencies=""/>
      <Unknown index="992" dependencies=""/>
      <Unknown index="993" dependencies=""/>
      <Unknown index="994" dependencies=""/>
      <Unknown index="995" dependencies=""/>
      <Unknown index="996" dependencies=""/>
      <Unknown index="997" dependencies=""/>
      <Unknown index="998" dependencies=""/>
      <Unknown index="999" dependencies=""/>
      <Unknown index="1000" dependencies=""/>
      <Unknown index="1001" dependencies=""/>
      <Unknown index="1002" dependencies=""/>
      <Unknown index="1003" dependencies=""/>
      <Unknown index="1004" dependencies=""/>
      <Unknown index="1005" dependencies=""/>
      <Unknown index="1006" dependencies=""/>
      <Unknown index="1007" dependencies=""/>
      <Unknown index="1008" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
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
      <Unknown index="298"/>
      <Unknown index="299"/>
      <Unknown index="300"/>
      <Unknown index="301"/>
      <Unknown index="302"/>
      <Unknown index="303"/>
      <Unknown index="304"/>
      <Unknown index="305"/>
      <Unknown index="306"/>
      <Unknown index="307"/>
      <Unknown index="308"/>
      <Unknown index="309"/>
      <Unknown index="310"/>
      <Unknown index="311"/>
      <Unknown index="312"/>
      <Unknown index="313"/>
      <Unknown index="314"/>
      <Unknown index="315"/>
      <Unknown index="316"/>
      <Unknown index="317"/>
      <Unknown index="318"/>
      <Unknown index="319"/>
      <Unknown index="320"/>
      <Unknown index="321"/>
      <Unknown index="322"/>
      <Unknown index="323"/>
      <Unknown index="324"/>
      <Unknown index="325"/>
      <Unknown index="326"/>
      <Unknown index="327"/>
      <Unknown index="328"/>
      <Unknown index="329"/>
      <Unknown index="330"/>
      <Unknown index="331"/>
      <Unknown index="332"/>
      <Unknown index="333"/>
      <Unknown index="334"/>
      <Unknown index="335"/>
      <Unknown index="336"/>
      <Unknown index="337"/>
      <Unknown index="338"/>
      <Unknown index="339"/>
      <Unknown index="340"/>
      <Unknown index="341"/>
      <Unknown index="342"/>
      <Unknown index="343"/>
      <Unknown index="344"/>
      <Unknown index="345"/>
      <Unknown index="346"/>
      <Unknown index="347"/>
      <Unknown index="348"/>
      <Unknown index="349"/>
      <Unknown index="350"/>
      <Unknown index="351"/>
      <Unknown index="352"/>
      <Unknown index="353"/>
      <Unknown index="354"/>
      <Unknown index="355"/>
      <Unknown index="356"/>
      <Unknown index="357"/>
      <Unknown index="358"/>
      <Unknown index="359"/>
      <Unknown index="360"/>
      <Unknown index="361"/>
      <Unknown index="362"/>
      <Unknown index="363"/>
      <Unknown index="364"/>
      <Unknown index="365"/>
      <Unknown index="366"/>
      <Unknown index="367"/>
      <Unknown index="368"/>
      <Unknown index="369"/>
      <Unknown index="370"/>
      <Unknown index="371"/>
      <Unknown index="372"/>
      <Unknown index="373"/>
      <Unknown index="374"/>
      <Unknown index="375"/>
      <Unknown index="376"/>
      <Unknown index="377"/>
      <Unknown index="378"/>
      <Unknown index="379"/>
      <Unknown index="380"/>
      <Unknown index="381"/>
      <Unknown index="382"/>
      <Unknown index="383"/>
      <Unknown index="384"/>
      <Unknown index="385"/>
      <Unknown index="386"/>
      <Unknown index="387"/>
      <Unknown index="388"/>
      <Unknown index="389"/>
      <Unknown index="390"/>
      <Unknown index="391"/>
      <Unknown index="392"/>
      <Unknown index="393"/>
      <Unknown index="394"/>
      <Unknown index="395"/>
      <Unknown index="396"/>
      <Unknown index="397"/>
      <Unknown index="398"/>
      <Unknown index="399"/>
      <Unknown index="400"/>
      <Unknown index="401"/>
      <Unknown index="402"/>
      <Unknown index="403"/>
      <Unknown index="404"/>
      <Unknown index="405"/>
      <Unknown index="406"/>
      <Unknown index="407"/>
      <Unknown index="408"/>
      <Unknown index="409"/>
      <Unknown index="410"/>
      <Unknown index="411"/>
      <Unknown index="412"/>
      <Unknown index="413"/>
      <Unknown index="414"/>
      <Unknown index="415"/>
      <Unknown index="416"/>
      <Unknown index="417"/>
      <Unknown index="418"/>
      <Unknown index="419"/>
      <Unknown index="420"/>
      <Unknown index="421"/>
      <Unknown index="422"/>
      <Unknown index="423"/>
      <Unknown index="424"/>
      <Unknown index="425"/>
      <Unknown index="426"/>
      <Unknown index="427"/>
      <Unknown index="428"/>
      <Unknown index="429"/>
      <Unknown index="430"/>
      <Unknown index="431"/>
      <Unknown index="432"/>
      <Unknown index="433"/>
      <Unknown index="434"/>
      <Unknown index="435"/>
      <Unknown index="436"/>
      <Unknown index="437"/>
      <Unknown index="438"/>
      <Unknown index="439"/>
      <Unknown index="440"/>
      <Unknown index="441"/>
      <Unknown index="442"/>
      <Unknown index="443"/>
      <Unknown index="444"/>
      <Unknown index="445"/>
      <Unknown index="446"/>
      <Unknown index="447"/>
      <Unknown index="448"/>
      <Unknown index="449"/>
      <Unknown index="450"/>
      <Unknown index="451"/>
      <Unknown index="452"/>
      <Unknown index="453"/>
      <Unknown index="454"/>
      <Unknown index="455"/>
      <Unknown index="456"/>
      <Unknown index="457"/>
      <Unknown index="458"/>
      <Unknown index="459"/>
      <Unknown index="460"/>
      <Unknown index="461"/>
      <Unknown index="462"/>
      <Unknown index="463"/>
      <Unknown index="464"/>
      <Unknown index="465"/>
      <Unknown index="466"/>
      <Unknown index="467"/>
      <Unknown index="468"/>
      <Unknown index="469"/>
      <Unknown index="470"/>
      <Unknown index="471"/>
      <Unknown index="472"/>
      <Unknown index="473"/>
      <Unknown index="474"/>
      <Unknown index="475"/>
      <Unknown index="476"/>
      <Unknown index="477"/>
      <Unknown index="478"/>
      <Unknown index="479"/>
      <Unknown index="480"/>
      <Unknown index="481"/>
      <Unknown index="482"/>
      <Unknown index="483"/>
      <Unknown index="484"/>
      <Unknown index="485"/>
      <Unknown index="486"/>
      <Unknown index="487"/>
      <Unknown index="488"/>
      <Unknown index="489"/>
      <Unknown index="490"/>
      <Unknown index="491"/>
      <Unknown index="492"/>
      <Unknown index="493"/>
      <Unknown index="494"/>
      <Unknown index="495"/>
      <Unknown index="496"/>
      <Unknown index="497"/>
      <Unknown index="498"/>
      <Unknown index="499"/>
      <Unknown index="500"/>
      <Unknown index="501"/>
      <Unknown index="502"/>
      <Unknown index="503"/>
      <Unknown index="504"/>
      <Unknown index="505"/>
      <Unknown index="506"/>
      <Unknown index="507"/>
      <Unknown index="508"/>
      <Unknown index="509"/>
      <Unknown index="510"/>
      <Unknown index="511"/>
      <Unknown index="512"/>
      <Unknown index="513"/>
      <Unknown index="514"/>
      <Unknown index="515"/>
      <Unknown index="516"/>
      <Unknown index="517"/>
      <Unknown index="518"/>
      <Unknown index="519"/>
      <Unknown index="520"/>
      <Unknown index="521"/>
      <Unknown index="522"/>
      <Unknown index="523"/>
      <Unknown index="524"/>
      <Unknown index="525"/>
      <Unknown index="526"/>
      <Unknown index="527"/>
      <Unknown index="528"/>
      <Unknown index="529"/>
      <Unknown index="530"/>
      <Unknown index="531"/>
      <Unknown index="532"/>
      <Unknown index="533"/>
      <Unknown index="534"/>
      <Unknown index="535"/>
      <Unknown index="536"/>
      <Unknown index="537"/>
      <Unknown index="538"/>
      <Unknown index="539"/>
      <Unknown index="540"/>
      <Unknown index="541"/>
      <Unknown index="542"/>
      <Unknown index="543"/>
      <Unknown index="544"/>
      <Unknown index="545"/>
      <Unknown index="546"/>
      <Unknown index="547"/>
      <Unknown index="548"/>
      <Unknown index="549"/>
      <Unknown index="550"/>
      <Unknown index="551"/>
      <Unknown index="552"/>
      <Unknown index="553"/>
      <Unknown index="554"/>
      <Unknown index="555"/>
      <Unknown index="556"/>
      <Unknown index="557"/>
      <Unknown index="558"/>
      <Unknown index="559"/>
      <Unknown index="560"/>
      <Unknown index="561"/>
      <Unknown index="562"/>
      <Unknown index="563"/>
      <Unknown index="564"/>
      <Unknown index="565"/>
      <Unknown index="566"/>
      <Unknown index="567"/>
      <Unknown index="568"/>
      <Unknown index="569"/>
      <Unknown index="570"/>
      <Unknown index="571"/>
      <Unknown index="572"/>
      <Unknown index="573"/>
      <Unknown index="574"/>
      <Unknown index="575"/>
      <Unknown index="576"/>
      <Unknown index="577"/>
      <Unknown index="578"/>
      <Unknown index="579"/>
      <Unknown index="580"/>
      <Unknown index="581"/>
      <Unknown index="582"/>
      <Unknown index="583"/>
      <Unknown index="584"/>
      <Unknown index="585"/>
      <Unknown index="586"/>
      <Unknown index="587"/>
      <Unknown index="588"/>
      <Unknown index="589"/>
      <Unknown index="590"/>
      <Unknown index="591"/>
      <Unknown index="592"/>
      <Unknown index="593"/>
      <Unknown index="594"/>
      <Unknown index="595"/>
      <Unknown index="596"/>
      <Unknown index="597"/>
      <Unknown index="598"/>
      <Unknown index="599"/>
      <Unknown index="600"/>
      <Unknown index="601"/>
      <Unknown index="602"/>
      <Unknown index="603"/>
      <Unknown index="604"/>
      <Unknown index="605"/>
      <Unknown index="606"/>
      <Unknown index="607"/>
      <Unknown index="608"/>
      <Unknown index="609"/>
      <Unknown index="610"/>
      <Unknown index="611"/>
      <Unknown index="612"/>
      <Unknown index="613"/>
      <Unknown index="614"/>
      <Unknown index="615"/>
      <Unknown index="616"/>
      <Unknown index="617"/>
      <Unknown index="618"/>
      <Unknown index="619"/>
      <Unknown index="620"/>
      <Unknown index="621"/>
      <Unknown index="622"/>
      <Unknown index="623"/>
      <Unknown index="624"/>
      <Unknown index="625"/>
      <Unknown index="626"/>
      <Unknown index="627"/>
      <Unknown index="628"/>
      <Unknown index="629"/>
      <Unknown index="630"/>
      <Unknown index="631"/>
      <Unknown index="632"/>
      <Unknown index="633"/>
      <Unknown index="634"/>
      <Unknown index="635"/>
      <Unknown index="636"/>
      <Unknown index="637"/>
      <Unknown index="638"/>
      <Unknown index="639"/>
      <Unknown index="640"/>
      <Unknown index="641"/>
      <Unknown index="642"/>
      <Unknown index="643"/>
      <Unknown index="644"/>
      <Unknown index="645"/>
      <Unknown index="646"/>
      <Unknown index="647"/>
      <Unknown index="648"/>
      <Unknown index="649"/>
      <Unknown index="650"/>
      <Unknown index="651"/>
      <Unknown index="652"/>
      <Unknown index="653"/>
      <Unknown index="654"/>
      <Unknown index="655"/>
      <Unknown index="656"/>
      <Unknown index="657"/>
      <Unknown index="658"/>
      <Unknown index="659"/>
      <Unknown index="660"/>
      <Unknown index="661"/>
      <Unknown index="662"/>
      <Unknown index="663"/>
      <Unknown index="664"/>
      <Unknown index="665"/>
      <Unknown index="666"/>
      <Unknown index="667"/>
      <Unknown index="668"/>
      <Unknown index="669"/>
      <Unknown index="670"/>
      <Unknown index="671"/>
      <Unknown index="672"/>
      <Unknown index="673"/>
      <Unknown index="674"/>
      <Unknown index="675"/>
      <Unknown index="676"/>
      <Unknown index="677"/>
      <Unknown index="678"/>
      <Unknown index="679"/>
      <Unknown index="680"/>
      <Unknown index="681"/>
      <Unknown index="682"/>
      <Unknown index="683"/>
      <Unknown index="684"/>
      <Unknown index="685"/>
      <Unknown index="686"/>
      <Unknown index="687"/>
      <Unknown index="688"/>
      <Unknown index="689"/>
      <Unknown index="690"/>
      <Unknown index="691"/>
      <Unknown index="692"/>
      <Unknown index="693"/>
      <Unknown index="694"/>
      <Unknown index="695"/>
      <Unknown index="696"/>
      <Unknown index="697"/>
      <Unknown index="698"/>
      <Unknown index="699"/>
      <Unknown index="700"/>
      <Unknown index="701"/>
      <Unknown index="702"/>
      <Unknown index="703"/>
      <Unknown index="704"/>
      <Unknown index="705"/>
      <Unknown index="706"/>
      <Unknown index="707"/>
      <Unknown index="708"/>
      <Unknown index="709"/>
      <Unknown index="710"/>
      <Unknown index="711"/>
      <Unknown index="712"/>
      <Unknown index="713"/>
      <Unknown index="714"/>
      <Unknown index="715"/>
      <Unknown index="716"/>
      <Unknown index="717"/>
      <Unknown index="718"/>
      <Unknown index="719"/>
      <Unknown index="720"/>
      <Unknown index="721"/>
      <Unknown index="722"/>
      <Unknown index="723"/>
      <Unknown index="724"/>
      <Unknown index="725"/>
      <Unknown index="726"/>
      <Unknown index="727"/>
      <Unknown index="728"/>
      <Unknown index="729"/>
      <Unknown index="730"/>
      <Unknown index="731"/>
      <Unknown index="732"/>
      <Unknown index="733"/>
      <Unknown index="734"/>
      <Unknown index="735"/>
      <Unknown index="736"/>
      <Unknown index="737"/>
      <Unknown index="738"/>
      <Unknown index="739"/>
      <Unknown index="740"/>
      <Unknown index="741"/>
      <Unknown index="742"/>
      <Unknown index="743"/>
      <Unknown index="744"/>
      <Unknown index="745"/>
      <Unknown index="746"/>
      <Unknown index="747"/>
      <Unknown index="748"/>
      <Unknown index="749"/>
      <Unknown index="750"/>
      <Unknown index="751"/>
      <Unknown index="752"/>
      <Unknown index="753"/>
      <Unknown index="754"/>
      <Unknown index="755"/>
      <Unknown index="756"/>
      <Unknown index="757"/>
      <Unknown index="758"/>
      <Unknown index="759"/>
      <Unknown index="760"/>
      <Unknown index="761"/>
      <Unknown index="762"/>
      <Unknown index="763"/>
      <Unknown index="764"/>
      <Unknown index="765"/>
      <Unknown index="766"/>
      <Unknown index="767"/>
      <Unknown index="768"/>
      <Unknown index="769"/>
      <Unknown index="770"/>
      <Unknown index="771"/>
      <Unknown index="772"/>
      <Unknown index="773"/>
      <Unknown index="774"/>
      <Unknown index="775"/>
      <Unknown index="776"/>
      <Unknown index="777"/>
      <Unknown index="778"/>
      <Unknown index="779"/>
      <Unknown index="780"/>
      <Unknown index="781"/>
      <Unknown index="782"/>
      <Unknown index="783"/>
      <Unknown index="784"/>
      <Unknown index="785"/>
      <Unknown index="786"/>
      <Unknown index="787"/>
      <Unknown index="788"/>
      <Unknown index="789"/>
      <Unknown index="790"/>
      <Unknown index="791"/>
      <Unknown index="792"/>
      <Unknown index="793"/>
      <Unknown index="794"/>
      <Unknown index="795"/>
      <Unknown index="796"/>
      <Unknown index="797"/>
      <Unknown index="798"/>
      <Unknown index="799"/>
      <Unknown index="800"/>
      <Unknown index="801"/>
      <Unknown index="802"/>
      <Unknown index="803"/>
      <Unknown index="804"/>
      <Unknown index="805"/>
      <Unknown index="806"/>
      <Unknown index="807"/>
      <Unknown index="808"/>
      <Unknown index="809"/>
      <Unknown index="810"/>
      <Unknown index="811"/>
      <Unknown index="812"/>
      <Unknown index="813"/>
      <Unknown index="814"/>
      <Unknown index="815"/>
      <Unknown index="816"/>
      <Unknown index="817"/>
      <Unknown index="818"/>
      <Unknown index="819"/>
      <Unknown index="820"/>
      <Unknown index="821"/>
      <Unknown index="822"/>
      <Unknown index="823"/>
      <Unknown index="824"/>
      <Unknown index="825"/>
      <Unknown index="826"/>
      <Unknown index="827"/>
      <Unknown index="828"/>
      <Unknown index="829"/>
      <Unknown index="830"/>
      <Unknown index="831"/>
      <Unknown index="832"/>
      <Unknown index="833"/>
      <Unknown index="834"/>
      <Unknown index="835"/>
      <Unknown index="836"/>
      <Unknown index="837"/>
      <Unknown index="838"/>
      <Unknown index="839"/>
      <Unknown index="840"/>
      <Unknown index="841"/>
      <Unknown index="842"/>
      <Unknown index="843"/>
      <Unknown index="844"/>
      <Unknown index="845"/>
      <Unknown index="846"/>
      <Unknown index="847"/>
      <Unknown index="848"/>
      <Unknown index="849"/>
      <Unknown index="850"/>
      <Unknown index="851"/>
      <Unknown index="852"/>
      <Unknown index="853"/>
      <Unknown index="854"/>
      <Unknown index="855"/>
      <Unknown index="856"/>
      <Unknown index="857"/>
      <Unknown index="858"/>
      <Unknown index="859"/>
      <Unknown index="860"/>
      <Unknown index="861"/>
      <Unknown index="862"/>
      <Unknown index="863"/>
      <Unknown index="864"/>
      <Unknown index="865"/>
      <Unknown index="866"/>
      <Unknown index="867"/>
      <Unknown index="868"/>
      <Unknown index="869"/>
      <Unknown index="870"/>
      <Unknown index="871"/>
      <Unknown index="872"/>
      <Unknown index="873"/>
      <Unknown index="874"/>
      <Unknown index="875"/>
      <Unknown index="876"/>
      <Unknown index="877"/>
      <Unknown index="878"/>
      <Unknown index="879"/>
      <Unknown index="880"/>
      <Unknown index="881"/>
      <Unknown index="882"/>
      <Unknown index="883"/>
      <Unknown index="884"/>
      <Unknown index="885"/>
      <Unknown index="886"/>
      <Unknown index="887"/>
      <Unknown index="888"/>
      <Unknown index="889"/>
      <Unknown index="890"/>
      <Unknown index="891"/>
      <Unknown index="892"/>
      <Unknown index="893"/>
      <Unknown index="894"/>
      <Unknown index="895"/>
      <Unknown index="896"/>
      <Unknown index="897"/>
      <Unknown index="898"/>
      <Unknown index="899"/>
      <Unknown index="900"/>
      <Unknown index="901"/>
      <Unknown index="902"/>
      <Unknown index="903"/>
      <Unknown index="904"/>
      <Unknown index="905"/>
      <Unknown index="906"/>
      <Unknown index="907"/>
      <Unknown index="908"/>
      <Unknown index="909"/>
      <Unknown index="910"/>
      <Unknown index="911"/>
      <Unknown index="912"/>
      <Unknown index="913"/>
      <Unknown index="914"/>
      <Unknown index="915"/>
      <Unknown index="916"/>
      <Unknown index="917"/>
      <Unknown index="918"/>
      <Unknown index="919"/>
      <Unknown index="920"/>
      <Unknown index="921"/>
      <Unknown index="922"/>
      <Unknown index="923"/>
      <Unknown index="924"/>
      <Unknown index="925"/>
      <Unknown index="926"/>
      <Unknown index="927"/>
      <Unknown index="928"/>
      <Unknown index="929"/>
      <Unknown index="930"/>
      <Unknown index="931"/>
      <Unknown index="932"/>
      <Unknown index="933"/>
      <Unknown index="934"/>
      <Unknown index="935"/>
      <Unknown index="936"/>
      <Unknown index="937"/>
      <Unknown index="938"/>
      <Unknown index="939"/>
      <Unknown index="940"/>
      <Unknown index="941"/>
      <Unknown index="942"/>
      <Unknown index="943"/>
      <Unknown index="944"/>
      <Unknown index="945"/>
      <Unknown index="946"/>
      <Unknown index="947"/>
      <Unknown index="948"/>
      <Unknown index="949"/>
      <Unknown index="950"/>
      <Unknown index="951"/>
      <Unknown index="952"/>
      <Unknown index="953"/>
      <Unknown index="954"/>
      <Unknown index="955"/>
      <Unknown index="956"/>
      <Unknown index="957"/>
      <Unknown index="958"/>
      <Unknown index="959"/>
      <Unknown index="960"/>
      <Unknown index="961"/>
      <Unknown index="962"/>
      <Unknown index="963"/>
      <Unknown index="964"/>
      <Unknown index="965"/>
      <Unknown index="966"/>
      <Unknown index="967"/>
      <Unknown index="968"/>
      <Unknown index="969"/>
      <Unknown index="970"/>
      <Unknown index="971"/>
      <Unknown index="972"/>
      <Unknown index="973"/>
      <Unknown index="974"/>
      <Unknown index="975"/>
      <Unknown index="976"/>
      <Unknown index="977"/>
      <Unknown index="978"/>
      <Unknown index="979"/>
      <Unknown index="980"/>
      <Unknown index="981"/>
      <Unknown index="982"/>
      <Unknown index="983"/>
      <Unknown index="984"/>
      <Unknown index="985"/>
      <Unknown index="986"/>
      <Unknown index="987"/>
      <Unknown index="988"/>
      <Unknown index="989"/>
      <Unknown index="990"/>
      <Unknown index="991"/>
      <Unknown index="992"/>
      <Unknown index="993"/>
      <Unknown index="994"/>
      <Unknown index="995"/>
      <Unknown index="996"/>
      <Unknown index="997"/>
      <Unknown index="998"/>
      <Unknown index="999"/>
      <Unknown index="1000"/>
      <Unknown index="1001"/>
      <Unknown index="1002"/>
      <Unknown index="1003"/>
      <Unknown index="1004"/>
      <Unknown index="1005"/>
      <Unknown index="1006"/>
      <Unknown index="1007"/>
      <Unknown index="1008"/>
      <Unknown index="1009"/>
      <Unknown index="1010"/>
      <Unknown index="1011"/>
      <Unknown index="1012"/>
      <Unknown index="1013"/>
      <Unknown index="1014"/>
      <Unknown index="1015"/>
      <Unknown index="1016"/>
      <Unknown index="1017"/>
      <Unknown index="1018"/>
      <Unknown index="1019"/>
      <Unknown index="1020"/>
      <Unknown index="1021"/>
      <Unknown index="1022"/>
      <Unknown index="1023"/>
      <Unknown index="1024"/>
      <Unknown index="1025"/>
      <Unknown index="1026"/>
      <Unknown index="1027"/>
      <Unknown index="1028"/>
      <Unknown index="1029"/>
      <Unknown index="1030"/>
      <Unknown index="1031"/>
      <Unknown index="1032"/>
      <Unknown index="1033"/>
      <Unknown index="1034"/>
      <Unknown index="1035"/>
      <Unknown index="1036"/>
      <Unknown index="1037"/>
      <Unknown index="1038"/>
      <Unknown index="1039"/>
      <Unknown index="1040"/>
      <Unknown index="1041"/>
      <Unknown index="1042"/>
      <Unknown index="1043"/>
      <Unknown index="1044"/>
      <Unknown index="1045"/>
      <Unknown index="1046"/>
      <Unknown index="1047"/>
      <Unknown index="1048"/>
      <Unknown index="1049"/>
      <Unknown index="1050"/>
      <Unknown index="1051"/>
      <Unknown index="1052"/>
      <Unknown index="1053"/>
      <Unknown index="1054"/>
      <Unknown index="1055"/>
      <Unknown index="1056"/>
      <Unknown index="1057"/>
      <Unknown index="1058"/>
      <Unknown index="1059"/>
      <Unknown index="1060"/>
      <Unknown index="1061"/>
      <Unknown index="1062"/>
      <Unknown index="1063"/>
      <Unknown index="1064"/>
      <Unknown index="1065"/>
      <Unknown index="1066"/>
      <Unknown index="1067"/>
      <Unknown index="1068"/>
      <Unknown index="1069"/>
      <Unknown index="1070"/>
      <Unknown index="1071"/>
      <Unknown index="1072"/>
      <Unknown index="1073"/>
      <Unknown index="1074"/>
      <Unknown index="1075"/>
      <Unknown index="1076"/>
      <Unknown index="1077"/>
      <Unknown index="1078"/>
      <Unknown index="1079"/>
      <Unknown index="1080"/>
      <Unknown index="1081"/>
      <Unknown index="1082"/>
      <Unknown index="1083"/>
      <Unknown index="1084"/>
      <Unknown index="1085"/>
      <Unknown index="1086"/>
      <Unknown index="1087"/>
      <Unknown index="1088"/>
      <Unknown index="1089"/>
      <Unknown index="1090"/>
      <Unknown index="1091"/>
      <Unknown index="1092"/>
      <Unknown index="1093"/>
      <Unknown index="1094"/>
      <Unknown index="1095"/>
      <Unknown index="1096"/>
      <Unknown index="1097"/>
      <Unknown index="1098"/>
      <Unknown index="1099"/>
      <Unknown index="1100"/>
      <Unknown index="1101"/>
      <Unknown index="1102"/>
      <Unknown index="1103"/>
      <Unknown index="1104"/>
      <Unknown index="1105"/>
      <Unknown index="1106"/>
      <Unknown index="1107"/>
      <Unknown index="1108"/>
      <Unknown index="1109"/>
      <Unknown index="1110"/>
      <Unknown index="1111"/>
      <Unknown index="1112"/>
      <Unknown index="1113"/>
      <Unknown index="1114"/>
      <Unknown index="1115"/>
      <Unknown index="1116"/>
      <Unknown index="1117"/>
      <Unknown index="1118"/>
      <Unknown index="1119"/>
      <Unknown index="1120"/>
      <Unknown index="1121"/>
      <Unknown index="1122"/>
      <Unknown index="1123"/>
      <Unknown index="1124"/>
      <Unknown index="1125"/>
      <Unknown index="1126"/>
      <Unknown index="1127"/>
      <Unknown index="1128"/>
      <Unknown index="1129"/>
      <Unknown index="1130"/>
      <Unknown index="1131"/>
      <Unknown index="1132"/>
      <Unknown index="1133"/>
      <Unknown index="1134"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
