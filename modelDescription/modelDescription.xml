<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="BallScrewEHSA" guid="{a1d9f5d6-5104-542d-d209-b0a20f2d3c14}" description="Ball-screw energy-harvesting shock absorber (1-DOF quarter car with a ball screw, gearhead and DC generator on a resistive load), integrated exactly" author="BS-EHSA project" version="0.1.0" generationTool="fmu_framework 0.1.0" generationDateAndTime="2026-12-16T00:00:00Z" variableNamingConvention="flat" numberOfEventIndicators="8">
  <ModelExchange modelIdentifier="BallScrewEHSA" needsExecutionTool="false" completedIntegratorStepNotNeeded="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="BallScrewEHSA" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="A">
      <BaseUnit A="1"/>
    </Unit>
    <Unit name="A/s">
      <BaseUnit s="-1" A="1"/>
    </Unit>
    <Unit name="H">
      <BaseUnit kg="1" m="2" s="-2" A="-2"/>
    </Unit>
    <Unit name="Hz">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="J">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.m/A">
      <BaseUnit kg="1" m="2" s="-2" A="-1"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="Ohm">
      <BaseUnit kg="1" m="2" s="-3" A="-2"/>
    </Unit>
    <Unit name="V">
      <BaseUnit kg="1" m="2" s="-3" A="-1"/>
    </Unit>
    <Unit name="V.s/rad">
      <BaseUnit kg="1" m="2" s="-2" A="-1" rad="-1"/>
    </Unit>
    <Unit name="W">
      <BaseUnit kg="1" m="2" s="-3"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Calls that return fmi2Error, with the reason"/>
    <Category name="logStatusWarning" description="Calls that return fmi2Warning, with the reason"/>
    <Category name="logCalls" description="Every FMI call with its arguments (verbose)"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="20" tolerance="0.0000000001" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="m" valueReference="0" description="Sprung mass" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="24" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="k" valueReference="1" description="Total spring constant (Table 1: soft 10795, hard 73320)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="73320" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="k_t" valueReference="2" description="Torque constant of the DC motor" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/A" start="0.17" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="k_e" valueReference="3" description="Back-EMF coefficient of the DC motor" causality="parameter" variability="fixed" initial="exact">
      <Real unit="V.s/rad" start="0.17" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="R_int" valueReference="4" description="Internal resistance of the DC motor" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Ohm" start="10.2" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="J_m" valueReference="5" description="Rotor inertia of the DC motor" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.000012" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="J_g" valueReference="6" description="Rotor inertia of the gearhead" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.00000176" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="J_b" valueReference="7" description="Rotor inertia of the ball screw" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.0001248" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="k_g" valueReference="8" description="Gear ratio of the gearhead" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="12" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="eta_g" valueReference="9" description="Efficiency of the gearhead, in (0, 1]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.83" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="lead" valueReference="10" description="Lead of the ball screw per revolution (d = lead / 2 pi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.06" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="eta_b" valueReference="11" description="Efficiency of the ball screw, in (0, 1]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.95" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="A" valueReference="12" description="Amplitude of the internal sinusoidal base motion A sin(2 pi f t); 0 to drive the base from the inputs only" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="f" valueReference="13" description="Frequency of the internal sinusoidal base motion" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" start="6.81" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="z0" valueReference="14" description="Initial stroke (body minus base, from static equilibrium)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="v0" valueReference="15" description="Initial stroke velocity" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="R_load" valueReference="16" description="External load resistance; may change between steps, held over a step" causality="input" variability="discrete">
      <Real unit="Ohm" start="490" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="y_base" valueReference="17" description="External base (wheel hub) displacement, added to the internal sine" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="v_base" valueReference="18" description="External base velocity, added to the internal sine's" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="a_base" valueReference="19" description="External base acceleration, added to the internal sine's; drives the dynamics" causality="input" variability="continuous">
      <Real unit="m/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="z" valueReference="20" description="Stroke: body displacement relative to the base" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="v" valueReference="21" description="Stroke velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.1" derivative="21"/>
    </ScalarVariable>
    <ScalarVariable name="a" valueReference="22" description="Stroke acceleration" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="22"/>
    </ScalarVariable>
    <ScalarVariable name="x_body" valueReference="23" description="Absolute body displacement, base plus stroke" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="v_body" valueReference="24" description="Absolute body velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="a_body" valueReference="25" description="Absolute body acceleration" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="theta_dot" valueReference="26" description="Generator shaft speed, v / (d eta_b) (Eq. 4)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_emf" valueReference="27" description="Back-EMF, k_e k_g eta_g theta_dot (Eq. 2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="V"/>
    </ScalarVariable>
    <ScalarVariable name="I" valueReference="28" description="Current, V_emf / (R_int + R_load) (Eq. 1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="A"/>
    </ScalarVariable>
    <ScalarVariable name="V_load" valueReference="29" description="Voltage across the load, I R_load" causality="output" variability="continuous" initial="calculated">
      <Real unit="V"/>
    </ScalarVariable>
    <ScalarVariable name="F_b" valueReference="30" description="Ball-screw force, c_eq v + (m_eq - m) a (Eq. 5)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F_base" valueReference="31" description="Force of the strut (spring and ball screw) on the base, k z + F_b, positive in tension (pulls the base towards the body); equals -m a_body" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="P_load" valueReference="32" description="Power into the load, I^2 R_load (Eq. 9 corrected)" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" derivative="35"/>
    </ScalarVariable>
    <ScalarVariable name="P_int" valueReference="33" description="Power lost in the internal resistance, I^2 R_int" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" derivative="36"/>
    </ScalarVariable>
    <ScalarVariable name="E_load" valueReference="34" description="Energy delivered to the load since the start, integrated exactly" causality="output" variability="continuous" initial="calculated">
      <Real unit="J" nominal="1"/>
    </ScalarVariable>
    <ScalarVariable name="E_int" valueReference="35" description="Energy lost in the internal resistance since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="J" nominal="1"/>
    </ScalarVariable>
    <ScalarVariable name="P_avg" valueReference="36" description="Mean load power since the start, E_load / elapsed time (0 at the start)" causality="output" variability="continuous" initial="calculated">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="c_eq" valueReference="37" description="Equivalent damping (Eq. 8)" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.s/m"/>
    </ScalarVariable>
    <ScalarVariable name="m_eq" valueReference="38" description="Equivalent mass, m plus the inertance of the rotating parts (Eq. 7)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="omega_n" valueReference="39" description="Undamped natural pulsation sqrt(k / m_eq)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="f_n" valueReference="40" description="Undamped natural frequency omega_n / (2 pi)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="load_type" valueReference="41" description="Electrical load: 0 the resistor R_load (the paper's), 1 a diode bridge into R_load, 2 a diode bridge into a battery (V_bat, R_bat)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0" min="0" max="2"/>
    </ScalarVariable>
    <ScalarVariable name="efficiency_model" valueReference="42" description="0: the paper's efficiencies in the kinematics; 1: power flow: lossless kinematics, eta_g and eta_b applied to the power flowing toward the generator, eta_g_back and eta_b_back to the power flowing back" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="eta_b_back" valueReference="43" description="Back-driving efficiency of the ball screw (efficiency_model 1), in (0, 1]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.9" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="eta_g_back" valueReference="44" description="Back-driving efficiency of the gearhead (efficiency_model 1), in (0, 1]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.7" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="F_c" valueReference="45" description="Coulomb friction at the rod while it slides, F_c sign(v); 0 = none" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="F_s" valueReference="46" description="Static friction at the rod: at rest it sticks while the force that would move it is at most F_s; must be &gt;= F_c; 0 = no sticking" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="c_v" valueReference="47" description="Viscous friction at the rod, c_v v" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="stroke_max" valueReference="48" description="Free stroke either way from equilibrium before the end stops engage; 0 = no end stops (else k_stop &gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="k_stop" valueReference="49" description="End-stop stiffness beyond stroke_max" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="c_stop" valueReference="50" description="End-stop damping; the stop force is clipped so that it never pulls the rod" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="L_coil" valueReference="51" description="Coil inductance (the current becomes a state); 0 = none" causality="parameter" variability="fixed" initial="exact">
      <Real unit="H" start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="V_d" valueReference="52" description="Forward voltage per diode of the bridge (load_type 1 and 2); two conduct at a time" causality="parameter" variability="fixed" initial="exact">
      <Real unit="V" start="0.7" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="V_bat" valueReference="53" description="Battery EMF (load_type 2): the bridge conducts while |V_emf| &gt; V_bat + 2 V_d" causality="parameter" variability="fixed" initial="exact">
      <Real unit="V" start="12" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="R_bat" valueReference="54" description="Battery series resistance (load_type 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Ohm" start="0.05" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="E_in" valueReference="55" description="Work done by the base on the strut since initialization ended, the integral of -F_base y' (0 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="E_friction" valueReference="56" description="Energy lost in friction at the rod (Coulomb F_c |v| and viscous c_v v^2) and, with efficiency_model 1, in the transmission (F_t v less the power reaching the generator and the rotating inertia) since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="J" nominal="1"/>
    </ScalarVariable>
    <ScalarVariable name="E_stop" valueReference="57" description="Energy lost in the end stops since the start (their damping, and the spring energy a clipped stop does not return)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J" nominal="1"/>
    </ScalarVariable>
    <ScalarVariable name="E_diode" valueReference="58" description="Energy lost in the diode bridge since the start, the integral of 2 V_d |I|" causality="output" variability="continuous" initial="calculated">
      <Real unit="J" nominal="1"/>
    </ScalarVariable>
    <ScalarVariable name="E_bat" valueReference="59" description="Energy into the battery (load_type 2) since the start, the integral of V_bat |I| + R_bat I^2" causality="output" variability="continuous" initial="calculated">
      <Real unit="J" nominal="1"/>
    </ScalarVariable>
    <ScalarVariable name="E_stored" valueReference="60" description="Energy stored now: kinetic of the sprung mass m v_body^2 / 2 and of the rotating parts (m_eq - m) v^2 / 2, or with efficiency_model 1 J_m w_m^2 / 2 + (J_g + J_b) w_s^2 / 2, spring k z^2 / 2, end-stop and magnetic L_coil I^2 / 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="mode" valueReference="61" description="Regime of the strut: 0 without extensions; else 100 (bridge: 1 conducting negative, 2 blocking, 3 conducting positive) + 10 (stop: 1 on the lower, 2 free, 3 on the upper, 0 and 4 on the lower and upper with the stop force clipped) + (rod: 1 sliding down, 2 stuck, 3 sliding up), with efficiency_model 1 plus 1000 (gearhead) and 10000 (screw) times the power's direction (1 toward the generator, 2 back-driven, 0 none: stuck)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="I_coil" valueReference="62" description="Coil current as a continuous state (with L_coil &gt; 0 it is I; 0 without an inductance)" causality="output" variability="continuous" initial="calculated">
      <Real unit="A" nominal="1"/>
    </ScalarVariable>
    <ScalarVariable name="dI_coil" valueReference="63" description="Rate of the coil current, (V_emf - bridge threshold - R I) / L_coil while conducting (0 without an inductance)" causality="output" variability="continuous" initial="calculated">
      <Real unit="A/s" derivative="63"/>
    </ScalarVariable>
    <ScalarVariable name="P_friction" valueReference="64" description="Power lost in friction and, with efficiency_model 1, in the transmission (0 without extensions)" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" derivative="57"/>
    </ScalarVariable>
    <ScalarVariable name="P_stop" valueReference="65" description="Power lost in the end stops (0 off them)" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" derivative="58"/>
    </ScalarVariable>
    <ScalarVariable name="P_diode" valueReference="66" description="Power lost in the diode bridge, 2 V_d |I|" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" derivative="59"/>
    </ScalarVariable>
    <ScalarVariable name="P_bat" valueReference="67" description="Power into the battery, V_bat |I| + R_bat I^2" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" derivative="60"/>
    </ScalarVariable>
    <ScalarVariable name="exit_guard_1" valueReference="68" description="Event indicator: the guard of the current regime's exit in this slot, in the guarded quantity's unit (N, m, m/s, V or A); the regime is left where it turns positive. -1 where the regime has fewer exits, and without extensions" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="exit_guard_2" valueReference="69" description="Event indicator: the guard of the current regime's exit in this slot, in the guarded quantity's unit (N, m, m/s, V or A); the regime is left where it turns positive. -1 where the regime has fewer exits, and without extensions" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="exit_guard_3" valueReference="70" description="Event indicator: the guard of the current regime's exit in this slot, in the guarded quantity's unit (N, m, m/s, V or A); the regime is left where it turns positive. -1 where the regime has fewer exits, and without extensions" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="exit_guard_4" valueReference="71" description="Event indicator: the guard of the current regime's exit in this slot, in the guarded quantity's unit (N, m, m/s, V or A); the regime is left where it turns positive. -1 where the regime has fewer exits, and without extensions" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="exit_guard_5" valueReference="72" description="Event indicator: the guard of the current regime's exit in this slot, in the guarded quantity's unit (N, m, m/s, V or A); the regime is left where it turns positive. -1 where the regime has fewer exits, and without extensions" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="exit_guard_6" valueReference="73" description="Event indicator: the guard of the current regime's exit in this slot, in the guarded quantity's unit (N, m, m/s, V or A); the regime is left where it turns positive. -1 where the regime has fewer exits, and without extensions" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="exit_guard_7" valueReference="74" description="Event indicator: the guard of the current regime's exit in this slot, in the guarded quantity's unit (N, m, m/s, V or A); the regime is left where it turns positive. -1 where the regime has fewer exits, and without extensions" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="exit_guard_8" valueReference="75" description="Event indicator: the guard of the current regime's exit in this slot, in the guarded quantity's unit (N, m, m/s, V or A); the regime is left where it turns positive. -1 where the regime has fewer exits, and without extensions" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="21" dependencies=""/>
      <Unknown index="22" dependencies=""/>
      <Unknown index="23" dependencies="17 20 21 22 63"/>
      <Unknown index="24" dependencies="18 21"/>
      <Unknown index="25" dependencies="19 22"/>
      <Unknown index="26" dependencies="17 20 21 22 63"/>
      <Unknown index="27" dependencies="22"/>
      <Unknown index="28" dependencies="22"/>
      <Unknown index="29" dependencies="17 22 63"/>
      <Unknown index="30" dependencies="17 22 63"/>
      <Unknown index="31" dependencies="17 20 21 22 63"/>
      <Unknown index="32" dependencies="17 20 21 22 63"/>
      <Unknown index="33" dependencies="17 22 63"/>
      <Unknown index="34" dependencies="17 22 63"/>
      <Unknown index="35" dependencies=""/>
      <Unknown index="36" dependencies=""/>
      <Unknown index="37" dependencies="35"/>
      <Unknown index="38" dependencies="17"/>
      <Unknown index="56" dependencies="19 21 22 35 36 57 58 59 60 63"/>
      <Unknown index="57" dependencies=""/>
      <Unknown index="58" dependencies=""/>
      <Unknown index="59" dependencies=""/>
      <Unknown index="60" dependencies=""/>
      <Unknown index="61" dependencies="19 21 22 63"/>
      <Unknown index="62" dependencies="17 20 21 22 63"/>
      <Unknown index="63" dependencies=""/>
      <Unknown index="64" dependencies="17 22 63"/>
      <Unknown index="65" dependencies="17 20 21 22 63"/>
      <Unknown index="66" dependencies="21 22"/>
      <Unknown index="67" dependencies="17 22 63"/>
      <Unknown index="68" dependencies="22 63"/>
      <Unknown index="69" dependencies="17 20 21 22 63"/>
      <Unknown index="70" dependencies="17 20 21 22 63"/>
      <Unknown index="71" dependencies="17 20 21 22 63"/>
      <Unknown index="72" dependencies="17 20 21 22 63"/>
      <Unknown index="73" dependencies="17 20 21 22 63"/>
      <Unknown index="74" dependencies="17 20 21 22 63"/>
      <Unknown index="75" dependencies="17 20 21 22 63"/>
      <Unknown index="76" dependencies="17 20 21 22 63"/>
    </Outputs>
    <Derivatives>
      <Unknown index="22" dependencies="22"/>
      <Unknown index="23" dependencies="17 20 21 22 63"/>
      <Unknown index="33" dependencies="17 22 63"/>
      <Unknown index="34" dependencies="17 22 63"/>
      <Unknown index="64" dependencies="17 22 63"/>
      <Unknown index="65" dependencies="17 20 21 22 63"/>
      <Unknown index="66" dependencies="21 22"/>
      <Unknown index="67" dependencies="17 22 63"/>
      <Unknown index="68" dependencies="22 63"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="21"/>
      <Unknown index="22"/>
      <Unknown index="23"/>
      <Unknown index="24"/>
      <Unknown index="25"/>
      <Unknown index="26"/>
      <Unknown index="27"/>
      <Unknown index="28"/>
      <Unknown index="29"/>
      <Unknown index="30"/>
      <Unknown index="31"/>
      <Unknown index="32"/>
      <Unknown index="33"/>
      <Unknown index="34"/>
      <Unknown index="35"/>
      <Unknown index="36"/>
      <Unknown index="37"/>
      <Unknown index="38"/>
      <Unknown index="39"/>
      <Unknown index="40"/>
      <Unknown index="41"/>
      <Unknown index="56"/>
      <Unknown index="57"/>
      <Unknown index="58"/>
      <Unknown index="59"/>
      <Unknown index="60"/>
      <Unknown index="61"/>
      <Unknown index="62"/>
      <Unknown index="63"/>
      <Unknown index="64"/>
      <Unknown index="65"/>
      <Unknown index="66"/>
      <Unknown index="67"/>
      <Unknown index="68"/>
      <Unknown index="69"/>
      <Unknown index="70"/>
      <Unknown index="71"/>
      <Unknown index="72"/>
      <Unknown index="73"/>
      <Unknown index="74"/>
      <Unknown index="75"/>
      <Unknown index="76"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
